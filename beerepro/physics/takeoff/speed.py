"""Text S4 / Fig. S6 D/E: take-off speed of tracked trials, group statistics, reductions.

:func:`fit_initial_velocity` fits one trial; :func:`solve` does a whole data set: every
trial, mean ± std per group, and the percent reduction between groups with a bootstrap
interval.  SI units.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...params import integer, quantity
from .signals import DataError, check_time


@dataclass
class SpeedFit:
    """Initial velocity of one trial from a ballistic fit over the early flight window."""

    vx: float
    vz: float
    vx_stderr: float
    vz_stderr: float
    t_start: float
    t_end: float
    n_points: int
    rms_x: float
    rms_z: float
    drag_correction_z: float  # vz with drag minus vz with gravity only (m/s)
    drag_correction_x: float


def clearance_time(t: np.ndarray, z: np.ndarray, clearance_height: float) -> float:
    """First time the tracked point has risen ``clearance_height`` above its position at
    the first sample (linear interpolation); raises if it never does."""
    rise = z - z[0]
    above = np.flatnonzero(rise >= clearance_height)
    if above.size == 0:
        raise DataError(f"the tracked point never rises {clearance_height * 1e3:g} mm above its start "
                        f"(highest: {rise.max() * 1e3:.3g} mm): it does not clear the water", "position")
    i = int(above[0])
    if i == 0:
        return float(t[0])
    f = (clearance_height - rise[i - 1]) / (rise[i] - rise[i - 1])
    return float(t[i - 1] + f * (t[i] - t[i - 1]))


def fit_initial_velocity(t, x, z, *, clearance_height: float, window: float, gravity: float,
                         drag_per_mass: float = 0.0, min_points: int = 4) -> SpeedFit:
    """Horizontal and vertical speed at the moment the body clears the water.

    Over the window [t_c, t_c + ``window``] after the tracked point has risen
    ``clearance_height`` above its starting position, the model is ballistic with
    known accelerations: x = x0 + vx s + a_x s²/2, z = z0 + vz s + a_z s²/2
    (s = t − t_c), fitted by linear least squares for (x0, vx), (z0, vz); standard
    errors from the residual variance.  Pass 1 uses gravity only (a_x = 0,
    a_z = −g); pass 2 adds quadratic air drag as a known deceleration,
    a = −k |v| v with k = ``drag_per_mass`` = ½ ρ C_D A / m and v from pass 1
    (the window is short, so the drag is nearly constant over it).  The change
    between the passes (about k |v| v · window / 2) is returned, so one can see
    how much drag matters against the standard error.
    """
    t = check_time(t)
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    if t.size < min_points:
        raise DataError(f"a trajectory needs at least {min_points} points; it has {t.size}")
    tc = clearance_time(t, z, clearance_height)
    m = (t >= tc) & (t <= tc + window * (1 + 1e-9))
    n = int(m.sum())
    if n < min_points:
        raise DataError(f"only {n} tracked point(s) in the fit window {tc * 1e3:.3g}–{(tc + window) * 1e3:.3g} ms "
                        f"(need {min_points}); lengthen the window or track more frames")
    s = t[m] - tc
    X = np.column_stack([np.ones(n), s])
    XtXi = np.linalg.inv(X.T @ X)

    def line(y):
        beta = XtXi @ (X.T @ y)
        r = y - X @ beta
        dof = n - 2
        s2 = float(r @ r) / dof if dof > 0 else float("nan")
        return float(beta[1]), float(np.sqrt(s2 * XtXi[1, 1])), float(np.sqrt(np.mean(r ** 2)))

    vx0 = line(x[m])[0]
    vz0 = line(z[m] + 0.5 * gravity * s ** 2)[0]
    sp = float(np.hypot(vx0, vz0))
    ax = -drag_per_mass * sp * vx0
    az = -gravity - drag_per_mass * sp * vz0
    vx, sx, rx = line(x[m] - 0.5 * ax * s ** 2)
    vz, sz, rz = line(z[m] - 0.5 * az * s ** 2)
    return SpeedFit(vx, vz, sx, sz, tc, float(s[-1] + tc), n, rx, rz, vz - vz0, vx - vx0)


def group_stats(values: np.ndarray) -> tuple[float, float]:
    """Mean and sample standard deviation (ddof = 1; NaN for a single value)."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return float("nan"), float("nan")
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else float("nan")


def percent_reduction(a: np.ndarray, b: np.ndarray) -> float:
    """How much lower the mean of ``b`` is than the mean of ``a``: 100 (1 − mean b / mean a)."""
    return 100.0 * (1.0 - float(np.mean(b)) / float(np.mean(a)))


def bootstrap_reduction(a, b, rng: np.random.Generator, n_boot: int = 10000, level: float = 0.95,
                        a_err=None, b_err=None) -> tuple[float, float]:
    """Percentile bootstrap interval of :func:`percent_reduction`.

    Trials are resampled with replacement within each group.  A group of one
    trial cannot show trial-to-trial scatter; its value is then redrawn from
    its measurement error (``a_err``/``b_err``, the fit standard errors) so that
    the interval is not falsely of zero width for that group.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)

    def draw(v, err):
        if v.size > 1:
            idx = rng.integers(0, v.size, size=(n_boot, v.size))
            return v[idx].mean(axis=1)
        e = 0.0 if err is None else float(np.asarray(err, dtype=float).ravel()[0])
        return v[0] + e * rng.standard_normal(n_boot)

    ma, mb = draw(a, a_err), draw(b, b_err)
    red = 100.0 * (1.0 - mb / ma)
    lo, hi = np.percentile(red, [50 * (1 - level), 50 * (1 + level)])
    return float(lo), float(hi)


def comparison_pairs(groups: list[str]) -> list[tuple[str, str]]:
    """(from, to) pairs: each ``X-sealed`` to ``X-openings`` when both exist; else each later group
    against the first one (file order)."""
    pairs = []
    for g in groups:
        if g.endswith("sealed"):
            other = g[: -len("sealed")] + "openings"
            if other in groups:
                pairs.append((g, other))
    if not pairs and len(groups) > 1:
        pairs = [(groups[0], g) for g in groups[1:]]
    return pairs


# --------------------------------------------------------------------- the Fig. S6 D/E analysis as one solve


@dataclass(frozen=True)
class TakeoffSpeedParams:
    """Inputs of the take-off speed fits (SI)."""

    clearance_height: float = quantity("mm", "rise of the tracked point above its start before the fit window "
                                             "opens (the body has left the water)", positive=True)
    fit_window: float = quantity("ms", "length of the early-flight fit window", positive=True)
    gravity: float = quantity("m/s^2", "g", positive=True, symbol="g")
    air_density: float = quantity("kg/m^3", "air density (drag correction)", min=0)
    drag_coefficient: float = quantity("1", "drag coefficient of the body in air (drag correction)", min=0)
    frontal_area: float = quantity("mm^2", "area presented to the air flow (drag correction)", min=0)
    body_mass: float = quantity("mg", "mass of the tracked body (drag correction)", positive=True)
    bootstrap_samples: int = integer("bootstrap resamples for the reduction intervals", min=100, max=1_000_000)
    confidence: float = quantity("1", "confidence level of the bootstrap intervals", positive=True, max=0.999)

    @property
    def drag_per_mass(self) -> float:
        """k = ½ ρ C_D A / m (1/m), the air-drag deceleration per speed squared."""
        return 0.5 * self.air_density * self.drag_coefficient * self.frontal_area / self.body_mass


@dataclass(frozen=True)
class Trial:
    """One tracked take-off: time from ignition, horizontal and vertical position (s, m)."""

    name: str
    group: str
    t: np.ndarray
    x: np.ndarray
    z: np.ndarray


@dataclass(frozen=True)
class TrialFit:
    trial: str
    group: str
    fit: SpeedFit

    @property
    def speed(self) -> float:
        return float(np.hypot(self.fit.vx, self.fit.vz))


@dataclass(frozen=True)
class GroupStats:
    """Mean ± sample std of |vx| and vz over a group's trials (std NaN for one trial)."""

    group: str
    n_trials: int
    vx_abs_mean: float
    vx_abs_std: float
    vz_mean: float
    vz_std: float
    first_trial: str
    first_vz: float  # vz of the group's first trial (the paper's examples)

    @property
    def single(self) -> bool:
        return self.n_trials == 1


@dataclass(frozen=True)
class Reduction:
    """100 (1 − mean|v|_to / mean|v|_from) along one axis, with its bootstrap interval (%)."""

    from_group: str
    to_group: str
    axis: str  # "horizontal" or "vertical"
    reduction_pct: float
    ci_low_pct: float
    ci_high_pct: float
    confidence: float
    one_trial_group: bool  # a group of one trial: only its fit error enters the interval


@dataclass(frozen=True)
class TakeoffSpeedResult:
    drag_per_mass: float
    fits: tuple[TrialFit, ...]
    groups: tuple[GroupStats, ...]  # in order of first appearance
    reductions: tuple[Reduction, ...]
    max_drag_correction_over_stderr: float  # max |drag correction of vz| / vz standard error
    max_drag_correction_vz: float
    median_vz_stderr: float

    @property
    def group_order(self) -> list[str]:
        return [g.group for g in self.groups]

    def group(self, name: str) -> GroupStats | None:
        return next((g for g in self.groups if g.group == name), None)

    def pooled_vz_over_vx(self, prefix: str) -> float:
        """Pooled mean vz over pooled mean |vx| of the trials whose group starts with ``prefix`` (NaN if none)."""
        f = [tf.fit for tf in self.fits if tf.group.startswith(prefix)]
        if not f:
            return float("nan")
        return float(np.mean([x.vz for x in f]) / np.mean(np.abs([x.vx for x in f])))


def solve(p: TakeoffSpeedParams, trials: list[Trial], rng: np.random.Generator) -> TakeoffSpeedResult:
    """Fit every trial, then group statistics and the reductions between groups (bootstrap with ``rng``).

    A trial that cannot be fitted raises :class:`DataError` naming the trial.
    """
    k = p.drag_per_mass
    fits = []
    for tr in trials:
        try:
            f = fit_initial_velocity(tr.t, tr.x, tr.z, clearance_height=p.clearance_height, window=p.fit_window,
                                     gravity=p.gravity, drag_per_mass=k)
        except DataError as exc:
            raise DataError(f"trial {tr.name}: {exc}", exc.signal) from None
        fits.append(TrialFit(tr.name, tr.group, f))
    order = list(dict.fromkeys(tf.group for tf in fits))
    by_group = {g: [tf for tf in fits if tf.group == g] for g in order}
    groups = []
    for g in order:
        d = by_group[g]
        mx, sx = group_stats(np.abs([tf.fit.vx for tf in d]))
        mz, sz = group_stats([tf.fit.vz for tf in d])
        groups.append(GroupStats(g, len(d), mx, sx, mz, sz, d[0].trial, d[0].fit.vz))
    reductions = []
    for a, b in comparison_pairs(order):
        da, db = by_group[a], by_group[b]
        for axis, v, se in (("horizontal", "vx", "vx_stderr"), ("vertical", "vz", "vz_stderr")):
            va = np.abs([getattr(tf.fit, v) for tf in da])
            vb = np.abs([getattr(tf.fit, v) for tf in db])
            r = percent_reduction(va, vb)
            lo, hi = bootstrap_reduction(va, vb, rng, p.bootstrap_samples, p.confidence,
                                         np.array([getattr(tf.fit, se) for tf in da]),
                                         np.array([getattr(tf.fit, se) for tf in db]))
            reductions.append(Reduction(a, b, axis, r, lo, hi, p.confidence, len(da) == 1 or len(db) == 1))
    dz = np.array([tf.fit.drag_correction_z for tf in fits])
    sez = np.array([tf.fit.vz_stderr for tf in fits])
    return TakeoffSpeedResult(k, tuple(fits), tuple(groups), tuple(reductions),
                              float((np.abs(dz) / sez).max()), float(np.abs(dz).max()), float(np.median(sez)))
