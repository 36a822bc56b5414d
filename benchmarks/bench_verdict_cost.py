"""What trust costs (issue 21, item 8): the verdict machinery against the run it judges.

For each experiment whose verdicts take reruns, one fresh process runs it (``beerepro.run(ID, write=False,
force=True)``: nothing cached from an earlier run in the process) and reads the timings the engine records in
the run's manifest:

* ``dependency_pass_s``: the nudged reruns that find what each value rests on (engine/run/depends.py);
* ``resolution_s``: the reruns that only estimate numerical error (``Context.timed``);
* ``analysis_s``: the analysis, its resolution reruns included.

Two ratios of (dependency pass + resolution reruns) are reported, the target being at most 1:

* against the rest of the run as a user waits for it (the process's wall time of the call, less the
  machinery), the accounting issue 21 measured 5.8 s of 8.9 s with;
* against the analysis's own computation alone (no start-up, no claims), the stricter one.

The baseline is the same call in the same process, so machine speed cancels.
"""
from __future__ import annotations

import json
import subprocess
import sys

#: the experiments whose verdicts cost reruns (the rest take milliseconds either way)
EXPERIMENTS = ("fig-s12", "freefall", "swim", "hover", "water-momentum")

_CHILD = """
import json, sys, time, beerepro
t = time.perf_counter()
out = beerepro.run(sys.argv[1], write=False, force=True)
wall = time.perf_counter() - t
print(json.dumps({"wall": wall, **out.result.timings}))
"""


def measure(experiment: str) -> dict:
    """The timings of one run of ``experiment`` in a fresh interpreter (stderr, progress, is dropped)."""
    done = subprocess.run([sys.executable, "-c", _CHILD, experiment], capture_output=True, text=True, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main():
    rows = []
    for exp in EXPERIMENTS:
        t = measure(exp)
        dep, res = t.get("dependency_pass_s", 0.0), t.get("resolution_s", 0.0)
        trust = dep + res
        rest_wall = t["wall"] - trust
        rest_compute = max(t.get("analysis_s", 0.0) - res, 1e-9)
        rows.append((f"trust/run, as waited: {exp}", trust / rest_wall,
                     f"dependency pass {dep:.2f} s + resolution {res:.2f} s against {rest_wall:.2f} s of the rest"))
        rows.append((f"trust/run, compute only: {exp}", trust / rest_compute,
                     f"against the analysis's own {rest_compute:.2f} s"))
    return rows


if __name__ == "__main__":
    for name, ratio, text in main():
        print(f"{name:<42} {ratio:6.2f}x  {text}")
