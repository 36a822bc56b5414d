"""Text S4: take-off speed from tracked points, the detonation pressure pulse,
and the impulse–momentum balance of eqs. 2–8.  Pure numerics, SI units
(s, m, m/s, Pa, Pa·s, N, N·s, kg); no I/O.

Conventions
-----------
* Time is measured from ignition (t = 0) unless an ``ignition_time`` is given.
* Pressure is gauge pressure; "zero" is the mean of the samples before
  ignition (the baseline), as for Fig. S7 A/B.
* Problems with the data raise ``ValueError`` with a message meant for a
  person; the analyses turn them into one-line user errors.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import integrate

# --------------------------------------------------------------------------- helpers


def check_time(t: np.ndarray, what: str = "time") -> np.ndarray:
    """``t`` as a float array; raises if it is not strictly increasing."""
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size == 0:
        raise ValueError(f"{what}: no samples")
    d = np.diff(t)
    if np.any(d <= 0):
        i = int(np.flatnonzero(d <= 0)[0])
        raise ValueError(f"{what} is not strictly increasing (sample {i + 2}: {t[i + 1]:.9g} s after {t[i]:.9g} s)")
    return t


def trapezoid_between(t: np.ndarray, y: np.ndarray, a: float, b: float) -> float:
    """∫_a^b y dt of the piecewise-linear interpolant of (t, y); a, b inside [t0, tN]."""
    if b <= a:
        return 0.0
    inside = (t > a) & (t < b)
    tt = np.concatenate([[a], t[inside], [b]])
    yy = np.concatenate([[np.interp(a, t, y)], y[inside], [np.interp(b, t, y)]])
    return float(np.trapezoid(yy, tt))


def moving_average(y: np.ndarray, n: int) -> np.ndarray:
    """Centred moving average over ``n`` samples (edges use the samples available)."""
    if n <= 1:
        return np.asarray(y, dtype=float).copy()
    y = np.asarray(y, dtype=float)
    k = np.ones(n)
    num = np.convolve(y, k, mode="same")
    den = np.convolve(np.ones_like(y), k, mode="same")
    return num / den


# --------------------------------------------------------------------------- 1. take-off speed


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
        raise ValueError(f"the tracked point never rises {clearance_height * 1e3:g} mm above its start "
                         f"(highest: {rise.max() * 1e3:.3g} mm): it does not clear the water")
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
    t = check_time(t, "t_s")
    x = np.asarray(x, dtype=float)
    z = np.asarray(z, dtype=float)
    if t.size < min_points:
        raise ValueError(f"a trajectory needs at least {min_points} points; it has {t.size}")
    tc = clearance_time(t, z, clearance_height)
    m = (t >= tc) & (t <= tc + window * (1 + 1e-9))
    n = int(m.sum())
    if n < min_points:
        raise ValueError(f"only {n} tracked point(s) in the fit window {tc * 1e3:.3g}–{(tc + window) * 1e3:.3g} ms "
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


# --------------------------------------------------------------------------- 2. pressure pulse


def friedlander_pulse(t, *, amplitude: float, t_rise: float, rise_time: float, width: float, decay: float,
                      bubble_period: float, tail_decay: float) -> np.ndarray:
    """Model of an underwater-explosion pressure history at the charge (gauge, Pa).

    * before ``t_rise``: zero;
    * primary pulse, 0 ≤ s = t − t_rise ≤ ``width``: a finite rise (1 − e^(−s/rise_time)) times the
      Friedlander waveform (1 − s/T₊) e^(−b s/T₊) (Friedlander 1946, Proc. R. Soc. A 186:322; the
      exponential-like primary decay of Cole 1948, *Underwater Explosions*, ch. 7);
    * after ``width``: the oscillation of the gas cavity (Cole 1948, ch. 8), a damped sine
      −A e^(−s'/τ) sin(2π s'/T_b), s' = s − T₊, with A set so that pressure and slope are
      continuous at the first zero crossing.

    By construction the pressure rises from zero at ``t_rise`` and first falls below zero at
    ``t_rise + width``, so the positive-pulse width is exactly ``width``.
    """
    t = np.asarray(t, dtype=float)
    s = t - t_rise
    out = np.zeros_like(t)
    T = width
    pos = (s >= 0) & (s <= T)
    sp = s[pos]
    out[pos] = amplitude * (1 - np.exp(-sp / rise_time)) * (1 - sp / T) * np.exp(-decay * sp / T)
    tail = s > T
    A = amplitude * (1 - np.exp(-T / rise_time)) * np.exp(-decay) * bubble_period / (2 * np.pi * T)
    st = s[tail] - T
    out[tail] = -A * np.exp(-st / tail_decay) * np.sin(2 * np.pi * st / bubble_period)
    return out


def friedlander_positive_impulse(*, amplitude: float, rise_time: float, width: float, decay: float) -> float:
    """Closed form of ∫₀^{T₊} of the primary pulse of :func:`friedlander_pulse` (Pa·s)."""
    T = width

    def G(c):
        return 1.0 / c - (1.0 - np.exp(-c * T)) / (c * c * T)

    return float(amplitude * (G(decay / T) - G(decay / T + 1.0 / rise_time)))


@dataclass
class PressureEvents:
    """The four events of Fig. S7 A/B and the positive pulse (SI, baseline-corrected)."""

    baseline: float
    noise: float
    n_baseline: int
    t_ignition: float
    t_rise: float
    t_peak: float
    peak: float
    t_fall: float
    width: float
    impulse: float
    notes: list[str] = field(default_factory=list)

    def table(self) -> list[tuple[str, float, float]]:
        return [("ignition", self.t_ignition, 0.0), ("rise", self.t_rise, 0.0),
                ("peak", self.t_peak, self.peak), ("fall", self.t_fall, 0.0)]


def detect_pressure_events(t, p, *, ignition_time: float = 0.0, rise_fraction: float = 0.05,
                           noise_factor: float = 5.0, smooth_samples: int = 1) -> PressureEvents:
    """Ignition, start of rise, peak and first fall below zero of a pressure trace.

    * baseline (zero): mean of the samples before ``ignition_time`` (0 Pa with a note
      when fewer than 3 such samples exist); noise σ: their standard deviation;
    * peak: the largest (optionally smoothed) pressure after ignition; it must exceed
      ``noise_factor`` σ, else there is no positive pulse;
    * start of rise: the raw pressure last crosses max(``rise_fraction`` × peak,
      ``noise_factor`` σ) on the way to the peak; from there back to the last sample at or
      below zero (linear interpolation to the zero crossing);
    * fall: the first time after the peak the smoothed pressure is below zero, refined (for a
      noisy trace) by the zero of a straight line fitted to the raw samples around it;
    * positive-pulse width = fall − rise; positive impulse = ∫ (p − baseline) dt over
      [rise, fall], on the raw samples (trapezoid, interpolated ends).
    """
    t = check_time(t, "t_s")
    p = np.asarray(p, dtype=float)
    notes: list[str] = []
    pre = t < ignition_time
    nb = int(pre.sum())
    if nb >= 3:
        baseline = float(p[pre].mean())
        noise = float(p[pre].std(ddof=1))
    else:
        baseline, noise = 0.0, 0.0
        notes.append(f"only {nb} sample(s) before ignition: baseline taken as 0 Pa, noise unknown")
    q = p - baseline
    qs = moving_average(q, smooth_samples)
    if smooth_samples > 1 and nb >= 3:
        noise = float(qs[pre].std(ddof=1))
    after = np.flatnonzero(t >= ignition_time)
    if after.size < 3:
        raise ValueError("the trace has fewer than 3 samples after ignition")
    i0 = int(after[0])
    ipk = i0 + int(np.argmax(qs[i0:]))
    peak = float(qs[ipk])
    floor = noise_factor * noise
    if not peak > floor or peak <= 0:
        raise ValueError(f"no positive pulse: the highest pressure after ignition is {peak:.4g} Pa above the "
                         f"baseline, not above {noise_factor:g} σ = {floor:.4g} Pa")
    # rise: last raw sample at/below the threshold before the peak, then back on the raw samples to
    # the last one at/below zero (smoothing would leak a sharp rise earlier by half its window)
    raw_noise = float(q[pre].std(ddof=1)) if nb >= 3 else 0.0
    thr = max(rise_fraction * peak, noise_factor * raw_noise)
    below = np.flatnonzero(q[i0:ipk + 1] <= thr)
    j = i0 + (int(below[-1]) if below.size else 0)
    nonpos = np.flatnonzero(q[i0:j + 1] <= 0)
    if nonpos.size == 0:
        t_rise = float(t[i0])
        notes.append("the pressure is above zero from ignition on: start of rise set to the first sample after ignition")
    else:
        k = i0 + int(nonpos[-1])
        if k + 1 < q.size and q[k + 1] > 0 and q[k] < 0:
            t_rise = float(t[k] + (0 - q[k]) / (q[k + 1] - q[k]) * (t[k + 1] - t[k]))
        else:
            t_rise = float(t[k])
    # fall: first smoothed crossing below zero after the peak, refined by a straight-line fit to the
    # raw samples around it (a noisy signal first dips below zero early; the line's zero does not)
    neg = np.flatnonzero(qs[ipk:] < 0)
    if neg.size == 0:
        raise ValueError("the positive pulse does not end: the pressure never falls below the baseline after the "
                         "peak (record a longer trace)")
    m = ipk + int(neg[0])
    t_fall = float(t[m - 1] + (0 - qs[m - 1]) / (qs[m] - qs[m - 1]) * (t[m] - t[m - 1]))
    if raw_noise > 0:
        h = max(2 * smooth_samples, 20)
        for _ in range(6):
            c = int(np.searchsorted(t, t_fall))
            lo, hi = max(ipk + 1, c - h), min(t.size, c + h + 1)
            if hi - lo < 4:
                break
            slope, icpt = np.polyfit(t[lo:hi] - t_fall, q[lo:hi], 1)
            if slope >= 0:
                break
            cand = t_fall - icpt / slope
            if not (t[ipk] < cand < t[-1]):
                break
            done = abs(cand - t_fall) < 1e-3 * (t[1] - t[0])
            t_fall = float(cand)
            if done:
                break
    impulse = trapezoid_between(t, q, t_rise, t_fall)
    return PressureEvents(baseline, noise, nb, float(ignition_time), t_rise, float(t[ipk]), peak, t_fall,
                          t_fall - t_rise, impulse, notes)


# --------------------------------------------------------------------------- 3. impulse–momentum balance

PROFILES = ("impulse", "linear", "constant")


def cumulative_impulse(t, p) -> np.ndarray:
    """∫_{t0}^{t} p dt at every sample (trapezoid)."""
    return integrate.cumulative_trapezoid(p, t, initial=0.0)


def velocity_profile(kind: str, *, exit_time: float, exit_speed: float, t=None, pressure=None):
    """The robot's velocity u(t) during [0, t_exit] (t from ignition), as a callable.

    ``impulse``: u(t) = v_exit · I(t) / I(t_exit), with I(t) = ∫₀ᵗ P dt the explosion impulse so far
    (eq. 8 with the water taking a fixed share of the impulse: the robot gains speed as the impulse
    arrives, and slows if the pressure turns negative); needs the trace ``t``, ``pressure``.
    ``linear``: u = v_exit t / t_exit (constant acceleration).
    ``constant``: u = v_exit from t = 0 (an upper bound on drag).
    """
    if kind == "linear":
        return lambda s: exit_speed * np.clip(np.asarray(s, dtype=float) / exit_time, 0.0, None)
    if kind == "constant":
        return lambda s: exit_speed * np.ones_like(np.asarray(s, dtype=float))
    if kind == "impulse":
        if t is None or pressure is None:
            raise ValueError("the impulse profile needs the pressure trace")
        t = np.asarray(t, dtype=float)
        keep = t >= 0
        tt = np.concatenate([[0.0], t[keep]]) if t[keep][0] > 0 else t[keep]
        pp = np.interp(tt, t, pressure)
        I = cumulative_impulse(tt, pp)
        Ie = float(np.interp(exit_time, tt, I))
        if not Ie > 0:
            raise ValueError("the explosion impulse before exit is not positive: the impulse profile is undefined")
        return lambda s: exit_speed * np.interp(s, tt, I, left=0.0) / Ie
    raise ValueError(f"unknown velocity profile {kind!r}")


def local_slope(t: np.ndarray, y: np.ndarray, n: int) -> np.ndarray:
    """dy/dt at every sample: slope of a straight line fitted to the ``n`` samples centred on it
    (fewer, one-sided, at the ends); exact for straight lines, any sample spacing."""
    h = max(1, n // 2)
    out = np.empty_like(t)
    for i in range(t.size):
        lo, hi = max(0, i - h), min(t.size, i + h + 1)
        if hi - lo < 2:
            lo, hi = max(0, hi - 2), min(t.size, lo + 2)
        tt = t[lo:hi] - t[i]
        yy = y[lo:hi]
        tm = tt.mean()
        out[i] = float(((tt - tm) * (yy - yy.mean())).sum() / ((tt - tm) ** 2).sum())
    return out


def trajectory_velocity(t, z, *, smooth_samples: int = 7):
    """u(t) = dz/dt of a tracked trajectory (t from ignition), as a callable.

    The slope at each sample is that of a straight line fitted to ``smooth_samples``
    samples around it (pixel noise at 10 kHz would otherwise dominate u²);
    u = 0 before the first sample.
    """
    t = check_time(t, "t_s")
    z = np.asarray(z, dtype=float)
    if t.size < 3:
        raise ValueError(f"a trajectory needs at least 3 points to give a velocity; it has {t.size}")
    u = local_slope(t, z, max(2, smooth_samples))
    return lambda s: np.interp(s, t, u, left=0.0, right=float(u[-1]))


def viscous_impulse(u, exit_time: float, *, wetted_area: float, viscosity: float, kinematic_viscosity: float,
                    method: str = "simpson", n: int = 4001) -> float:
    """∫₀^{t_exit} F_visc dt with eq. 4's F_visc = −A_w μ u / √(π ν t) (N·s).

    The 1/√t singularity at t = 0 is removed by the substitution t = σ² (dt/√t = 2 dσ),
    so the integrand 2 u(σ²) is bounded; it is integrated by composite Simpson on ``n``
    points (``method="simpson"``, robust for sampled, kinked u) or adaptively by
    ``scipy.integrate.quad`` (``method="quad"``, for smooth analytic u).
    """
    root = np.sqrt(exit_time)
    if method == "quad":
        val, _ = integrate.quad(lambda sg: 2.0 * float(u(sg * sg)), 0.0, root, limit=400)
    else:
        sg = np.linspace(0.0, root, n)
        val = float(integrate.simpson(2.0 * np.asarray(u(sg * sg), dtype=float), x=sg))
    return float(-wetted_area * viscosity * val / np.sqrt(np.pi * kinematic_viscosity))


def drag_impulse(u, exit_time: float, *, water_density: float, drag_coefficient: float, area: float,
                 n: int = 4001) -> float:
    """∫₀^{t_exit} F_drag dt with eq. 5's F_drag = −½ ρ C_D u|u| A_t (N·s), on a fine grid."""
    s = np.linspace(0.0, exit_time, n)
    uu = np.asarray(u(s), dtype=float)
    return float(-0.5 * water_density * drag_coefficient * area * np.trapezoid(uu * np.abs(uu), s))


@dataclass
class ImpulseBudget:
    """Eq. 2 integrated over [0, t_exit] and solved for the water momentum (N·s)."""

    terms: dict[str, float]
    robot_momentum: float
    net_impulse: float
    water_momentum: float
    eq8_water_momentum: float


def impulse_budget(t, pressure, u, *, exit_time: float, exit_speed: float, mass: float, top_area: float,
                   wetted_area: float, viscosity: float, kinematic_viscosity: float, water_density: float,
                   drag_coefficient: float, surface_tension: float, beam_length: float,
                   gravity: float) -> ImpulseBudget:
    """Impulse of each force of eq. 2 (eqs. 3–7) over [0, t_exit], and p_w from eq. 2 and eq. 8.

    ``t`` (from ignition) and ``pressure`` (baseline-corrected) are the trace; ``u`` the velocity
    history (callable).  p_w = Σ impulses − m v_exit (eq. 2); eq. 8 keeps only the explosion.
    """
    t = check_time(t, "t_s")
    if exit_time <= 0 or exit_time > t[-1] or t[0] > 0:
        raise ValueError(f"exit time {exit_time * 1e3:.4g} ms is outside the trace "
                         f"({t[0] * 1e3:.4g}–{t[-1] * 1e3:.4g} ms after ignition)")
    terms = {
        "explosion": top_area * trapezoid_between(t, np.asarray(pressure, float), 0.0, exit_time),
        "viscous": viscous_impulse(u, exit_time, wetted_area=wetted_area, viscosity=viscosity,
                                   kinematic_viscosity=kinematic_viscosity),
        "drag": drag_impulse(u, exit_time, water_density=water_density, drag_coefficient=drag_coefficient,
                             area=top_area),
        "surface_tension": -2.0 * surface_tension * beam_length * exit_time,
        "gravity": -mass * gravity * exit_time,
    }
    net = float(sum(terms.values()))
    pm = mass * exit_speed
    return ImpulseBudget(terms, pm, net, net - pm, terms["explosion"] - pm)
