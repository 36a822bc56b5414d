"""Designs over the plausible ranges of a spec's assumptions, and sensitivity indices on them.

Pure functions, no spec, file or engine state: a :class:`Range` is one assumption's interval in SI
(with the unit it is shown in); a design is an ``(n, d)`` array of SI values, one row per sample, one
column per range.  Every design is uniform over each range and seeded, so the same call gives the
same array.

- :func:`latin_hypercube`: scipy.stats.qmc.LatinHypercube, scaled to the ranges.
- :func:`saltelli`: SALib's Saltelli extension of a Sobol' sequence (``N (d + 2)`` rows, first-order
  and total indices only); :func:`sobol_indices` reads S1 and ST from model outputs in that order.
- :func:`rank_indices`: first-order and total indices from any design (a Latin hypercube) by rank
  regression: S1 = SRRC² (standardised rank regression coefficient squared) and ST = SRRC² plus the
  share the rank regression leaves unexplained.  Exact for a monotone additive model; otherwise S1
  is what the monotone trend explains and ST an upper bound.
- :func:`rbd_fast_indices`: first-order indices from the runs of any design (SALib RBD-FAST), as the
  identification (``beerepro identify``) reports them;
- :func:`to_unit` / :func:`from_unit` / :func:`largest_gap`: the unit cube of a box, and how well a
  design covers each range (the widest stretch with no sample).

The fragility tool and the identification share every function here.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Range", "latin_hypercube", "saltelli", "sobol_indices", "rank_indices", "rbd_fast_indices", "to_unit",
           "from_unit", "largest_gap", "METHODS"]

METHODS = {
    "lhs": "Latin hypercube (scipy.stats.qmc.LatinHypercube); indices by rank regression of the output on "
           "every assumption: s1 = SRRC^2 (standardised rank regression coefficient squared), st = SRRC^2 + "
           "(1 - R^2 of the rank regression), an upper bound",
    "sobol": "Saltelli design over a scrambled Sobol' sequence (SALib.sample.sobol); Sobol' first-order and "
             "total indices (SALib.analyze.sobol, Jansen estimator)",
}


@dataclass(frozen=True)
class Range:
    """One assumption's plausible interval: ``low``/``high``/``default`` in SI, shown in ``unit``."""

    name: str
    low: float
    high: float
    default: float
    unit: str = ""
    integer: bool = False

    def __post_init__(self):
        if not (np.isfinite(self.low) and np.isfinite(self.high)) or self.low > self.high:
            raise ValueError(f"{self.name}: range must be finite [low, high], got [{self.low}, {self.high}]")

    def scale(self, u: np.ndarray) -> np.ndarray:
        """Map ``u`` in [0, 1] onto the range (rounded for an integer parameter)."""
        x = self.low + np.asarray(u, dtype=float) * (self.high - self.low)
        return np.round(x) if self.integer else x


def _problem(ranges: list[Range]) -> dict:
    # SALib needs b > a; a zero-width range keeps its value after scaling
    return {"num_vars": len(ranges), "names": [r.name for r in ranges],
            "bounds": [[0.0, 1.0] for _ in ranges]}


def latin_hypercube(ranges: list[Range], n: int, seed: int) -> np.ndarray:
    """``n`` Latin-hypercube samples over ``ranges`` (SI), seeded: rows are samples, columns ranges."""
    from scipy.stats import qmc

    if n < 1:
        raise ValueError("need at least one sample")
    try:  # SciPy >= 1.15 names the generator `rng`; earlier releases (down to the 1.13 we allow) `seed`
        lhs = qmc.LatinHypercube(d=len(ranges), rng=np.random.default_rng(seed))
    except TypeError:
        lhs = qmc.LatinHypercube(d=len(ranges), seed=np.random.default_rng(seed))
    u = lhs.random(n)
    return np.column_stack([r.scale(u[:, j]) for j, r in enumerate(ranges)]) if ranges else np.empty((n, 0))


def saltelli(ranges: list[Range], n: int, seed: int) -> np.ndarray:
    """SALib's Saltelli design for first-order and total indices: ``n (d + 2)`` rows (``n`` a power of 2)."""
    from SALib.sample import sobol as sobol_sample

    if n < 2 or n & (n - 1):
        raise ValueError(f"the Saltelli design needs a power of 2 base samples, got {n}")
    u = sobol_sample.sample(_problem(ranges), n, calc_second_order=False, scramble=True, seed=seed)
    return np.column_stack([r.scale(u[:, j]) for j, r in enumerate(ranges)])


def sobol_indices(ranges: list[Range], y: np.ndarray, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """(S1, ST) per range from outputs ``y`` of the :func:`saltelli` design, in its row order.

    A constant output has no variance to share out: both indices are 0 (nothing moves it).
    Rows whose output is not finite make the indices NaN (the design needs every row).
    """
    from SALib.analyze import sobol as sobol_analyze

    y = np.asarray(y, dtype=float)
    d = len(ranges)
    if not np.all(np.isfinite(y)):
        return np.full(d, np.nan), np.full(d, np.nan)
    if np.ptp(y) == 0:
        return np.zeros(d), np.zeros(d)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        si = sobol_analyze.analyze(_problem(ranges), y, calc_second_order=False, num_resamples=100, seed=seed)
    return np.clip(np.asarray(si["S1"]), 0, 1), np.clip(np.asarray(si["ST"]), 0, 1)


def _rank(a: np.ndarray) -> np.ndarray:
    from scipy.stats import rankdata

    return rankdata(a, axis=0)


def rank_indices(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(S1, ST) per column of ``x`` by rank regression on any design (see the module docstring).

    The ranks of ``y`` are regressed on the ranks of every input that varies, all standardised:
    S1_i = SRRC_i² (the share of the output's rank variance that input i explains in that linear model,
    exact for independent inputs) and ST_i = SRRC_i² + (1 − R²), i.e. input i may also carry every bit
    of what the rank model leaves unexplained (an upper bound).  Rows with a non-finite output are left
    out; a constant output (or input) gets 0.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    d = x.shape[1]
    keep = np.isfinite(y)
    x, y = x[keep], y[keep]
    live = np.ptp(x, axis=0) > 0 if len(y) else np.zeros(d, bool)
    if len(y) < live.sum() + 2 or np.ptp(y) == 0:
        return np.zeros(d), np.zeros(d)

    def z(a):
        a = _rank(a)
        return (a - a.mean(axis=0)) / a.std(axis=0)

    zy, zx = z(y), z(x[:, live])
    beta, *_ = np.linalg.lstsq(zx, zy, rcond=None)
    res = zy - zx @ beta
    r2 = 1 - float(res @ res) / float(zy @ zy)
    s1, st = np.zeros(d), np.zeros(d)
    s1[live] = beta ** 2
    st[live] = beta ** 2 + max(0.0, 1 - r2)
    return np.clip(s1, 0, 1), np.clip(st, 0, 1)


def _low_high(ranges: list[Range]) -> tuple[np.ndarray, np.ndarray]:
    return np.array([r.low for r in ranges], float), np.array([r.high for r in ranges], float)


def from_unit(u, ranges: list[Range]) -> np.ndarray:
    """Unit-cube coordinates (0 = low end, 1 = high end of each range) to SI values."""
    lo, hi = _low_high(ranges)
    return lo + np.asarray(u, float) * (hi - lo)


def to_unit(x, ranges: list[Range]) -> np.ndarray:
    """SI values scaled to the unit cube of the ranges (a zero-width range maps to 0)."""
    lo, hi = _low_high(ranges)
    w = np.where(hi > lo, hi - lo, 1.0)
    return (np.asarray(x, float) - lo) / w


def largest_gap(u) -> float:
    """The widest stretch of [0, 1], over all columns of unit-cube points ``u``, holding no point."""
    u = np.atleast_2d(np.asarray(u, float))
    if u.shape[0] == 0:
        return 1.0
    s = np.sort(u, axis=0)
    edges = np.vstack([np.zeros((1, s.shape[1])), s, np.ones((1, s.shape[1]))])
    return float(np.diff(edges, axis=0).max())


def rbd_fast_indices(ranges: list[Range], x, y, seed: int, *, harmonics: int = 10) -> dict[str, np.ndarray]:
    """First-order indices S1 (and their bootstrap confidence) of ``y`` on each column of ``x`` (SI).

    RBD-FAST (SALib ``analyze.rbd_fast``) works on any sample of the box, so it reuses the runs of a
    Latin hypercube.  Rows where ``y`` or ``x`` is not finite are dropped; with no more rows left than
    twice ``harmonics``, or a constant output, the indices are NaN (with fewer rows the estimate is
    meaningless: every index comes out 1).
    """
    from SALib.analyze import rbd_fast

    x = np.atleast_2d(np.asarray(x, float))
    y = np.asarray(y, float)
    ok = np.isfinite(y) & np.all(np.isfinite(x), axis=1)
    d = x.shape[1]
    if int(ok.sum()) <= 2 * harmonics or np.ptp(y[ok]) == 0:
        nan = np.full(d, np.nan)
        return {"S1": nan, "S1_conf": nan.copy()}
    lo, hi = _low_high(ranges)
    problem = {"num_vars": d, "names": [r.name for r in ranges],
               "bounds": [[a, b if b > a else a + 1e-300] for a, b in zip(lo, hi)]}
    with np.errstate(invalid="ignore", divide="ignore"):  # a flat bootstrap resample gives 0/0: NaN, not a warning
        out = rbd_fast.analyze(problem, x[ok], y[ok], M=harmonics, seed=seed, print_to_console=False)
    return {"S1": np.asarray(out["S1"], float), "S1_conf": np.asarray(out["S1_conf"], float)}
