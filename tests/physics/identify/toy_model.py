"""A cheap stand-in for the Text S5 model with the same shape of problem, for planted-truth tests of the search.

Six unknowns in the unit cube and a drive ``a`` in [0, 2] solved per point for a target speed:

- speed rises with the drive: ``speed = a (1 + x0) - 0.4 - 0.3 x1``;
- the pitch amplitude is the smaller of a broad basin around the centre of the box, which never meets a
  planted bound, and a thin curved valley ``x2 = 0.1 + 0.8 x3^2`` whose floor rises away from a point near
  a corner of (x4, x5): a region as thin as the Text S5 sliver, and a trap for a search that starts only
  at the centre;
- a second constraint ("upright") holds where ``x5`` is at least a threshold.

Planted sets are drawn on the valley floor; their own measurements become the targets, so each planted set
meets them by construction and the feasible region around it is a sliver.
"""
from __future__ import annotations

import numpy as np

from beerepro.physics.identify import constrained as cs

D = 6
WIDTH = 0.02  # half-width of the valley (unit-cube coordinates) at which the pitch doubles its floor


def valley(x3):
    return 0.1 + 0.8 * x3 ** 2


#: where the valley's floor is lowest, near a corner of (x4, x5): far from the centre of the box
CORNER = (0.9, 0.85)


def pitch(x, a):
    x = np.asarray(x, float)
    basin = 1.0 + np.sum((x[2:] - 0.5) ** 2)
    floor = 0.5 + 4.0 * ((x[4] - CORNER[0]) ** 2 + (x[5] - CORNER[1]) ** 2) + 0.5 * (x[3] - 0.5) ** 2
    off = ((x[2] - valley(x[3])) / WIDTH) ** 2
    return min(basin, floor * (1.0 + off)) * (0.5 + 0.5 * a)


def speed(x, a):
    return a * (1.0 + x[0]) - 0.4 - 0.3 * x[1]


def measure(x, target_speed, tol=1e-4):
    """(drive, speed, pitch) at ``x`` with the drive solved for ``target_speed``."""
    sol = cs.solve_drive(lambda a: speed(x, a), target_speed, 0.0, 2.0, tol=tol, max_runs=40)
    a = sol.drive if np.isfinite(sol.drive) else 2.0
    return a, speed(x, a), pitch(x, a)


def plant(rng, *, near_bound=False):
    """A planted set on the valley floor (``near_bound``: with x0 within 2 % of the box's upper face) and the
    targets it meets: (x, target speed, pitch limit, upright threshold)."""
    x = rng.uniform(0.1, 0.9, D)
    x[3] = rng.uniform(0.3, 0.7)
    x[2] = valley(x[3])
    x[4] = CORNER[0] + rng.uniform(-0.05, 0.05)
    x[5] = CORNER[1] + rng.uniform(-0.05, 0.05)
    if near_bound:
        x[0] = rng.uniform(0.98, 1.0)
    target = float(rng.uniform(0.3, 0.8))
    a, v, p = measure(x, target)
    return x, target, p, float(x[5]) - 0.05


def evaluator(target, limit, upright):
    """The search's evaluate() for the toy: objective pitch / limit, violations (upright shortfall)."""
    calls = []

    def evaluate(us, hints=None):
        out = []
        for u in us:
            calls.append(1)
            a, v, p = measure(u, target)
            out.append((p / limit, np.array([max(0.0, upright - u[5]) / 0.1, abs(v - target) / 0.1 if abs(v - target) > 1e-3 else 0.0]), a))
        return out

    evaluate.calls = calls
    return evaluate
