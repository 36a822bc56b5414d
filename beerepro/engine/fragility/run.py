"""A fragility run: sample the assumptions' ranges, re-decide every claim per sample, write the tables."""
from __future__ import annotations

import time
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import pandas as pd

from beerepro.engine.fragility import io as fio
from beerepro.engine.fragility.design import (
    design_frame,
    plan,
    ranges_frame,
    sample,
    summarise,
)
from beerepro.engine.run import runner
from beerepro.engine.run.sweep import SerialExecutor
from beerepro.engine.store.manifest import read_manifest
from beerepro.engine.store.writer import add_robustness
from beerepro.errors import SpecError


@dataclass
class FragilityOutcome:
    id: str
    outdir: Path
    table: pd.DataFrame
    manifest: dict
    wall_time_s: float


def run(ref, *, samples: int = 64, seed: int = 0, method: str = "lhs", executor=None,
        results_root: Path | None = None, committed: bool = False, commit: bool = False,
        draw=None) -> FragilityOutcome:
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
    manifest.update(robustness=dict(zip(table["claim_id"], table["_robustness"])), flips=flips)
    outdir = fio.outdir_of(default.outdir)
    fio.write(outdir, table, sens, frame, dframe, ranges_frame(p.ranges), manifest,
              draw=(lambda folder: draw(folder, f"{p.id}: {p.resolved.spec.title}")) if draw else None)
    add_robustness(default.outdir, dict(zip(table["claim_id"], table["_robustness"])))
    if commit:
        fio.commit(p, frame, failed, manifest)
    return FragilityOutcome(p.id, outdir, table.drop(columns="_robustness"), manifest,
                            time.perf_counter() - t0)


