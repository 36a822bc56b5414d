"""Mutate the physics and require the claims guard to fail: ``make mutations`` (docs/mutations.md).

Each mutation changes one constant, factor or sign in a copy of the committed tree (``git worktree add``),
reruns the experiments it reaches there, and compares their claims and values with the committed
baselines (experiments/claims-baseline.csv, experiments/values-baseline.csv) as ``report --strict`` does.
A mutation that no difference catches is a hole in the guard; the run exits 1 if any is not caught, and
also if an unmutated copy is not clean (so "caught" cannot be a broken copy).

    python tools/mutations.py                 # every mutation
    python tools/mutations.py faraday gravity # some, by id
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Mutation:
    id: str
    what: str
    path: str
    old: str
    new: str
    experiments: tuple[str, ...]


MUTATIONS = (
    Mutation("faraday", "the Faraday constant 0.1 % too large", "beerepro/physics/electrolysis.py",
             "FARADAY = 96485.33212 ", "FARADAY = 96485.33212 * 1.001 ", ("text-s1",)),
    Mutation("lift-coefficient", "the lift of eq. 34 1 % too large", "beerepro/physics/dynamics/kernel_loads.py",
             "lift = -2.0 * cl0 * nv", "lift = -2.0 * 1.01 * cl0 * nv", ("swim", "hover")),
    Mutation("eq62-sign", "the sign of the restoring term F_bb l sin θ of eq. 62",
             "beerepro/physics/stability/_eq62_rhs.py", "+ Fl * np.sin(th) + tau", "- Fl * np.sin(th) + tau",
             ("fig-s12",)),
    Mutation("capillary-factor", "the factor 2 of the capillary height h = 2γ cos θc/(ρ g r) as 1.998",
             "beerepro/physics/capillary.py",
             "return 2.0 * surface_tension * np.cos(contact_angle) / (density * gravity * r)",
             "return 1.998 * surface_tension * np.cos(contact_angle) / (density * gravity * r)", ("fig-s4",)),
    Mutation("gravity", "gravity 1 % weak in the take-off fit (9.8 read as 9.7)", "beerepro/physics/takeoff/speed.py",
             "vz0 = line(z[m] + 0.5 * gravity * s ** 2)[0]", "vz0 = line(z[m] + 0.5 * 0.99 * gravity * s ** 2)[0]",
             ("takeoff-speed",)),
    Mutation("rotation-transposed", "every elementary rotation transposed (the sine's sign swapped)",
             "beerepro/physics/rotations.py", "    R[..., i, j] = -s\n    R[..., j, i] = s",
             "    R[..., i, j] = s\n    R[..., j, i] = -s", ("pose", "swim")),
    Mutation("eq57-coefficient", "eq. 57's damping coefficient a = α2/I 0.1 % too large",
             "beerepro/physics/stability/eq57.py", "return alpha2 / inertia, drag_coefficient",
             "return 1.001 * alpha2 / inertia, drag_coefficient", ("freefall",)),
    Mutation("fit-stderr", "the least-squares standard errors scaled by 0.8", "beerepro/physics/fitting.py",
             "return FitResult(model, names, beta, np.sqrt(np.diag(cov)),",
             "return FitResult(model, names, beta, 0.8 * np.sqrt(np.diag(cov)),", ("plate-resistance",)),
)

# run in the copy: the experiments' claims and values against the committed baselines, as report --strict
CHECK = r"""
import json, sys
import pandas as pd
import beerepro
from beerepro.engine.claims import baseline as b
from beerepro.engine.store.layout import experiments_dir

ids = sys.argv[1:]
claims, values = [], []
for e in ids:
    r = beerepro.run(e, write=False, force=True)
    c = r.claims.astype(str).copy()
    c.insert(0, "experiment", e)
    c["computed_value"] = [v if v in ("true", "false", "nan") else f"{float(v):.10g}" for v in c["computed_value"]]
    claims.append(c)
    values.append(pd.DataFrame([{"experiment": e, "name": n, "value": f"{v.value:.10g}", "unit": v.unit,
                                 "resolution": "" if v.resolution != v.resolution else repr(v.resolution)}
                                for n, v in r.result.values.items()]))
base = pd.read_csv(experiments_dir() / b.BASELINE_NAME, keep_default_na=False, dtype=str)
vbase = pd.read_csv(experiments_dir() / b.VALUES_BASELINE_NAME, keep_default_na=False, dtype=str)
diffs = b.compare(base[base["experiment"].isin(ids)], pd.concat(claims, ignore_index=True))
diffs += b.compare_values(vbase[vbase["experiment"].isin(ids)], b.values_rows(pd.concat(values, ignore_index=True)))
print(json.dumps(diffs))
"""


def _check(tree: Path, experiments) -> list[str]:
    env = dict(os.environ, PYTHONPATH=str(tree), BEEREPRO_PROGRESS="0", BEEREPRO_EXPERIMENTS=str(tree / "experiments"))
    out = subprocess.run([sys.executable, "-c", CHECK, *experiments], cwd=tree, env=env, capture_output=True,
                         text=True, timeout=3600)
    if out.returncode != 0:
        return [f"the mutated run failed: {out.stderr.strip().splitlines()[-1] if out.stderr.strip() else out.returncode}"]
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv: list[str]) -> int:
    chosen = [m for m in MUTATIONS if not argv or m.id in argv]
    unknown = set(argv) - {m.id for m in MUTATIONS}
    if unknown:
        print(f"error: no mutation {', '.join(sorted(unknown))}; known: {', '.join(m.id for m in MUTATIONS)}",
              file=sys.stderr)
        return 2
    holes = 0
    with tempfile.TemporaryDirectory(prefix="beerepro-mutations-") as d:
        tree = Path(d) / "tree"
        subprocess.run(["git", "-C", str(REPO), "worktree", "add", "--detach", "-q", str(tree), "HEAD"], check=True)
        try:
            clean = _check(tree, sorted({e for m in chosen for e in m.experiments}))
            print(f"{'unmutated':22s} {'clean' if not clean else 'NOT CLEAN'}  {clean[:1]}")
            if clean:
                return 1
            for m in chosen:
                f = tree / m.path
                text = f.read_text(encoding="utf-8")
                if text.count(m.old) != 1:
                    print(f"{m.id:22s} STALE: {m.path} no longer holds the line to mutate once")
                    holes += 1
                    continue
                f.write_text(text.replace(m.old, m.new), encoding="utf-8")
                try:
                    diffs = _check(tree, m.experiments)
                finally:
                    f.write_text(text, encoding="utf-8")
                caught = bool(diffs)
                holes += not caught
                print(f"{m.id:22s} {'caught' if caught else 'NOT CAUGHT'} ({len(diffs)} differences) — {m.what}"
                      + (f"; first: {diffs[0]}" if diffs else ""))
        finally:
            subprocess.run(["git", "-C", str(REPO), "worktree", "remove", "--force", str(tree)], check=False)
    return 1 if holes else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
