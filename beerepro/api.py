"""The Python API: what the CLI, notebooks and scripts call.

>>> import beerepro
>>> r = beerepro.run("fig-s4", params={"surface_tension": "72.8 mN/m"}, write=False)
>>> r.tables["capillary_limit"].head()            # doctest: +SKIP

Every command of the ``beerepro`` CLI is a thin function over one call here.
Errors are :class:`beerepro.errors.SpecError`; those about a value given at
run time carry the parameter's name (``exc.param``) and ``exc.origin``, so
each front end can name it the way its user wrote it.

Imports are lazy: ``import beerepro`` loads neither numpy nor pandas, and a
run loads only the analysis it needs.  The imports inside functions here are for that start-up time
only (tests/engine/test_lean_start.py).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Iterator

from .api_base import ExperimentInfo, _engine, _executor, experiments  # noqa: F401  (experiments: public)
from .errors import SpecError

__all__ = ["SpecError", "run", "run_many", "fit", "fit_options", "show", "report", "experiments", "generate",
           "calibrate", "generators", "figures", "results_root", "require_units", "describe", "diff", "identify", "fragility",
           "fragility_summary", "parse_value"]




def parse_value(text: str, where: str):
    """A value typed at run time (``KEY=VALUE``), read as YAML with a spec's bounds (depth, aliases, size);
    a mistake is a :class:`SpecError` at ``where`` that quotes at most a few dozen characters of it."""
    from beerepro.engine.spec.yamlio import parse_value as parse  # start-up time

    return parse(text, where)


def results_root(results: str | Path | None = None) -> Path:
    """Where results go: ``results`` if given, else the default root."""
    if results is not None:
        return Path(results)
    return _engine().default_results_root()


def show(ref: str | Path, params: dict[str, Any] | None = None):
    """The resolved experiment (parameters in SI, assumptions, inputs) without running it."""
    return _engine().prepare(ref, params)


def _value_text(decl, v) -> str:
    if decl.kind != "quantity":
        return str(v)
    from beerepro.engine.spec.units import from_si  # start-up time

    x = f"{from_si(v, decl.unit):.6g}"
    return x if decl.unit.strip() in _DIMENSIONLESS else f"{x} {decl.unit}"


def _entry_attr(entry: Any, key: str) -> Any:
    """``key`` of a spec's params/assumptions entry (a mapping, a model, or a bare value)."""
    if entry is None:
        return None
    if isinstance(entry, dict):
        return entry.get(key)
    if hasattr(entry, key):
        return getattr(entry, key)
    return entry if key == "value" else None


def describe(ref: str | Path, params: dict[str, Any] | None = None) -> dict[str, Any]:
    """What experiment ``ref`` takes, as plain data (JSON-safe): its inputs with their columns and
    its parameters with unit, value, range, meaning and source.  ``show`` and ``fit NAME --help``
    print it; ``show --json`` prints it as is."""
    from beerepro.engine.spec.units import from_si  # start-up time

    r = show(ref, params)
    s = r.spec
    out: dict[str, Any] = {"id": s.id, "title": s.title, "source": s.source.text(), "analysis": r.analysis.name,
                           "spec": str(r.path), "seed": r.seed, "claims": [c.id for c in s.claims],
                           "parameters": [], "inputs": [], "sweep": {}}
    for name, decl in r.analysis.params.items():
        if name not in r.params:
            continue
        v = r.params[name]
        item: dict[str, Any] = {"name": name, "kind": decl.kind, "unit": decl.unit if decl.kind == "quantity" else None,
                                "value": from_si(v, decl.unit) if decl.kind == "quantity" else v,
                                "text": _value_text(decl, v), "doc": decl.doc, "symbol": decl.symbol,
                                "overridden": name in r.overrides, "assumption": name in s.assumptions}
        lo, hi = (decl.min, decl.max) if decl.kind in ("quantity", "int") else (None, None)
        if decl.kind == "quantity":
            lo = None if lo is None else from_si(lo, decl.unit)
            hi = None if hi is None else from_si(hi, decl.unit)
        item["allowed"] = {"min": lo, "max": hi, "exclusive_min": decl.exclusive_min,
                           "choices": list(decl.choices) or None}
        entry = s.assumptions.get(name) or s.params.get(name)
        item["source"] = _entry_attr(entry, "source")
        if name in s.assumptions and s.assumptions[name].range:
            item["range"] = [str(x) for x in s.assumptions[name].range]
        if _entry_attr(entry, "description"):
            item["description"] = _entry_attr(entry, "description")
        out["parameters"].append(item)
    for name, decl in r.analysis.inputs.items():
        out["inputs"].append({"name": name, "columns": list(decl.columns), "doc": decl.doc,
                              "ranges": {c: [lo, hi, unit] for c, (lo, hi, unit) in decl.ranges.items()},
                              "whole": list(decl.integer),
                              "optional": decl.optional, "path": str(r.inputs[name]) if name in r.inputs else None,
                              "basis": r.input_basis.get(name)})
    for k in r.sweep:
        out["sweep"][k] = r.describe_sweep(k)
    return out


def run(ref: str | Path, params: dict[str, Any] | None = None, *, results: str | Path | None = None,
        force: bool = False, write: bool = True, executor: str = "serial", workers: int | None = None,
        scheduler: str | None = None, figures=True):
    """Run experiment ``ref`` (an id such as ``"fig-s4"`` or a path to a YAML spec).

    ``params`` overrides parameters/assumptions by name; values may carry
    units (``"72.8 mN/m"``) and ``"sweep.NAME"`` keys replace a sweep.
    Returns a :class:`~beerepro.engine.run.runner.RunOutcome` with ``.tables``,
    ``.values`` and ``.claims``.  ``figures=False`` writes no figures and ``figures=("png",)`` no PDF copies
    (``figures(ID)`` draws them later, and so does the next run that asks for them).
    """
    runner = _engine()
    if write and not force:
        quick = runner.quick_up_to_date(ref, params, results_root=results, figures=figures)
        if quick is not None:
            return quick
    resolved = runner.prepare(ref, params)
    ex = _executor(executor, workers, scheduler)
    return runner.execute(resolved, results_root=results, force=force, executor=ex, write=write, figures=figures)


def run_many(refs: list[str | Path] | None, params: dict[str, Any] | None = None, *,
             results: str | Path | None = None, force: bool = False, executor: str = "serial",
             workers: int | None = None, scheduler: str | None = None, on_start=None,
             figures=True) -> Iterator:
    """Run several experiments (``None``: every shipped one), yielding each outcome as it finishes.

    Everything is resolved first, so a bad name or value stops before anything is written.
    ``on_start(id)``, if given, is called as each experiment that needs computing starts.
    """
    runner = _engine()
    if refs is None:
        if params:
            raise SpecError("overrides apply to named experiments, not to all of them", param="params",
                            origin="option")
        refs = [e.id for e in experiments()]
    todo = []
    for r in refs:
        quick = None if force else runner.quick_up_to_date(r, params, results_root=results, figures=figures)
        todo.append(quick if quick is not None else runner.prepare(r, params))
    ex = None
    for item in todo:
        if isinstance(item, runner.RunOutcome):
            yield item
            continue
        ex = ex or _executor(executor, workers, scheduler)
        if on_start is not None:
            on_start(item.id)
        yield runner.execute(item, results_root=results, force=force, executor=ex, figures=figures)


def fit_options(name: str) -> tuple[dict, dict]:
    """The data inputs and the parameters that ``fit(name, ...)`` takes: ``({input: Input}, {param: Param})``."""
    from beerepro.engine.spec import registry  # start-up time
    from beerepro.engine.spec import spec as spec_mod

    spec, path, lines = spec_mod.load(name)
    try:
        adef = registry.get(spec.analysis)
    except KeyError:  # let the full resolution report it, located at the spec's line
        adef = _engine().prepare(name).analysis
    return dict(adef.inputs), dict(adef.params)


_DIMENSIONLESS = ("", "1", "dimensionless")


def _first_bare_number(value: Any) -> float | None:
    """The first plain number other than 0 or ±inf in an override value (a scalar, a list, or a
    sweep's start/stop), if any."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        # zero and infinity mean the same in every unit; a whole number past any float is refused by the engine
        if value == 0 or value in (float("inf"), float("-inf")) or (isinstance(value, int) and abs(value) > 10**300):
            return None
        return value
    if isinstance(value, (list, tuple)):
        for v in value:
            n = _first_bare_number(v)
            if n is not None:
                return n
    if isinstance(value, dict):
        for k in ("start", "stop", "value"):
            n = _first_bare_number(value.get(k))
            if n is not None:
                return n
    return None


def require_units(ref: str | Path, params: dict[str, Any] | None) -> None:
    """Refuse a plain number given for a parameter that has a dimension.

    The command line calls this for the values typed after its flags: there a bare
    ``24.3`` for a surface tension is far more likely a value in the paper's
    unit than 24.3 N/m.  (Specs and the Python API may keep SI numbers.)
    The message suggests the unit the shipped spec writes the value in.
    """
    if not params:
        return
    from beerepro.engine.spec import registry  # start-up time
    from beerepro.engine.spec import spec as spec_mod

    spec, _, _ = spec_mod.load(ref)
    try:
        decls = registry.get(spec.analysis).params
    except KeyError:
        return  # the full resolution reports the unknown analysis, located in the spec
    written = {**spec.params, **spec.assumptions}
    for key, value in params.items():
        name = key[len("sweep."):] if key.startswith("sweep.") else key
        decl = decls.get(name)
        if decl is None or decl.kind != "quantity" or decl.unit.strip() in _DIMENSIONLESS:
            continue
        number = _first_bare_number(value)
        if number is None:
            continue
        unit = decl.unit
        raw = _entry_attr(written.get(name), "value")
        if isinstance(raw, str) and raw.strip():
            head, _, tail = raw.strip().partition(" ")
            try:
                float(head)
                unit = tail.strip() or unit
            except ValueError:
                pass
        raise SpecError(f"a plain number has no unit here (did you mean {number:g} {unit}?)", param=key,
                        origin="override")


def fit(name: str, inputs: dict[str, str | Path], params: dict[str, Any] | None = None, *,
        results: str | Path | None = None, force: bool = False, write: bool = True, figures=True):
    """Run the fit experiment ``name`` on the user's own data files (``figures``: as for :func:`run`).

    ``inputs`` maps the spec's input names (``data``, ``pressure``...) to files.
    Results go to ``ROOT/user/NAME/`` (ROOT: ``results`` if given, else the default root), never to
    the shipped reproduction's ``ROOT/NAME/``; claims carry basis ``user-data``.
    """
    ins, _ = fit_options(name)
    if not ins:
        fits = sorted(e.id for e in experiments() if e.takes_data)
        raise SpecError(f"{name} is not a fit experiment (it reads no data file, only the paper's numbers); "
                        f"the fit experiments are {', '.join(fits)}", where="fit")
    if not inputs:
        raise SpecError(f"give your data file(s): {', '.join(ins) or 'this experiment takes no data'}",
                        param=next(iter(ins), "data"), origin="input")
    runner = _engine()
    paths = {k: Path(v) for k, v in inputs.items()}
    if write and not force:
        quick = runner.quick_up_to_date(name, params, paths, user_fit=True, results_root=results, figures=figures)
        if quick is not None:
            return quick
    resolved = runner.prepare(name, params, paths, user_fit=True)
    return runner.execute(resolved, results_root=results, force=force, write=write, figures=figures)


def report(results: str | Path | None = None, *, strict: bool = False, update_baseline: bool = False):
    """Gather every shipped experiment's claims into ``REPORT.md`` (see :mod:`beerepro.engine.report.markdown`)."""
    _engine()
    from beerepro.engine.report import markdown as report_mod  # start-up time

    return report_mod.build(Path(results) if results else None, strict=strict, update_baseline=update_baseline)


def generate(name: str, out: str | Path | None = None, seed: int | None = None) -> Path:
    """Rewrite a shipped synthetic data set with its seeded generator; return the file written."""
    import beerepro.synthetic as synthetic  # start-up time

    return synthetic.generate(name, out=Path(out) if out is not None else None, seed=seed)


def generators() -> list[tuple[str, str, int]]:
    """(name, the file under experiments/ it writes, default seed) of every synthetic-data generator."""
    import beerepro.synthetic as synthetic  # start-up time

    return synthetic.generators()


CALIBRATABLE = ("fig-s12",)


def calibrate(ref: str | Path, params: dict[str, Any] | None = None, *, target: float = 3.0,
              grid: int | None = None, results: str | Path | None = None, write: bool = True):
    """Search the unstated parameters of eq. 62 (fig-s12) for the paper's factor ``target``.

    Returns ``(text, summary)``; with ``write`` the report and summary are also written to
    ``RESULTS/ID/calibration/``.
    """
    resolved = show(ref, params)
    if resolved.analysis.name not in CALIBRATABLE:
        raise SpecError(f"calibrate supports {', '.join(CALIBRATABLE)}, not {resolved.id!r}",
                        param="experiment", origin="option")
    if not target > 0:
        raise SpecError("must be positive", param="target", origin="option")
    from beerepro.engine.store import writer  # start-up time
    from beerepro.engine.store.layout import outdir_for

    from .analyses.text_s7_eq62 import calibration_report  # start-up time

    # beside the run it calibrates: results/ID/calibration, or results/runs/ID-HASH/calibration for an
    # overridden spec (never the shipped folder); checked before the search, written whole by rename
    run_dir = outdir_for(results_root(results), resolved.id, False, resolved.path, resolved.overrides)
    out = run_dir / "calibration"
    if write:
        writer.check_writable(run_dir)
        if run_dir.exists():
            writer.check_replaceable(run_dir, resolved.id)
        with writer.writing(run_dir.parent):  # some places refuse only when written to (/proc for root)
            run_dir.parent.mkdir(parents=True, exist_ok=True)
    text, summary = calibration_report(resolved.analysis.build_params(resolved.params), target=target, grid=grid)
    if write:
        _write_calibration(out, text, summary, resolved)
    return text, summary


def _write_calibration(out: Path, text: str, summary: dict, resolved) -> None:
    import json
    import os
    import shutil
    import uuid

    from beerepro.engine.store import provenance, writer  # start-up time

    made = {"id": resolved.id, "spec_file": str(resolved.path), "spec_sha256": writer._sha256(resolved.path),
            "source_hash": provenance.source_hash(), "overrides": resolved.overrides}
    with writer.writing(out.parent):
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.parent / f".{out.name}.tmp-{os.getpid()}-{uuid.uuid4().hex[:8]}"
        try:
            tmp.mkdir()
            (tmp / "calibration.txt").write_text(text.rstrip() + "\n", encoding="utf-8")
            (tmp / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True, default=float) + "\n",
                                              encoding="utf-8")
            (tmp / "manifest.json").write_text(json.dumps(made, indent=2, sort_keys=True, default=str) + "\n",
                                               encoding="utf-8")
            with writer.lock(out.parent):
                if out.exists():
                    shutil.rmtree(out)
                os.replace(tmp, out)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise


def diff(dir_a: str | Path, dir_b: str | Path, *, rtol: float = 1e-9, atol: float = 0.0) -> list:
    """Values and claims of two results folders (or roots) side by side; see :mod:`beerepro.engine.report.diff`."""
    from beerepro.engine.report import diff as diff_mod  # start-up time

    return diff_mod.diff(Path(dir_a), Path(dir_b), rtol=rtol, atol=atol)


def figures(ref: str, *, results: str | Path | None = None, pdf: bool = True) -> list[Path]:
    """Redraw the figures of experiment ``ref`` from its stored results (no recomputation); ``pdf=False``
    draws the PNGs alone (the PDF copies are about half the cost)."""
    _engine()
    from beerepro.engine.report import figures as figures_io  # start-up time

    return figures_io.redraw(results_root(results) / str(ref), str(ref), ("png", "pdf") if pdf else ("png",))


# the searches (identify, fragility) live in their own module; re-exported here
from .api_search import FRAGILITY_COMMITTED, IDENTIFY, fragility, fragility_summary, identify, identify_experiment  # noqa: E402,F401,I001
from .api_search import READINGS as IDENTIFY_READINGS  # noqa: E402,F401
