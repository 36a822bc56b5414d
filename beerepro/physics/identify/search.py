"""Search of a parameter box for sets that meet every observation: refinement, Pareto front, conflicts.

Coordinates are those of the unit cube of the box (0 = low end of a range, 1 = high end).  The model
is reached only through ``evaluate(list of unit points) -> list of residual vectors``, so the caller
decides how points are run (serially, a process pool or a Dask cluster), and each point's result
depends on that point alone.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
from scipy.optimize import least_squares

Evaluate = Callable[[Sequence[np.ndarray]], Sequence[np.ndarray]]


@dataclass
class Refinement:
    start: np.ndarray          # unit point it started from
    best: np.ndarray           # unit point with the smallest sum of squared residuals found
    residuals: np.ndarray      # at best
    points: list[np.ndarray]   # every point evaluated, in order
    values: list[np.ndarray]   # their residual vectors
    message: str


def refine(evaluate: Evaluate, start, *, dims: Sequence[int], max_evaluations: int, step: float = 0.02
           ) -> Refinement:
    """Local least-squares refinement (scipy ``least_squares``, trust-region reflective, bounds [0, 1]).

    Only the coordinates ``dims`` move; the rest stay at ``start``.  The Jacobian is a forward
    difference of ``step`` (backward at the upper bound), its columns evaluated as one batch.
    ``max_evaluations`` bounds the model evaluations of the whole refinement.
    """
    start = np.clip(np.asarray(start, float), 0.0, 1.0)
    dims = list(dims)
    points: list[np.ndarray] = []
    values: list[np.ndarray] = []
    cache: dict[bytes, np.ndarray] = {}

    class _Budget(Exception):
        pass

    def full(z):
        u = start.copy()
        u[dims] = np.clip(z, 0.0, 1.0)
        return u

    def batch(zs):
        todo = [full(z) for z in zs]
        new = [u for u in todo if u.tobytes() not in cache]
        if len(points) + len(new) > max_evaluations:
            raise _Budget
        for u, r in zip(new, evaluate(new)):
            r = np.asarray(r, float)
            cache[u.tobytes()] = r
            points.append(u)
            values.append(r)
        return [cache[u.tobytes()] for u in todo]

    def fun(z):
        return batch([z])[0]

    def jac(z):
        steps = [(-step if zi + step > 1.0 else step) for zi in z]
        cols = []
        for i, h in enumerate(steps):
            zz = np.array(z, float)
            zz[i] += h
            cols.append(zz)
        r0 = fun(z)
        rs = batch(cols)
        return np.column_stack([(r - r0) / h for r, h in zip(rs, steps)]) if rs else np.zeros((r0.size, 0))

    z0 = start[dims]
    message = "no refinement (no dimension or budget)"
    if dims and max_evaluations >= 1:
        try:
            sol = least_squares(fun, z0, jac=jac, bounds=(0.0, 1.0), method="trf", x_scale=1.0,
                                max_nfev=max(1, max_evaluations))
            message = sol.message
        except _Budget:
            message = f"stopped at the budget of {max_evaluations} evaluations"
    if not points:
        return Refinement(start, start, np.full(0, np.nan), points, values, message)
    cost = [float(np.sum(r ** 2)) if np.all(np.isfinite(r)) else np.inf for r in values]
    k = int(np.argmin(cost))
    return Refinement(start, points[k], values[k], points, values, message)


def total(r: np.ndarray) -> np.ndarray:
    """Sum of squared residuals of each row (NaN rows: +inf)."""
    r = np.atleast_2d(np.asarray(r, float))
    t = np.sum(r ** 2, axis=1)
    return np.where(np.isfinite(t), t, np.inf)


def best_index(r: np.ndarray, near_value: np.ndarray, near_target: float) -> int:
    """The identified row of a set of runs: least summed squared residual (:func:`total`), ties broken by
    the observation value nearest its target (``near_value`` per row, NaN last).  The analysis and the
    README's Text S5 block both pick with this."""
    dev = np.abs(np.asarray(near_value, float) - near_target)
    return int(np.lexsort((np.nan_to_num(dev, nan=np.inf), total(r)))[0])


def pareto_mask(r: np.ndarray) -> np.ndarray:
    """Rows of ``r`` (residuals, smaller is better) that no other row dominates."""
    r = np.atleast_2d(np.asarray(r, float))
    r = np.where(np.isfinite(r), r, np.inf)
    keep = np.ones(len(r), bool)
    for i in range(len(r)):
        dominated = np.all(r <= r[i], axis=1) & np.any(r < r[i], axis=1)
        keep[i] = not dominated.any()
    return keep


def conflicts(satisfied: np.ndarray) -> list[tuple[int, int]]:
    """Pairs (i, j) of observations that some sets meet one at a time but no set meets together.

    ``satisfied`` is a (sets, observations) boolean array.
    """
    s = np.asarray(satisfied, bool)
    out = []
    for i in range(s.shape[1]):
        for j in range(i + 1, s.shape[1]):
            if s[:, i].any() and s[:, j].any() and not (s[:, i] & s[:, j]).any():
                out.append((i, j))
    return out
