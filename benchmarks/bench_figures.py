"""What an experiment's figures cost against its computation (issue 24, item 24).

Targets: every experiment's figures draw in <= 1 s, or in no more than its computation; `run swim --force`
takes <= 2x its computation.

Each experiment of EXPERIMENTS is run once without figures into a scratch folder (its computation is the
manifest's ``analysis_s``).  Then one process, with matplotlib, pint and the analyses already imported, draws
each experiment's figures as PNG alone and with the PDF copies (``beerepro figures ID [--no-pdf]``'s work),
best of three.  The ratio is computation / PNG drawing: at least 1 means the figures cost no more than the
run.  The last rows time `beerepro run swim --force` as a user waits for it (a fresh interpreter, wall
clock, best of three), with and without figures, against the same run's own ``analysis_s``.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: the experiments timed (the minutes-long sweeps and searches are left out: their figures are a small part)
EXPERIMENTS = ("text-s1", "plate-resistance", "fig-s4", "surface-tension", "table-s1", "takeoff-speed", "pressure",
               "water-momentum", "pose", "scale", "swim", "hover")


def _cli(*args, env=None):
    return subprocess.run([sys.executable, "-m", "beerepro", *args], check=True, capture_output=True, text=True,
                          env=env)


def _draw_times(root: Path, ids) -> dict[str, tuple[float, float]]:
    """(PNG alone, PNG + PDF) seconds per experiment, in this process, best of three."""
    from beerepro import api

    out = {}
    for ref in ids:
        best = [float("inf"), float("inf")]
        for _ in range(3):
            for k, pdf in enumerate((False, True)):
                t0 = time.perf_counter()
                api.figures(ref, results=root, pdf=pdf)
                best[k] = min(best[k], time.perf_counter() - t0)
        out[ref] = (best[0], best[1])
    return out


def main():
    env = dict(os.environ, MPLBACKEND="Agg")
    os.environ["MPLBACKEND"] = "Agg"
    rows = []
    with tempfile.TemporaryDirectory() as d:
        root = Path(d)
        _cli("run", *EXPERIMENTS, "--no-figures", "--results", str(root), env=env)
        compute = {e: json.loads((root / e / "manifest.json").read_text())["timings"].get("analysis_s", float("nan"))
                   for e in EXPERIMENTS}
        _draw_times(root, EXPERIMENTS[:1])  # imports and the font cache, once
        draws = _draw_times(root, EXPERIMENTS)
        for e in EXPERIMENTS:
            png, both = draws[e]
            ok = png <= 1.0 or png <= compute[e]
            rows.append((f"figures of {e} (PNG)", compute[e] / png if png else float("inf"),
                         f"PNG {png:.2f} s, with PDF {both:.2f} s, computation {compute[e]:.2f} s; target (<= 1 s or "
                         f"<= computation): {'holds' if ok else 'MISSED'}"))
        for flags, label in (((), "with figures"), (("--no-pdf",), "PNG only"), (("--no-figures",), "no figures")):
            wall, comp = float("inf"), float("nan")
            for _ in range(3):
                t0 = time.perf_counter()
                _cli("run", "swim", "--force", *flags, "--results", str(root), env=env)
                w = time.perf_counter() - t0
                if w < wall:
                    wall = w
                    comp = json.loads((root / "swim" / "manifest.json").read_text())["timings"]["analysis_s"]
            rows.append((f"run swim --force, {label}", comp / wall,
                         f"{wall:.2f} s wall against {comp:.2f} s of computation ({wall / comp:.1f}x); target <= 2x: "
                         f"{'holds' if wall <= 2 * comp else 'MISSED'}"))
    return rows


if __name__ == "__main__":
    for row in main():
        print(row)
