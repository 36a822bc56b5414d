"""A fragility run: sample the assumptions' ranges, re-decide every claim per sample, write the tables."""
from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import pandas as pd

from beerepro.engine.fragility import io as fio
from beerepro.engine.fragility.design import (
    check_options,
    design_frame,
    plan,
    ranges_frame,
    sample,
    summarise,
)
from beerepro.engine.run import runner
from beerepro.engine.run.sweep import SerialExecutor
from beerepro.engine.store.committed import committed_paths, has_committed
from beerepro.engine.store.manifest import read_json, read_manifest
from beerepro.engine.store.provenance import file_digest
from beerepro.engine.store.writer import add_robustness
from beerepro.errors import SpecError


@dataclass
class FragilityOutcome:
    id: str
    outdir: Path
    table: pd.DataFrame
    manifest: dict
    wall_time_s: float
    status: str = "ran"  # or "up-to-date": the stored samples were of this very default run and design


#: the files of a stored fragility run that must all be there for it to count as up to date
_TABLES = ("fragility.csv", "sensitivity.csv", "samples.csv", "design.csv", "ranges.csv")


def run_key(default_manifest: dict, *, samples: int, seed: int, method: str, committed_files: dict | None,
            figures: bool) -> str:
    """What a fragility run's results follow from: the default run's cache key (spec, inputs, package source),
    the design asked for, the committed samples' bytes when they are read instead, and whether figures are
    drawn.  Stored in the run's manifest; an equal key finds the stored run up to date, as runs are keyed."""
    blob = {"default": default_manifest.get("cache_key"), "figures": bool(figures)}
    if committed_files is None:
        blob.update(samples=int(samples), seed=int(seed), method=str(method))
    else:
        blob["committed"] = {k: file_digest(v) for k, v in sorted(committed_files.items())}
    return hashlib.sha256(json.dumps(blob, sort_keys=True).encode()).hexdigest()


def _key_of(default_outdir: Path, eid: str, *, samples: int, seed: int, method: str, committed: bool,
            figures: bool) -> str:
    """:func:`run_key` of a request, from the default run stored in ``default_outdir``."""
    return run_key(read_manifest(default_outdir) or {}, samples=samples, seed=seed, method=method,
                   committed_files=committed_paths(eid) if committed else None, figures=figures)


def _stored(outdir: Path, key: str, t0: float, eid: str, figures: bool) -> FragilityOutcome | None:
    """The stored fragility run in ``outdir`` if its key is ``key`` and its files are all there, else None."""
    m = read_json(outdir / "manifest.json")
    if not isinstance(m, dict) or m.get("run_key") != key:
        return None
    if not all((outdir / "tables" / t).is_file() for t in _TABLES):
        return None
    if figures and not ("figures" in m and all((outdir / f).is_file() for f in m["figures"])):
        return None
    try:
        table = pd.read_csv(outdir / "tables" / "fragility.csv", keep_default_na=False)
    except (OSError, ValueError, UnicodeDecodeError):
        return None
    return FragilityOutcome(eid, outdir, table, m, time.perf_counter() - t0, status="up-to-date")


def quick(ref, *, samples: int = 64, seed: int = 0, method: str = "lhs", results_root: Path | None = None,
          committed: bool = False, figures: bool = True) -> FragilityOutcome | None:
    """The stored fragility run of ``ref`` if it is up to date, found without resolving the spec (no analysis
    module imported, no pint): the default run answers the quick up-to-date check and the stored run's key
    is that of this request.  None whenever anything is not so; :func:`run` then decides in full."""
    t0 = time.perf_counter()
    check_options(samples, seed, method)
    default = runner.quick_up_to_date(ref, results_root=results_root, figures=True)
    if default is None:
        return None
    eid = str(default.id)
    if committed and not has_committed(eid):
        return None
    key = _key_of(default.outdir, eid, samples=samples, seed=seed, method=method, committed=committed,
                  figures=figures)
    return _stored(fio.outdir_of(default.outdir), key, t0, eid, figures)


def run(ref, *, samples: int = 64, seed: int = 0, method: str = "lhs", executor=None,
        results_root: Path | None = None, committed: bool = False, commit: bool = False,
        draw=None, force: bool = False, on_sample=None) -> FragilityOutcome:
    """Sample ``ref``'s verdicts (or, with ``committed``, read the samples under ``experiments/data/``)
    and write ``RESULTS/ID/fragility/``; the default run is made (or found up to date) first, and its
    ``claims.csv`` gains ``robustness``.  ``commit`` also writes the samples to ``experiments/data/``;
    ``draw(folder, title)`` draws the figures (the API hands in the plots layer's)."""

    executor = executor or SerialExecutor()
    t0 = time.perf_counter()
    started = datetime.now(timezone.utc)
    if committed:
        p, frame, failed, origin = fio.load_committed(ref)
    else:
        p = plan(ref, samples=samples, seed=seed, method=method)
    default = runner.execute(p.resolved, results_root=results_root, executor=executor)
    outdir = fio.outdir_of(default.outdir)
    key = _key_of(default.outdir, p.id, samples=p.samples, seed=p.seed, method=p.method, committed=committed,
                  figures=draw is not None)
    if default.status == "up-to-date" and not (force or commit):  # a rerun default lost its robustness column
        stored = _stored(outdir, key, t0, p.id, draw is not None)
        if stored is not None:
            return stored
    if on_sample is not None:
        on_sample()
    if not committed:
        # the default run's dependencies, traced once, stand for every sample's (see jobs): a default run
        # computed just now traced them; one found up to date on disk keeps them in its manifest (a
        # manifest written before it did is traced again)
        deps = runner.dependency_map(default.result) if default.status == "ran" else \
            (read_manifest(default.outdir) or {}).get("value_depends_on")
        if deps is None:
            deps = runner.dependency_map(runner.execute(p.resolved, executor=executor, write=False).result)
        frame, failed = sample(p, executor, {k: tuple(v) for k, v in deps.items()})
        origin = {"kind": "sampled", "date": started.date().isoformat()}
    dframe = design_frame(p.ranges, p.design)
    units = {c.id: c.unit for c in p.resolved.spec.claims}
    table, sens, flips = summarise(frame, dframe, p.ranges, p.method, units, p.seed)
    stored = default.result.claims.set_index("claim_id")["verdict"].astype(str)
    mismatch = [c for c, v in zip(table["claim_id"], table["verdict_default"]) if stored.get(c) != v]
    if mismatch and committed:
        raise SpecError(f"the committed samples are stale: their default verdicts differ from this run's for "
                        f"{', '.join(mismatch)}; sample again", where=origin["file"])
    if mismatch:  # the default sample is the default run: differing verdicts would be a bug
        raise RuntimeError(f"{p.id}: default verdicts of the samples differ from the run's for {', '.join(mismatch)}")
    manifest = fio.manifest(p, failed, origin, executor, started, time.perf_counter() - t0)
    manifest.update(robustness=dict(zip(table["claim_id"], table["_robustness"])), flips=flips, run_key=key)
    fio.write(outdir, table, sens, frame, dframe, ranges_frame(p.ranges), manifest,
              draw=(lambda folder: draw(folder, f"{p.id}: {p.resolved.spec.title}")) if draw else None)
    add_robustness(default.outdir, dict(zip(table["claim_id"], table["_robustness"])))
    if commit:
        fio.commit(p, frame, failed, manifest)
    return FragilityOutcome(p.id, outdir, table.drop(columns="_robustness"), manifest,
                            time.perf_counter() - t0)


