"""The API's searches over unstated parameters: ``identify`` (Text S5's constants against the
paper's observations) and ``fragility`` (every verdict over its assumptions' ranges).
Part of :mod:`beerepro.api`, which re-exports every name here.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from .api_base import _engine, _executor, experiments
from .errors import SpecError

IDENTIFY = {"swim": "swim-identify"}  # model -> the experiment that identifies it
#: the readings of an identification: ``all`` is IDENTIFY's experiment (every observation, both models);
#: each other is its own experiment ID-<reading> (its spec says what differs), whose files carry the reading
#: in their names: ``fig-s2`` and ``movies`` fit a subset and predict the rest (observations.FITS);
#: ``body-added-mass`` searches the shipped model with the body's rotational added inertia, a model variant;
#: ``actuator-cap`` holds the drive to the quoted actuator's torque; ``pitch-bound`` is the relaxation (Fig. S2
#: alone, the drive solved below the band's edge, every start run to convergence) whose converged minimum can
#: decide swim-identify's conclusion
READINGS = ("all", "fig-s2", "movies", "body-added-mass", "actuator-cap", "pitch-bound")


def identify_experiment(model: str, reading: str = "all") -> str:
    """The experiment of ``reading`` of ``model``'s identification: swim-identify, swim-identify-fig-s2, ..."""
    base = IDENTIFY.get(model, model)
    return base if reading == "all" else f"{base}-{reading}"


def identify(model: str, *, starts: int | None = None, seed: int | None = None, results: str | Path | None = None,
             executor: str = "serial", workers: int | None = None, scheduler: str | None = None,
             data_dir: str | Path | None = None, params: dict[str, Any] | None = None, commit: bool = False,
             reading: str = "all"):
    """Search ``model``'s unstated constants (experiment ``swim-identify`` with ``search`` on).

    Writes ROOT/swim-identify/ and the identified sets to ``data_dir``: swim_identified.csv,
    swim_identified_samples.csv, ... and the manifest swim_identified.json (seed, starts, package
    versions).  ``data_dir`` defaults to ROOT/identified/, beside the results; with ``commit`` it is
    experiments/data/, where `run swim-identify` reads the committed identification (replaced only when
    asked).  ``params`` overrides other parameters of the spec (e.g. a shorter ``duration`` for a quick
    test).  ``reading`` (:data:`READINGS`) picks the experiment: swim-identify, or swim-identify-<reading>
    (files swim_identified_<reading>*), e.g. a fit to Fig. S2 alone whose held-out observations that
    experiment checks as predictions.  Returns the run's outcome, the files written and what they replaced (``{file: its former
    manifest's seed and starts}``, empty when nothing was there).
    """
    import json
    from importlib.metadata import PackageNotFoundError, version

    from beerepro.engine.store.writer import write_csv  # start-up time

    if model not in IDENTIFY:
        raise SpecError(f"nothing to identify called {model!r}; known: {', '.join(IDENTIFY)}", param="model",
                        origin="option")
    if reading not in READINGS:
        raise SpecError(f"no reading {reading!r} of an identification; known: {', '.join(READINGS)}",
                        param="reading", origin="option")
    ov: dict[str, Any] = {**(params or {}), "search": True}
    ov.update({k: v for k, v in (("starts", starts), ("seed", seed)) if v is not None})
    runner = _engine()
    experiment = identify_experiment(model, reading)
    resolved = runner.prepare(experiment, ov, reads_inputs=False)  # the search writes the files its check reads
    root = Path(results) if results is not None else runner.default_results_root()
    where = Path(data_dir) if data_dir is not None else resolved.path.parent / "data" if commit else \
        root / "identified"
    stem = f"{model}_identified" + ("" if reading == "all" else f"_{reading}")
    files = {"best": f"{stem}.csv", "samples": f"{stem}_samples.csv", "stops": f"{stem}_starts.csv",
             "front": f"{stem}_front.csv", "sensitivity": f"{stem}_pilot.csv"}
    from beerepro.engine.store.writer import check_writable  # start-up time

    for folder in (root, where):  # both checked before minutes of searching, not after
        check_writable(folder)
    replaced = {}
    old = where / f"{stem}.json"
    if old.is_file():
        try:
            m = json.loads(old.read_text(encoding="utf-8"))
            replaced = {str(where / n): f"seed {m.get('seed')}, {m.get('starts')} starts" for n in
                        list(files.values()) + [old.name] if (where / n).is_file()}
        except (OSError, ValueError):
            replaced = {str(old): "an unreadable manifest"}
    # the search has its own home, ROOT/swim-identify/ (a later `run swim-identify` replaces it with the check)
    out = runner.execute(resolved, results_root=root, force=True, executor=_executor(executor, workers, scheduler),
                         outdir=root / experiment)
    where.mkdir(parents=True, exist_ok=True)
    for table, name in files.items():
        write_csv(out.tables[table] if table != "stops" else out.tables["starts"][
            ["model", "start", "stop", "generations", "converged", "refines"]], where / name)

    def ver(pkg):
        try:
            return version(pkg)
        except PackageNotFoundError:
            return None

    p = resolved.params
    keys = ("starts", "start_evaluations", "popsize", "sigma0", "corner_dimensions", "pilot_samples",
            "refine_starts", "refine_sigma", "refine_evaluations", "drive_target_speed",
            "feasible_margin", "speed_tolerance", "drive_cap", "duration", "flight_duration", "screen_rtol",
            "screen_paper_solver", "rtol", "solver", "paper_solver", "paper_rtol", "confirm_samples", "flight_solver",
            "flight_rtol", "fit_on", "models", "body_added_inertia", "body_length", "tolfun", "tolx",
            "plateau_generations", "plateau_tolerance")
    meta = {"experiment": resolved.id, "seed": resolved.seed, **{k: p[k] for k in keys if k in p},
            "files": sorted(files.values()), "versions": {k: ver(k) for k in ("beerepro", "numpy", "scipy", "SALib",
                                                                               "numba", "cma")}}
    (where / f"{stem}.json").write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    return out, [where / name for name in files.values()] + [where / f"{stem}.json"], replaced


# experiments too slow to sample on every run (the Text S5 simulators, and freefall: its 64 samples took over
# a quarter of an hour of CPU): `fragility --all` reads their committed samples (experiments/data/fragility_ID.*,
# written by `fragility ID --commit`) and skips them when there are none
FRAGILITY_COMMITTED = ("swim", "swim-sweep", "hover", "freefall", "swim-identify", "swim-sweep-identified",
                       *(f"swim-identify-{r}" for r in READINGS[1:]))


def fragility(ref: str | Path | None, *, samples: int = 64, seed: int = 0, method: str = "lhs",
              results: str | Path | None = None, executor: str = "serial", workers: int | None = None,
              scheduler: str | None = None, committed: bool | None = None, commit: bool = False,
              on_start=None, force: bool = False) -> list:
    """Sample every verdict of ``ref`` over its assumptions' ranges (``None``: every experiment with ranged
    assumptions and claims); write ``RESULTS/ID/fragility/`` and a ``robustness`` column in ``claims.csv``.

    ``committed``: read the samples committed under ``experiments/data/`` instead of sampling (``None``:
    sample, except under ``ref=None`` where experiments with committed samples use them and those of
    :data:`FRAGILITY_COMMITTED` without any are skipped).  ``commit``: also write the samples there.
    ``on_start(id, how)`` is called before each experiment that is sampled or read (``how``: ``sampling``,
    ``committed``), not for one found up to date, and for each one skipped (``skipped: ...``).  An
    experiment whose default run is up to date and whose stored fragility run is of that run and the same
    design is not sampled again unless ``force``.  Returns one
    :class:`~beerepro.engine.fragility.run.FragilityOutcome` per experiment run.
    """
    _engine()
    from beerepro.engine.fragility import design as frag  # start-up time
    from beerepro.engine.fragility import run as frag_run
    from beerepro.engine.store.committed import has_committed  # start-up time

    from .plots.fragility import draw  # start-up time

    if ref is None:
        if commit:
            raise SpecError("commit samples one experiment at a time", param="commit", origin="option")
        from beerepro.engine.store.layout import _spec_id, all_spec_paths  # start-up time

        refs = [_spec_id(p) for p in all_spec_paths()]  # read off the files: no spec is resolved for a listing
        if not all(refs):
            refs = [e.id for e in experiments()]
    else:
        refs = [ref]
    ex = _executor(executor, workers, scheduler)
    out = []
    for r in refs:
        use = committed if committed is not None else (ref is None and has_committed(str(r)))
        if not (force or commit):  # up to date: answered without resolving the spec or importing its analysis
            stored = frag_run.quick(r, samples=samples, seed=seed, method=method, results_root=results,
                                    committed=bool(use), figures=True)
            if stored is not None:
                out.append(stored)
                continue
        if ref is None and not use and str(r) in FRAGILITY_COMMITTED:
            if on_start is not None:
                on_start(str(r), "skipped: too slow to sample here, and no samples of it are committed")
            continue
        if ref is None and not (frag.may_sample(r) and frag.samplable(_engine().prepare(r))):
            continue
        how = "committed" if use else "sampling"
        started = None if on_start is None else (lambda r=r, how=how: on_start(str(r), how))
        out.append(frag_run.run(r, samples=samples, seed=seed, method=method, executor=ex, results_root=results,
                                committed=bool(use), commit=commit, draw=draw, force=force, on_sample=started))
    return out


def fragility_summary(results: str | Path | None, experiment_id: str) -> dict | None:
    """Which verdicts of ``experiment_id`` are fragile, what flips them, and how and when they were sampled
    (see :func:`beerepro.engine.fragility.io.fragility_summary`); None if no fragility run is stored."""
    # start-up time: the fragility modules load pandas
    from beerepro.engine.fragility.io import fragility_summary as summary

    return summary(Path(results) if results is not None else None, experiment_id)
