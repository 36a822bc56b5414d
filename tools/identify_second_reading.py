"""A second reading of the Text S5 identification with the added-mass length l free over 0-10 mm.

    python tools/identify_second_reading.py OUT [--starts N] [--set NAME=VALUE ...]

Text S5.3.1 sets l to the robot's width, so the shipped box holds it to 5-8 mm (experiments/swim-identify.yaml).
An earlier box let it run from 0 to 10 mm, and a referee found a feasible set there.  This script runs the same
constrained search (`beerepro identify swim`'s, both models, every other range unchanged) on a copy of the spec
whose only change is that range, and writes every table of the search to OUT (nothing under experiments/ or
results/ is touched).  It answers: is the Fig. S2 pair reachable only with l far below the robot's width?
"""
from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
WIDE = ('  added_mass_length: {value: 5 mm, range: [0 mm, 10 mm], symbol: l, source: "second reading only: the box '
        'of the earlier identification; Text S5.3.1 sets l to the robot width"}')


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("--starts", type=int, default=16)
    ap.add_argument("--set", dest="sets", action="append", default=[], metavar="NAME=VALUE")
    a = ap.parse_args(argv)

    from beerepro.api import parse_value
    from beerepro.engine.run import runner, sweep

    with tempfile.TemporaryDirectory() as tmp:
        spec = Path(tmp) / "swim-identify.yaml"
        lines = (REPO / "experiments" / "swim-identify.yaml").read_text(encoding="utf-8").split("\n")
        n = sum(1 for line in lines if line.startswith("  added_mass_length:"))
        if n != 1:
            raise SystemExit("experiments/swim-identify.yaml: expected one added_mass_length assumption")
        spec.write_text("\n".join(WIDE if line.startswith("  added_mass_length:") else line for line in lines),
                        encoding="utf-8")
        shutil.copytree(REPO / "experiments" / "data", Path(tmp) / "data")  # the inputs the spec names
        given = dict(s.split("=", 1) for s in a.sets)
        overrides = {"search": True, "starts": a.starts,
                     **{k: parse_value(v, f"--set {k}") for k, v in given.items()}}
        resolved = runner.prepare(spec, overrides)
        out = runner.execute(resolved, executor=sweep.ProcessExecutor(), write=False)
    a.out.mkdir(parents=True, exist_ok=True)
    for name, table in out.tables.items():
        if name != "trajectories":
            table.to_csv(a.out / f"{name}.csv", index=False)
    (a.out / "notes.md").write_text("\n".join(f"- {n}" for n in out.result.notes) + "\n", encoding="utf-8")
    print("\n".join(out.result.notes))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
