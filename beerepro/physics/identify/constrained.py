"""Constrained search of a box of unknowns: many starts, CMA-ES from each, and a 1-D drive solve per point.

Identification is treated as constrained optimisation.  A point of the box is judged by

- ``objective``: the quantity to make as small as possible (for Text S5: the 9 Hz pitch amplitude over its
  bound, at the drive solved for the ascent target);
- ``violations``: one non-negative number per observation, 0 when it is met (in units of its tolerance).

A point is *feasible* when every violation is 0 and the objective is at most 1 (the bound).  The search
minimises the penalised merit :func:`merit`, which is the objective where every other constraint holds and
grows with every violation elsewhere, so that from each start CMA-ES (Hansen's ``cma`` package) converges
to the smallest objective the constraints allow near it.  That minimum, from every start, is the evidence a
conclusion of infeasibility needs; a feasible point, checked again at reference settings, is the evidence
of feasibility.

Coordinates are those of the unit cube (0: low end of a range, 1: high end).  The model is reached only
through ``evaluate(list of unit points, list of hints) -> list of (objective, violations[, hint])``, called
with the populations of every running start at once, so the caller decides how points run (serially, a
process pool or a Dask cluster) and each point's result depends on that point and its hint alone.  A hint
is what the evaluation of its start's best point so far returned third (None before): the Text S5 search
passes the drive solved there, a first guess for the next root find.

:func:`solve_drive` is the 1-D root find a point uses for the drive: the ascent target is met exactly at
every point, and the search moves in the remaining dimensions.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np

Evaluate = Callable[[Sequence[np.ndarray], Sequence[object]], Sequence[tuple]]

#: weight of the summed violations in the merit: a point violating any observation by its whole tolerance
#: scores worse than any point that meets them all (the objective of a met point is below this)
PENALTY = 10.0


def merit(objective: float, violations) -> float:
    """The penalised merit CMA-ES minimises: ``objective + PENALTY * sum(violations)`` (inf if not finite)."""
    v = np.asarray(violations, float)
    m = float(objective) + PENALTY * float(np.sum(v)) if v.size else float(objective)
    return m if math.isfinite(m) else math.inf


def feasible(objective: float, violations, bound: float = 1.0) -> bool:
    """Every violation 0 and the objective at most ``bound``."""
    v = np.asarray(violations, float)
    return bool(math.isfinite(objective) and objective <= bound and np.all(v == 0))


# ----------------------------------------------------------------------------- starts


def corner_starts(n: int, d: int, corner_dims: Sequence[int], seed: int) -> np.ndarray:
    """``n`` start points in the unit cube of ``d`` dimensions, spread over every unknown.

    The first ones put the ``corner_dims`` unknowns (the most sensitive) on the corners of their sub-box
    (all 2^k of them, in a seeded order, as many as fit in ``n``), then on the centres of its faces
    (one unknown at 0 or 1, the others at 1/2); the rest of ``n`` are a scrambled Sobol' set over all
    unknowns.  Every other coordinate of a corner or face start comes from that Sobol' set too, so no two
    starts share their free coordinates.
    """
    from scipy.stats import qmc

    if n < 1 or d < 1:
        raise ValueError("need at least one start and one dimension")
    dims = list(dict.fromkeys(int(k) for k in corner_dims))
    if any(k < 0 or k >= d for k in dims):
        raise ValueError(f"corner dimensions must lie in 0..{d - 1}")
    base = qmc.Sobol(d, scramble=True, seed=np.random.default_rng([seed, 1])).random(1 << max(0, (n - 1).bit_length()))
    X = base[:n].copy()
    k = len(dims)
    rng = np.random.default_rng([seed, 2])
    specials: list[np.ndarray] = []
    if k:
        corners = np.array([[(c >> j) & 1 for j in range(k)] for c in range(1 << k)], float)
        specials += list(corners[rng.permutation(len(corners))])
        faces = []
        for j in range(k):
            for side in (0.0, 1.0):
                f = np.full(k, 0.5)
                f[j] = side
                faces.append(f)
        specials += faces
    for i, s in enumerate(specials[:n]):
        X[i, dims] = s
    return X


# ----------------------------------------------------------------------------- the drive, solved per point


@dataclass(frozen=True)
class DriveSolution:
    drive: float                 # the drive meeting the target (NaN: the target is out of reach in [low, high])
    value: float                 # what was measured there (or the closest reached)
    tried: tuple[tuple[float, float], ...]  # every (drive, value) run, in order
    converged: bool


def solve_drive(measure: Callable[[float], float], target: float, low: float, high: float, *, guess: float | None = None,
                tol: float, max_runs: int = 12) -> DriveSolution:
    """The drive in [low, high] at which ``measure(drive)`` (increasing with the drive) equals ``target``.

    Regula falsi (Illinois variant) on a bracket: from ``guess`` (default the mid-range) the bracket
    grows toward the target by steps that start at a twentieth of the range and double (a secant step
    when two runs are known), then closes until a run is within ``tol`` of the target.  A run returning NaN counts as below the target (a run that fails does not
    swim).  NaN drive when even ``high`` stays below the target, or ``low`` already exceeds it.
    """
    if not low < high:
        raise ValueError("need low < high")
    tried: list[tuple[float, float]] = []

    def run(a: float) -> float:
        v = float(measure(a))
        tried.append((a, v))
        return v if math.isfinite(v) else -math.inf

    def done(a, v, ok):
        return DriveSolution(a, v, tuple(tried), ok)

    a0 = min(max(guess if guess is not None else 0.5 * (low + high), low), high)
    v0 = run(a0)
    if abs(v0 - target) <= tol:
        return done(a0, v0, True)
    step = 0.05 * (high - low)

    def next_step(a, v, a_prev, v_prev, direction):
        """The next bracket-growing step: a secant step toward the target when it points that way and is
        at least the current step, else the current step (which then doubles)."""
        nonlocal step
        if a_prev is not None and math.isfinite(v) and math.isfinite(v_prev) and v != v_prev:
            s_ = (target - v) * (a - a_prev) / (v - v_prev)
            if s_ * direction > 0:
                return direction * max(abs(s_) * 1.1, step)
        out = direction * step
        step *= 2.0
        return out

    # bracket: (a_lo, v_lo) below the target, (a_hi, v_hi) above
    if v0 < target:
        a_lo, v_lo = a0, v0
        a_hi = v_hi = None
        a, v, a_prev, v_prev = a0, v0, None, None
        while a < high and len(tried) < max_runs:
            a_new = min(high, a + next_step(a, v, a_prev, v_prev, +1))
            a_prev, v_prev = a, v
            a = a_new
            v = run(a)
            if abs(v - target) <= tol:
                return done(a, v, True)
            if v > target:
                a_hi, v_hi = a, v
                break
            a_lo, v_lo = a, v
        if a_hi is None:
            return done(float("nan"), v_lo, False)
    else:
        a_hi, v_hi = a0, v0
        a_lo = v_lo = None
        a, v, a_prev, v_prev = a0, v0, None, None
        while a > low and len(tried) < max_runs:
            a_new = max(low, a + next_step(a, v, a_prev, v_prev, -1))
            a_prev, v_prev = a, v
            a = a_new
            v = run(a)
            if abs(v - target) <= tol:
                return done(a, v, True)
            if v < target:
                a_lo, v_lo = a, v
                break
            a_hi, v_hi = a, v
        if a_lo is None:
            return done(float("nan"), v_hi, False)
    side = 0
    while len(tried) < max_runs:
        if math.isfinite(v_lo):
            flo, fhi = v_lo - target, v_hi - target
            a = (a_lo * fhi - a_hi * flo) / (fhi - flo)
        else:
            a = 0.5 * (a_lo + a_hi)  # a failed run below: bisect until the bracket's low end has a value
        if not (a_lo < a < a_hi):
            a = 0.5 * (a_lo + a_hi)
        v = run(a)
        if abs(v - target) <= tol:
            return done(a, v, True)
        if v < target:
            a_lo, v_lo = a, v
            if side == -1:
                v_hi = target + 0.5 * (v_hi - target)  # Illinois: halve the stale end's weight
            side = -1
        else:
            a_hi, v_hi = a, v
            if side == 1:
                v_lo = target + 0.5 * (v_lo - target) if math.isfinite(v_lo) else v_lo
            side = 1
    best = min(tried, key=lambda t: abs(t[1] - target) if math.isfinite(t[1]) else math.inf)
    return done(best[0], best[1], False)


# ----------------------------------------------------------------------------- CMA-ES from many starts


#: The stops that mean convergence: CMA-ES's merits flat to ``tolfun`` (population and recent best) or its step
#: below ``tolx`` in every direction, or a plateau (:func:`plateaued`: the best merit improved by less than the
#: plateau's tolerance over its last generations, the criterion a noisy merit can meet).  CMA-ES's other stops
#: (a flat fitness of failed runs, a coordinate with no effect, an ill-conditioned covariance, stagnation) end
#: a start without showing it reached a minimum.
CONVERGED_STOPS = frozenset({"tolfun", "tolx", "plateau"})


def converged_stop(stop: str) -> bool:
    """Whether a start's stop reason (cma's stop keys joined by commas) includes CMA-ES's convergence
    (:data:`CONVERGED_STOPS`): not its budget, not a feasible point found, not a degenerate stop, not
    still running."""
    return bool(CONVERGED_STOPS & set(str(stop).split(",")))


def plateaued(history: Sequence[float], generations: int, tolerance: float) -> bool:
    """Whether the best merit after each generation (``history``, never increasing) improved by less than
    ``tolerance`` over the last ``generations`` generations.  A merit whose every evaluation carries noise (the
    solver's step control, the drive solve's tolerance) keeps the spread of a population from ever falling
    under a tolerance finer than that noise, so cma's ``tolfun`` never stops it; a best value that has stopped
    falling can.  The noise biases the best value low, so a plateau's value is, if anything, below the
    minimum: as evidence that the minimum is above a bound, it errs on the safe side."""
    if generations <= 0 or len(history) <= generations:
        return False
    return bool(history[-generations - 1] - history[-1] < tolerance)


@dataclass
class StartRun:
    start: np.ndarray                       # unit point it started from
    best: np.ndarray                        # unit point of the smallest merit seen
    best_objective: float
    best_violations: np.ndarray
    best_merit: float
    evaluations: int = 0
    generations: int = 0
    stop: str = ""
    history: list[float] = field(default_factory=list)   # best merit after each generation
    hint: object = None                     # what the evaluation of its best point returned third
    best_at: int = -1                       # index of ``best`` in the outcome's points (-1: no finite merit yet)

    @property
    def feasible(self) -> bool:
        return feasible(self.best_objective, self.best_violations)

    @property
    def converged(self) -> bool:
        """CMA-ES stopped on its own criteria (step size or merit flat), not on the budget or a feasible point."""
        return converged_stop(self.stop)


@dataclass
class SearchOutcome:
    runs: list[StartRun]
    points: list[np.ndarray]            # every unit point evaluated, in order
    values: list[tuple[float, np.ndarray]]
    start_of: list[int]                 # which start each point belongs to
    parents: list[int] = field(default_factory=list)  # of a refinement phase: the start each run continues

    def feasible_points(self) -> list[int]:
        return [i for i, (f, v) in enumerate(self.values) if feasible(f, v)]


def search(evaluate: Evaluate, starts: np.ndarray, *, sigma0: float = 0.15, popsize: int | None = None,
           max_evaluations: int = 200, seed: int = 0, stop_when_feasible: float | None = None,
           tolfun: float = 1e-3, tolx: float = 1e-4, plateau: tuple[int, float] = (0, 0.0),
           hints: Sequence[object] | None = None) -> SearchOutcome:
    """CMA-ES (``cma.CMAEvolutionStrategy``, bounds [0, 1]) from every start, the populations of all the
    running starts evaluated together.

    ``max_evaluations`` bounds each start.  A start stops on CMA-ES's own criteria (``tolfun``: merit
    spread of the recent generations, ``tolx``: step size), on a ``plateau = (generations, tolerance)`` of
    its best merit (:func:`plateaued`; 0 generations: off), on its budget, or (``stop_when_feasible``)
    once a point meets every observation with its objective at most that value, a margin below the bound.
    ``hints``: the first hint of each start (default None).
    """
    import cma

    starts = np.atleast_2d(np.asarray(starts, float))
    d = starts.shape[1]
    opts_base = {"bounds": [0.0, 1.0], "verbose": -9, "tolfun": tolfun, "tolx": tolx, "maxfevals": max_evaluations,
                 "CMA_stds": None}
    if popsize is not None:
        opts_base["popsize"] = int(popsize)
    es_list, runs_ = [], []
    for i, x0 in enumerate(starts):
        opts = dict(opts_base, seed=int(np.random.default_rng([seed, i]).integers(1, 2 ** 31 - 1)))
        es_list.append(cma.CMAEvolutionStrategy(np.clip(x0, 1e-6, 1 - 1e-6).tolist(), sigma0, opts))
        runs_.append(StartRun(x0.copy(), x0.copy(), math.inf, np.full(0, np.nan), math.inf))
    points: list[np.ndarray] = []
    values: list[tuple[float, np.ndarray]] = []
    start_of: list[int] = []
    active = list(range(len(starts)))
    hint: list[object] = list(hints) if hints is not None else [None] * len(starts)
    while active:
        asked = {}
        for i in active:
            asked[i] = [np.clip(np.asarray(x, float), 0.0, 1.0) for x in es_list[i].ask()]
        batch = [x for i in active for x in asked[i]]
        hints = [hint[i] for i in active for _ in asked[i]]
        out = list(evaluate(batch, hints))
        if len(out) != len(batch):
            raise ValueError("evaluate returned a different number of results than points")
        k = 0
        still = []
        for i in active:
            xs = asked[i]
            res = out[k:k + len(xs)]
            k += len(xs)
            ms = []
            r = runs_[i]
            for x, got in zip(xs, res):
                f, v = got[0], np.asarray(got[1], float)
                m = merit(f, v)
                ms.append(m if math.isfinite(m) else 1e12)
                points.append(x)
                values.append((float(f), v))
                start_of.append(i)
                if m < r.best_merit:
                    r.best, r.best_objective, r.best_violations, r.best_merit = x.copy(), float(f), v, m
                    r.best_at = len(points) - 1
                    if len(got) > 2:
                        hint[i] = r.hint = got[2]
            es_list[i].tell(xs, ms)
            r.evaluations += len(xs)
            r.generations += 1
            r.history.append(r.best_merit)
            if stop_when_feasible is not None and feasible(r.best_objective, r.best_violations, stop_when_feasible):
                r.stop = "feasible"
                continue
            if r.evaluations + len(xs) > max_evaluations:
                r.stop = "budget"
                continue
            if plateaued(r.history, *plateau):
                r.stop = "plateau"
                continue
            st = es_list[i].stop()
            if st:
                r.stop = ",".join(sorted(st))
                continue
            still.append(i)
        active = still
    return SearchOutcome(runs_, points, values, start_of)


def multistart(evaluate: Evaluate, starts: np.ndarray, *, sigma0: float = 0.15, popsize: int | None = None,
               max_evaluations: int = 200, refine_starts: int = 5, refine_sigma: float = 0.05,
               refine_evaluations: int = 200, seed: int = 0, stop_when_feasible: float | None = None,
               tolfun: float = 1e-3, tolx: float = 1e-4,
               plateau: tuple[int, float] = (0, 0.0)) -> tuple[SearchOutcome, SearchOutcome | None]:
    """:func:`search` from every start, then (unless one start already found a feasible point) CMA-ES again
    from the best points of the ``refine_starts`` best starts, with the smaller step ``refine_sigma`` and
    ``refine_evaluations`` each: the first phase finds the basins, the second converges in the thin ones.
    Returns both outcomes (the second None when it was not needed)."""
    first = search(evaluate, starts, sigma0=sigma0, popsize=popsize, max_evaluations=max_evaluations, seed=seed,
                   stop_when_feasible=stop_when_feasible, tolfun=tolfun, tolx=tolx, plateau=plateau)
    if refine_starts <= 0 or any(r.feasible for r in first.runs):
        return first, None
    best = sorted(range(len(first.runs)), key=lambda i: (first.runs[i].best_merit, i))[:refine_starts]
    second = search(evaluate, np.array([first.runs[i].best for i in best]), sigma0=refine_sigma, popsize=popsize,
                    max_evaluations=refine_evaluations, seed=seed + 1, stop_when_feasible=stop_when_feasible,
                    tolfun=tolfun, tolx=tolx, plateau=plateau, hints=[first.runs[i].hint for i in best])
    second.parents = best
    return first, second
