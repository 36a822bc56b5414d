"""Start-up cost of the command line (issue 9 targets: `--help` <= 0.3 CPU-s, an up-to-date `run` <= 0.6 CPU-s).

Each command runs in a fresh interpreter and is measured in CPU seconds of
the child (user + system, from ``resource.getrusage``), best of five, so the
other core's load matters little.  The baseline, measured in the same run,
is the eager start the command line had before it loaded lazily: a fresh
interpreter importing everything ``import beerepro`` used to pull in
(numpy, pandas, scipy.stats, pint with its registry, pydantic, pyplot, dask).
The ratio is baseline CPU / command CPU; the text says whether the target holds.
"""
from __future__ import annotations

import os
import resource
import subprocess
import sys
import tempfile

EAGER = ("import numpy, pandas, scipy.stats, pydantic, pint, dask, matplotlib; matplotlib.use('Agg'); "
         "import matplotlib.pyplot; pint.UnitRegistry()")


def _cpu(args, repeat=5) -> float:
    best = float("inf")
    env = dict(os.environ, MPLBACKEND="Agg")
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(args, check=True, capture_output=True, env=env)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        best = min(best, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime))
    return best


def main():
    py = sys.executable
    cli = [py, "-c", "from beerepro.cli import main; main()"]
    eager = _cpu([py, "-c", EAGER])
    rows = []
    help_cpu = _cpu(cli + ["--help"])
    rows.append(("beerepro --help (CPU-s)", eager / help_cpu,
                 f"{help_cpu:.3f} CPU-s vs eager imports {eager:.3f}; target <= 0.3: "
                 f"{'holds' if help_cpu <= 0.3 else 'MISSED'}"))
    with tempfile.TemporaryDirectory() as d:
        subprocess.run(cli + ["run", "fig-s4", "--results", d], check=True, capture_output=True)
        run_cpu = _cpu(cli + ["run", "fig-s4", "--results", d])
    rows.append(("up-to-date run fig-s4 (CPU-s)", eager / run_cpu,
                 f"{run_cpu:.3f} CPU-s vs eager imports {eager:.3f}; target <= 0.6: "
                 f"{'holds' if run_cpu <= 0.6 else 'MISSED'}"))
    return rows


if __name__ == "__main__":
    for row in main():
        print(row)
