"""Planted-truth recovery of the Text S5 constrained search (beerepro.physics.identify.constrained).

Each planted set is drawn inside the box of the toy model of tests/physics/identify/toy_model.py (six
unknowns, a drive solved per point, a curved valley 0.02 wide beside a broad basin that never meets the
targets); its own measurements become the targets, so a feasible set exists by construction and the
feasible region around it is a thin sliver.  The search is run as the identification runs it (50 starts,
corners and faces of three unknowns, CMA-ES with generations of 8, at most 200 points per start, then the
five best continued with a smaller step) and, as baselines in the same run, its first phase alone and a
search with its restarts skipped: one start at the centre with the budget of the fifty.  Rows: the fraction of planted sets recovered (a point meeting every target), and the mean
number of model evaluations the full search used per planted set.

The planted sets here are of the toy, not of the swimming model: a planted test of the 10-DOF model costs
a whole identification per set (see docs/dynamics.md).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
PLANTED = 10


def main():
    sys.path.insert(0, str(ROOT / "tests" / "physics" / "identify"))
    import toy_model as tm

    from beerepro.physics.identify import constrained as cs

    found = first_only = alone = 0
    evals = []
    for k in range(PLANTED):
        rng = np.random.default_rng([11, k])
        x, target, limit, upright = tm.plant(rng, near_bound=(k % 5 == 0))
        first, second = cs.multistart(tm.evaluator(target, limit, upright), cs.corner_starts(50, tm.D, [0, 4, 5], seed=k),
                                      sigma0=0.15, popsize=8, max_evaluations=200, refine_starts=5, refine_sigma=0.05,
                                      refine_evaluations=400, seed=k, stop_when_feasible=1.0)
        first_only += any(r.feasible for r in first.runs)
        found += any(r.feasible for r in first.runs + (second.runs if second else []))
        evals.append(len(first.points) + (len(second.points) if second else 0))
        one = cs.search(tm.evaluator(target, limit, upright), np.full((1, tm.D), 0.5), sigma0=0.15, popsize=8,
                        max_evaluations=200 * 50, seed=k, stop_when_feasible=1.0)
        alone += one.runs[0].feasible
    return [
        ("planted sets recovered, 50 starts + refinement", found / PLANTED,
         f"{found} of {PLANTED} (every fifth with x0 within 2 % of its bound); mean {np.mean(evals):.0f} evaluations"),
        ("planted sets recovered, first phase alone", first_only / PLANTED,
         f"{first_only} of {PLANTED}: the 50 starts without the refinement of the best five"),
        ("planted sets recovered, restarts skipped", alone / PLANTED,
         f"{alone} of {PLANTED}: one start at the centre with the same total budget"),
    ]


if __name__ == "__main__":
    for row in main():
        print(row)
