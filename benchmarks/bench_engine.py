"""Engine overhead: the cache check against a full run of the same experiment.

A cached `run` must cost far less than computing: the ratio printed is
(full run time) / (up-to-date check time), both measured here, now.
"""
from __future__ import annotations

import tempfile
import time


def _best(fn, repeat=5):
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    import beerepro

    with tempfile.TemporaryDirectory() as d:
        full = _best(lambda: beerepro.run("plate-resistance", results=d, force=True), repeat=3)
        cached = _best(lambda: beerepro.run("plate-resistance", results=d))
    return [("plate-resistance: full run / cache hit", full / cached,
             f"full {full * 1e3:.0f} ms, cache hit {cached * 1e3:.1f} ms")]
