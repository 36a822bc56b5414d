"""Resolve params + overrides -> cache key -> call the analysis -> store.

Two cache keys guard a result.  The *quick key* hashes what the caller
gave (the spec file's bytes, the overrides, the user's input paths) with the
package source; it lets an up-to-date run answer without importing pint,
pydantic, pandas or the analysis.  The full *cache key* hashes the resolved
spec (every value in SI) and is checked before any computation.
"""
from __future__ import annotations

import hashlib
import json
import time
from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Iterable

from beerepro.engine.run import depends, sweep
from beerepro.engine.run.depends import RecordingData, recording
from beerepro.engine.run.progress import Progress, labelled
from beerepro.engine.spec.units import si_unit
from beerepro.engine.store import provenance, writer
from beerepro.engine.store.layout import (
    _spec_id,
    find_spec,
    is_shipped_spec,
    outdir_for,
)
from beerepro.engine.store.layout import default_results_root as root
from beerepro.engine.store.manifest import (
    is_beerepro_manifest,
    read_manifest,
    up_to_date,
)
from beerepro.engine.store.provenance import file_digest
from beerepro.errors import SpecError

if TYPE_CHECKING:  # pragma: no cover
    from beerepro.engine.run.sweep import Executor
    from beerepro.engine.spec import spec as spec_mod
    from beerepro.engine.store.result import Result

# The spec, claims and data modules (pydantic, PyYAML, pandas) are imported inside the functions that
# need them: for start-up time only, so that a run found up to date loads none of them
# (tests/engine/test_lean_start.py).


class Context:
    """What an analysis sees: typed SI parameters, sweep points, data tables, a seeded RNG.

    ``ctx.params`` is the analysis's params dataclass, every field in SI.
    ``ctx.points()`` gives the sweep grid as full parameter sets (instances of that dataclass);
    ``ctx.map(fn, items)`` runs ``fn`` over them on the chosen executor.
    ``ctx.basis(input)`` is ``synthetic``/``paper``/``user-data`` for a data input.
    """

    def __init__(self, resolved: spec_mod.Resolved, data: dict, executor: Executor):

        self.resolved = resolved
        self.params_read: set[str] = set()  # every parameter the analysis read (see engine/run/depends.py)
        self.inputs_read: set[str] = set()
        self.params = recording(resolved.analysis.build_params(resolved.params), self.params_read)
        self.sweep = resolved.sweep
        self.seed = resolved.seed
        self.data = RecordingData(data, self.inputs_read)
        self.executor = executor
        self.user_fit = resolved.user_fit
        self.extra_files: dict[str, str] = {}
        self.swept = False  # ctx.points() was called
        # True in the dependency pass's nudged reruns (engine/run/depends.py): only values are compared
        # there, so an analysis may skip work that only estimates numerical resolution
        self.nudged = False
        # the values a nudged rerun is asked for (None: every value); see :meth:`wants`
        self.needed: frozenset[str] | None = None
        self.timings: dict[str, float] = {}  # seconds per label of :meth:`timed` (manifest only)

    def wants(self, *values: str) -> bool:
        """Whether this run needs any of ``values``: always, except in a nudged rerun of the dependency pass
        that asks for none of them.  A section of an analysis that produces only ``values`` may be skipped
        when this is False: the pass compares only the values it asks for, so the skip cannot change what
        any value is found to rest on (tests/engine/test_wants.py)."""
        return self.needed is None or any(v in self.needed for v in values)

    @contextmanager
    def timed(self, label: str):
        """Add the block's clock time to ``timings[label]`` (e.g. ``resolution_s``: the reruns that only
        estimate numerical error, which ``benchmarks/bench_verdict_cost.py`` sets against the run)."""
        t = time.perf_counter()
        try:
            yield
        finally:
            self.timings[label] = self.timings.get(label, 0.0) + time.perf_counter() - t

    def points(self) -> list[Any]:
        build = self.resolved.analysis.build_params
        self.params_read.update(self.resolved.params)  # points carry every parameter to the workers
        self.swept = True
        return [build(p) for p in self.resolved.points()]

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any], *, stage: str | None = None) -> list[Any]:
        """``[fn(x) for x in items]`` on the executor; progress is labelled ``ID: stage``
        (default: the function's name)."""

        self.swept = True  # a map is a sweep: its cost rules out rerunning it for the dependency pass
        with labelled(f"{self.resolved.id}: {stage or fn.__name__.replace('_', ' ')}"):
            return self.executor.map(fn, list(items))

    def progress(self, total: int, stage: str):
        """A progress display of ``total`` items labelled ``ID: stage`` (engine/run/progress.py: silent for
        the first seconds); call ``.update()`` per item and ``.close()`` at the end."""
        return Progress(total, label=f"{self.resolved.id}: {stage}")

    def basis(self, input_name: str) -> str:
        return self.resolved.input_basis[input_name]

    def rng(self):
        import numpy as np

        return np.random.default_rng(self.seed)

    def input_path(self, name: str) -> Path:
        self.inputs_read.add(name)
        return self.resolved.inputs[name]

    def depends_on_file(self, path: Path) -> Path:
        """Record a file the analysis reads besides its declared inputs (e.g. a frame image).

        Its SHA-256 goes into the manifest, and a later run is "up to date" only
        while every such file is unchanged.  Returns ``path``.
        """
        path = Path(path)

        self.extra_files[str(path)] = file_digest(path)
        return path

    def data_error(self, input_name: str, message: str, *, key: str | None = None) -> SpecError:
        """A user error about a data input, located at its file (raise it)."""
        return SpecError(message, where=str(self.input_path(input_name)), key=key)


@dataclass
class RunOutcome:
    id: str
    status: str  # "ran" or "up-to-date"
    outdir: Path | None
    _result: Any  # a Result, or None until read back from outdir (an up-to-date run)
    resolved: Any = None  # the Resolved spec (None when the quick key answered)
    wall_time_s: float = 0.0

    @property
    def result(self) -> "Result":
        if self._result is None:
            self._result = writer.load_result(self.outdir)
        return self._result

    # conveniences for notebooks
    @property
    def tables(self):
        """The tables as written (each declared column in its unit), fresh or read back alike."""
        r = self.result
        return {n: writer.written_table(df, r.table_units.get(n)) for n, df in r.tables.items()}

    @property
    def values(self):
        return {k: v.value for k, v in self.result.values.items()}

    @property
    def claims(self):
        return self.result.claims

    def verdict_counts(self) -> dict[str, int]:
        """``{verdict: number of claims}``, most common first."""
        c = self.result.claims
        if c is None or not len(c):
            return {}
        return {str(k): int(v) for k, v in c["verdict"].value_counts().items()}


def default_results_root() -> Path:

    return root()


def cache_key(resolved: "spec_mod.Resolved") -> tuple[str, dict]:

    digests = {name: file_digest(p) for name, p in resolved.inputs.items()}
    h = hashlib.sha256()
    h.update(resolved.spec_hash().encode())
    for name in sorted(digests):
        h.update(f"{name}={digests[name]}".encode())
    h.update(provenance.source_hash().encode())
    return h.hexdigest(), digests


def quick_key(spec_path: Path, overrides: dict | None, inputs: dict | None, user_fit: bool) -> str:
    """Hash of what the caller gave: spec bytes, overrides, input paths, package source."""
    blob = json.dumps({
        "spec": str(Path(spec_path).resolve()),
        "spec_sha256": hashlib.sha256(Path(spec_path).read_bytes()).hexdigest(),
        "overrides": overrides or {},
        "inputs": {k: str(Path(v).resolve()) for k, v in (inputs or {}).items()},
        "user_fit": bool(user_fit),
        "source": provenance.source_hash(),
    }, sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()


def _figures_there(manifest: dict | None, figures) -> bool:
    """Whether a run that asks for figures (True, False, or the formats: engine/store/figures.formats_of) may
    take the stored results (``manifest``) as they are: they were drawn, in every format asked for (a run made
    with figures off, or without the PDF copies, leaves them to the next run that wants them)."""
    from beerepro.engine.store import figures as figs  # start-up time: matplotlib is imported only to draw

    asked = figs.formats_of(figures)
    m = manifest or {}
    if not asked:
        return True
    return m.get("figures_drawn", True) is not False and set(asked) <= set(m.get("figure_formats", figs.FORMATS))


def quick_up_to_date(ref, overrides: dict | None = None, inputs: dict | None = None, user_fit: bool = False,
                     results_root: Path | None = None, figures: bool = True) -> RunOutcome | None:
    """The stored outcome if the results for exactly this request are up to date, else None.

    Never raises for a bad request: anything unusual falls through to the full resolution.
    """

    try:
        path = find_spec(ref)
    except SpecError:
        return None
    spec_id = _spec_id(path)
    if not spec_id:
        return None
    root = Path(results_root) if results_root is not None else default_results_root()
    try:
        outdir = outdir_for(root, spec_id, user_fit, path, overrides)
    except OSError:
        return None
    m = read_manifest(outdir)
    if not is_beerepro_manifest(m, spec_id):
        m = None  # not beerepro's: the full resolution refuses it in one line, and nothing is tidied here
    if m is not None:
        with writer.lock(outdir):
            writer.recover(outdir)  # tidy what killed runs left, even when nothing needs running
    try:
        if not m or m.get("quick_key") != quick_key(path, overrides, inputs, user_fit):
            return None
    except OSError:
        return None
    if not up_to_date(outdir, m.get("cache_key"), check_inputs=True) or not _figures_there(m, figures):
        return None
    return RunOutcome(spec_id, "up-to-date", outdir, None)


def load_inputs(resolved: "spec_mod.Resolved") -> dict:
    from beerepro.engine.spec import data as data_mod  # start-up time

    out = {}
    for name, path in resolved.inputs.items():
        decl = resolved.analysis.inputs[name]
        label = str(path)
        out[name] = data_mod.read_table(path, decl, label=label)
    return out


def execute(resolved: "spec_mod.Resolved", *, results_root: Path | None = None, force: bool = False,
            executor: "Executor | None" = None, write: bool = True, outdir: Path | None = None,
            dependencies: dict | None = None, figures=True) -> RunOutcome:
    """Run ``resolved`` and write its results to :func:`outdir_for` (or ``outdir``, for a command such as
    ``identify`` whose results have a fixed home of their own).  ``figures``: draw the figures (off, the
    tables, values and claims are written alone, as a check that needs no figure does), or the formats to
    draw them in (``("png",)``: no PDF copies; engine/store/figures.formats_of)."""
    from beerepro.engine.claims import claims as claims_mod  # start-up time
    from beerepro.engine.spec.locate import locate_param_error
    from beerepro.engine.store.result import Result  # start-up time

    from beerepro.engine.store import figures as figs  # start-up time: matplotlib is imported only to draw

    formats = figs.formats_of(figures)
    executor = executor or sweep.SerialExecutor()
    root = Path(results_root) if results_root is not None else default_results_root()
    outdir = Path(outdir) if outdir is not None else outdir_for(root, resolved.id, resolved.user_fit, resolved.path,
                                                                resolved.overrides)
    key, digests = cache_key(resolved)
    if write:
        writer.check_replaceable(outdir, resolved.id)  # before computing: never find out after a long run
        fresh = False
        if writer.has_traces(outdir):  # else there is nothing to check or tidy, and nothing is created
            with writer.lock(outdir):
                writer.recover(outdir)
                fresh = not force and up_to_date(outdir, key) and _figures_there(read_manifest(outdir), figures)
        if fresh:
            return RunOutcome(resolved.id, "up-to-date", outdir, None, resolved)
    data = load_inputs(resolved)
    started = datetime.now(timezone.utc)
    t0 = time.perf_counter()
    ctx = Context(resolved, data, executor)
    try:
        result = resolved.analysis.func(ctx)
    except SpecError as exc:  # an analysis-level check on the params

        raise locate_param_error(exc, resolved)
    if not isinstance(result, Result):
        raise TypeError(f"analysis {resolved.analysis.name!r} returned {type(result).__name__}, not Result")
    t1 = time.perf_counter()
    for label, seconds in ctx.timings.items():
        result.add_timing(label, seconds)
    result.add_timing("analysis_s", t1 - t0)
    record_dependencies(resolved, data, executor, ctx, result, given=dependencies)
    result.add_timing("dependency_pass_s", time.perf_counter() - t1)
    result.claims = claims_mod.evaluate(resolved, result)
    wall = time.perf_counter() - t0
    if not write:
        return RunOutcome(resolved.id, "ran", None, result, resolved, wall)
    manifest = {
        "id": resolved.id,
        "title": resolved.spec.title,
        "source": resolved.spec.source.text(),
        "analysis": resolved.analysis.name,
        "spec_file": str(resolved.path),
        "spec_hash": resolved.spec_hash(),
        "cache_key": key,
        "quick_key": resolved.quick_key,
        "source_hash": provenance.source_hash(),
        "params_si": {n: {"value": v, "unit": provenance_unit(resolved, n)} for n, v in resolved.params.items()},
        "assumptions": sorted(resolved.spec.assumptions),
        "overrides": resolved.overrides,
        "sweep_si": resolved.sweep,
        "seed": resolved.seed,
        "inputs": {n: {"path": str(p), "sha256": digests[n], "basis": resolved.input_basis[n]}
                   for n, p in resolved.inputs.items()},
        "user_fit": resolved.user_fit,
        "shipped_default": (outdir == root / resolved.id and not resolved.overrides and not resolved.user_fit
                            and is_shipped_spec(resolved.path, resolved.id)),
        "extra_files": ctx.extra_files,
        "executor": getattr(executor, "name", type(executor).__name__),
        "versions": provenance.versions(),
        "git": provenance.git_state(),
        "started_utc": started.isoformat(timespec="seconds"),
        "wall_time_s": round(time.perf_counter() - t0, 4),
        "timings": result.timings,
        "params_read": getattr(result, "params_read", []),
        "dependency_pass": getattr(result, "dependency_pass", ""),
        "value_depends_on": {n: list(d) for n, d in dependency_map(result).items()},
        # each value's numerical resolution where one was estimated: the values guard's tolerance
        "value_resolution": {n: v.resolution for n, v in result.values.items() if v.resolution == v.resolution},
        "figures_drawn": bool(formats),
        "figure_formats": list(formats),
    }
    writer.write_result(result, outdir, manifest, f"{resolved.id}: {resolved.spec.title}",
                       figures=resolved.analysis.figures if formats else None, formats=formats,
                       build_params=resolved.analysis.build_params)
    return RunOutcome(resolved.id, "ran", outdir, result, resolved, wall)


def record_dependencies(resolved: "spec_mod.Resolved", data: dict, executor: "Executor", ctx: Context,
                        result: "Result", given: dict | None = None) -> None:
    """Set each value's ``depends_on`` and ``basis`` from what the run read (engine/run/depends.py).

    ``given`` (``{value: assumption names}``, from :func:`dependency_map` of the default run) replaces
    the perturbation pass: a fragility sample takes the default run's map (a value the map lacks rests
    on every assumption read), so each sample costs one run, not one per nudge."""
    from beerepro.engine.spec.spec import stated_overrides  # start-up time

    def run_analysis(r2, needed=None):
        c2 = Context(r2, data, executor)
        c2.nudged = True
        c2.needed = None if needed is None else frozenset(needed)
        return r2.analysis.func(c2)

    claims = resolved.spec.claims
    checkable = [c for c in claims if not c.target and c.verdict != "not-checkable"]
    read = set(ctx.params_read)
    assumed = [a for a in resolved.spec.assumptions if a in read]
    # an overridden stated parameter (an override of the run) is the user's number, not the paper's; a
    # nudge cannot show that a yes/no does not rest on it, so every value of such a run is taken to rest
    # on each overridden stated parameter the run read (an overridden assumption stays an assumption:
    # the nudges decide what rests on it, as for a fragility sample)

    overridden = [n for n in stated_overrides(resolved) if n in read and n in resolved.analysis.params]
    # a sweep of a simulator over many assumptions costs minutes per rerun; its values are taken to
    # rest on every assumption read (conservative: it can turn an erratum into a discrepancy, never back)
    costly = ctx.swept and len(assumed) > depends.SINGLE_LIMIT
    result.dependency_pass = "given" if given is not None else ("skipped" if costly or not checkable
                                                                 else "perturbation")
    if given is not None:
        deps = {n: (set(given[n]) & set(assumed)) if n in given else set(assumed) for n in result.values}
    elif checkable and not costly:
        deps = depends.trace(resolved, run_analysis, result, read, traced_values(resolved, result))
    else:  # nothing to decide: every value is taken to rest on every assumption the run read
        deps = {n: set(assumed) for n in result.values}
    deps = depends.close_derived(result, deps)
    for name in result.values:
        deps.setdefault(name, set()).update(overridden)
    for name in forced_values(resolved, result):
        deps.setdefault(name, set()).update(assumed)
    for name, v in result.values.items():
        ins = sorted(i for i in ctx.inputs_read if i in resolved.input_basis
                     and (resolved.input_basis[i] == v.basis or v.basis == "calibrated"))
        v.depends_on = tuple(sorted(deps.get(name, ()))) + tuple(f"input:{i}" for i in ins)
        v.basis = depends.derive_basis(v.basis, deps.get(name, set()), [resolved.input_basis[i] for i in ins])
    result.params_read = sorted(read)
    record_fits(resolved, result)


def forced_values(resolved: "spec_mod.Resolved", result: "Result") -> set[str]:
    """The claims' yes/no values that do not say what they were derived from: each is taken to rest on every
    assumption the run read, whatever a nudge shows (a nudge seldom flips a yes into a no)."""
    return {c.computed for c in resolved.spec.claims if isinstance(c.paper_value, bool)
            and c.computed in result.values and result.values[c.computed].derived_from is None}


def traced_values(resolved: "spec_mod.Resolved", result: "Result") -> set[str]:
    """The values the dependency pass must trace: those of the checkable claims and the values they are
    derived from, less the :func:`forced_values`, whose dependencies a trace could not change."""
    checkable = [c for c in resolved.spec.claims if not c.target and c.verdict != "not-checkable"]
    needed = {c.computed for c in checkable}
    while True:  # and the values they are derived from
        more = {s for n in needed if n in result.values for s in result.values[n].derived_from or ()} - needed
        if not more:
            break
        needed |= more
    forced = forced_values(resolved, result)
    # a forced value that any value is derived from is still traced: that value takes on what the trace finds
    sources = {s for v in result.values.values() for s in v.derived_from or ()}
    return needed - (forced - sources)


def record_fits(resolved: "spec_mod.Resolved", result: "Result") -> None:
    """Add to each value's ``fitted_to`` the observations of every calibrated assumption or input it rests
    on (``calibrated_to`` in the spec), as found by the dependency pass."""
    spec = resolved.spec
    for v in result.values.values():
        fitted = set(v.fitted_to)
        for d in v.depends_on:
            if d.startswith("input:"):
                entry = spec.inputs.get(d[len("input:"):])
            else:
                entry = spec.assumptions.get(d)
            fitted |= set(getattr(entry, "calibrated_to", None) or ())
        v.fitted_to = tuple(sorted(fitted))


def provenance_unit(resolved: "spec_mod.Resolved", name: str) -> str:

    decl = resolved.analysis.params[name]
    return si_unit(decl.unit) if decl.kind == "quantity" else decl.kind


def prepare(ref: str | Path, overrides: dict[str, Any] | None = None, inputs: dict[str, Path] | None = None,
            user_fit: bool = False, reads_inputs: bool = True) -> "spec_mod.Resolved":
    from beerepro.engine.spec import spec as spec_mod  # start-up time

    spec, path, lines = spec_mod.load(ref)
    if user_fit and not spec.inputs and not inputs:
        raise SpecError(f"experiment {spec.id!r} takes no data; run it without data instead", where=str(path))
    resolved = spec_mod.resolve(spec, path, lines, overrides, inputs, user_fit, reads_inputs)
    spec_mod.precheck(resolved)
    resolved.quick_key = quick_key(path, overrides, inputs, user_fit)
    return resolved


def dependency_map(result: "Result") -> dict[str, tuple[str, ...]]:
    """``{value: assumptions it rests on}`` of a finished run (its inputs left out), for ``execute(dependencies=)``."""
    return {n: tuple(d for d in (v.depends_on or ()) if not d.startswith("input:")) for n, v in result.values.items()}
