"""`beerepro fragility --all` at 64 samples on the process executor: wall time per sample.

For every experiment that `fragility --all` covers, the ratio printed is
(wall time of its fragility run / samples) / (wall time of one ordinary run of it, measured here
first, serial, in this process, after a warm-up run): below 1 the pool and the per-worker reuse of
the loaded spec make a sample cheaper than a run; above 1, sampling costs more than running the
experiment on its own (overhead of resolving, pickling and the pool).  The fragility run keeps the
in-process memo of eq. 62's solves, as the command does (fig-s12's box-corner solves repeat in every
sample); the one run it is divided by solves everything afresh.  The fragility run includes
its own default run and writing its tables and tornado figure, as the command does.  Experiments
with committed samples (the simulators) are read back, not sampled, and are listed apart.

BLAS is pinned to one thread (threadpoolctl) in this process and in the forked workers.
``BEEREPRO_BENCH_FRAGILITY_SAMPLES`` changes the sample count (default 64).
"""
from __future__ import annotations

import os
import tempfile
import time


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main():
    from threadpoolctl import threadpool_limits

    import beerepro
    from beerepro import api
    from beerepro.physics.stability import memo

    n = int(os.environ.get("BEEREPRO_BENCH_FRAGILITY_SAMPLES", "64"))
    rows = []
    with threadpool_limits(limits=1, user_api="blas"), tempfile.TemporaryDirectory() as d:
        starts: dict[str, str] = {}
        t_all, outs = _timed(lambda: api.fragility(None, samples=n, executor="process", results=d,
                                                   on_start=lambda eid, how: starts.__setitem__(eid, how)))
        total_samples = 0
        for out in outs:
            if out.manifest["origin"]["kind"] == "committed":
                rows.append((f"fragility {out.id} (committed)", 1.0,
                             f"{out.manifest['evaluations']} committed samples read back in {out.wall_time_s:.1f} s"))
                continue
            beerepro.run(out.id, write=False)  # warm-up (compiled kernels, imports)
            with memo.disabled():  # a rerun of the same values would be all lookups (fig-s12's eq. 62 solves)
                single, _ = _timed(lambda: beerepro.run(out.id, write=False))
            per = out.wall_time_s / out.manifest["evaluations"]
            total_samples += out.manifest["evaluations"]
            rows.append((f"fragility {out.id}: per sample / one run", per / single,
                         f"{per:.3f} s per sample ({out.manifest['evaluations']} in {out.wall_time_s:.1f} s, "
                         f"process executor); one serial run {single:.3f} s"))
        skipped = [k for k, v in starts.items() if v.startswith("skipped")]
        rows.append(("fragility --all: wall per sample", 1.0,
                     f"{t_all / max(total_samples, 1):.3f} s per sample, {total_samples} samples of "
                     f"{len(outs) - sum(o.manifest['origin']['kind'] == 'committed' for o in outs)} experiments in "
                     f"{t_all:.1f} s on {os.cpu_count()} cores" + (f"; skipped (no committed samples): "
                                                                  f"{', '.join(skipped)}" if skipped else "")))
    return rows


if __name__ == "__main__":
    for name, ratio, text in main():
        print(f"{name:<45} {ratio:8.2f}x  {text}")
