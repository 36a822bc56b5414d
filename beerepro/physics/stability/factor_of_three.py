"""Text S7.2 / Fig. S12 D–F: the readings of the paper's factor of three, as one solve.

The model as printed (steady state at two frequencies), a torque-limited stroke (α0 ∝ 1/f), a
fixed-length simulation from rest, and the calibration search over the unstated (R, R', α0), with the
numbers a direction is judged on (step-doubled resolution, values at the box corners); the judging itself
is engine/claims/direction.py's.  SI units.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy import special

from ...params import integer, quantity
from .calibration import Calibration, Wing, WingBox, calibrate_ratio
from .eq62 import PitchModel, ShootingOptions, natural_frequency, simulate, solve_points, stack, \
    torque_limited_stroke, window_amplitude
from .shooting import SteadyState

#: the paper's factor between the amplitudes at the low and the high frequency
PAPER_FACTOR = 3.0
#: a bias counts as non-zero above this (rad)
BIAS_THRESHOLD = math.radians(0.1)
#: the fraction of the robot's weight the paper gives F_b,b
STATED_BUOYANCY_FRACTION = 0.25


@dataclass(frozen=True)
class FactorOfThreeParams(ShootingOptions, PitchModel):
    """Eq. 62 at its nominal point, the two frequencies of Fig. S12 D/E and the plausible wing box (SI)."""

    robot_mass: float = quantity("mg", "robot mass (weight for the buoyancy fraction)", positive=True, symbol="m")
    gravity: float = quantity("m/s^2", "g", positive=True, symbol="g")
    low_frequency: float = quantity("Hz", "Fig. S12 D frequency", positive=True)
    high_frequency: float = quantity("Hz", "Fig. S12 E frequency", positive=True)
    trace_duration: float = quantity("s", "length of the θ(t) traces from rest (Fig. S12 D/E)", positive=True)
    fixed_duration: float = quantity("s", "length of the fixed-length-from-rest reading", positive=True)
    wing_span_min: float = quantity("mm", "calibration range of R", positive=True)
    wing_span_max: float = quantity("mm", "calibration range of R", positive=True)
    mean_chord_min: float = quantity("mm", "calibration range of R'", positive=True)
    mean_chord_max: float = quantity("mm", "calibration range of R'", positive=True)
    stroke_amplitude_min: float = quantity("deg", "calibration range of α0", positive=True, max=math.pi)
    stroke_amplitude_max: float = quantity("deg", "calibration range of α0", positive=True, max=math.pi)
    calibration_grid: int = integer("grid points per calibrated axis", min=2, max=60)

    def box(self) -> WingBox:
        return WingBox(Wing(self.wing_span_min, self.mean_chord_min, self.stroke_amplitude_min),
                       Wing(self.wing_span_max, self.mean_chord_max, self.stroke_amplitude_max))

    def at(self, frequency: float, **changes) -> PitchModel:
        """The scalar model at ``frequency`` (and any other coefficient changed)."""
        return replace(self, frequency=frequency, **changes)


@dataclass(frozen=True)
class Window:
    """A fixed-length simulation from rest at (low, high) frequency, rad."""

    whole: np.ndarray   # half peak-to-peak over the window
    last: np.ndarray    # over its last period
    mean: np.ndarray    # window mean

    @property
    def ratio_whole(self) -> float:
        return self.whole[0] / self.whole[1]

    @property
    def ratio_last(self) -> float:
        return self.last[0] / self.last[1]


@dataclass(frozen=True)
class FactorOfThreeResult:
    pair: SteadyState                 # steady state at (low, high) frequency, model as printed
    ratio: float                      # amp(low) / amp(high); NaN unless both periodic
    torque_limited_stroke: float      # α0 at the low frequency under α0 ∝ 1/f (rad)
    torque_limited: SteadyState | None  # None when that stroke exceeds 180°
    torque_limited_ratio: float
    window: Window
    calibration: Calibration
    traces: tuple[np.ndarray, np.ndarray] | None  # (t, θ) from rest, each (M, 2): low and high frequency
    natural_frequency: float          # ω0 = √(F_b,b l / A0), rad/s
    buoyancy_weight_fraction: float   # F_b,b / (m g)
    mass_for_stated_fraction: float   # kg: the robot mass for which F_b,b would be 25 % of the weight

    @property
    def periodic(self) -> bool:
        return all(s == "periodic" for s in self.pair.status)

    @property
    def bias_nonzero(self) -> bool:
        lo, hi = self.pair.bias
        return self.periodic and abs(hi) > BIAS_THRESHOLD and abs(lo) > BIAS_THRESHOLD

    @property
    def settling_periods_high(self) -> float:
        """Periods for the slowest mode at the high frequency to decay by e^-10 (Floquet multiplier)."""
        return settling_periods(self.pair.multipliers[1])


#: e-folding times of the slowest mode after which a run from rest counts as settled (its start decayed by e^-10)
SETTLING_E_FOLDS = 10.0


def settling_periods(multipliers) -> float:
    """Periods for the slowest Floquet mode to decay by e^-10 (inf when it does not decay)."""
    m = float(np.abs(multipliers).max())
    return SETTLING_E_FOLDS / -math.log(m) if 0 < m < 1 else math.inf


def torque_limited_points(points, reference_frequency: float) -> list:
    """Each sweep point with its stroke read as torque-limited, α0(f) = α0 · f_ref / f (capped at 180°)."""
    return [replace(q, stroke_amplitude=min(math.pi, float(torque_limited_stroke(q.stroke_amplitude, q.frequency,
                                                                               reference_frequency))))
            for q in points]


def solve(p: FactorOfThreeParams, *, target: float = PAPER_FACTOR, traces: bool = True) -> FactorOfThreeResult:
    """Every reading of the factor of ``target`` between the low and the high frequency; ``traces=False``
    leaves out the θ(t) traces from rest (a figure's data: no reading rests on them; ``traces`` is then None)."""
    f_lo, f_hi = p.low_frequency, p.high_frequency
    pair = solve_points([p.at(f_lo), p.at(f_hi)], p, record=True)
    ok = all(s == "periodic" for s in pair.status)
    ratio = pair.amplitude[0] / pair.amplitude[1] if ok else math.nan
    a_low = float(torque_limited_stroke(p.stroke_amplitude, f_lo, f_hi))
    tl, tl_ratio = None, math.nan
    if a_low <= math.pi:
        tl = solve_points([p.at(f_lo, stroke_amplitude=a_low), p.at(f_hi)], p)
        if all(s == "periodic" for s in tl.status):
            tl_ratio = tl.amplitude[0] / tl.amplitude[1]
    wmodel = stack([p.at(f_lo), p.at(f_hi)])
    window = Window(*window_amplitude(wmodel, p.fixed_duration, n_steps=p.steps_per_period))
    cal = calibrate_ratio(p, p.box(), target=target, f_low=f_lo, f_high=f_hi, n=p.calibration_grid,
                          n_steps=p.steps_per_period)
    traces = simulate(wmodel, p.trace_duration, n_steps=p.steps_per_period) if traces else None
    weight = p.robot_mass * p.gravity
    return FactorOfThreeResult(pair, ratio, a_low, tl, tl_ratio, window, cal, traces, natural_frequency(p),
                               p.buoyancy_force / weight, p.buoyancy_force / (STATED_BUOYANCY_FRACTION * p.gravity))


def box_corners(p: FactorOfThreeParams) -> list[dict]:
    """The eight corners of the plausible (R, R', α0) box, as changes to the model."""
    b = p.box()
    return [{"wing_span": r, "mean_chord": c, "stroke_amplitude": a}
            for r in (b.low.wing_span, b.high.wing_span) for c in (b.low.mean_chord, b.high.mean_chord)
            for a in (b.low.stroke_amplitude, b.high.stroke_amplitude)]


def spread_over_box(p: FactorOfThreeParams, frequencies, corners=None) -> tuple[np.ndarray, np.ndarray]:
    """Half the range of the steady amplitude and bias over the box corners at each frequency (rad).

    NaN where a corner has no periodic orbit.  ``corners``: the :func:`corner_values` at these
    frequencies, if already solved."""
    amp, bias = corner_values(p, frequencies) if corners is None else corners
    half = lambda x: (np.max(x, axis=1) - np.min(x, axis=1)) / 2  # noqa: E731 - NaN stays NaN
    return half(amp), half(bias)


def corner_values(p: FactorOfThreeParams, frequencies) -> tuple[np.ndarray, np.ndarray]:
    """Steady amplitude and bias at each frequency (rows) and each box corner (columns), rad; NaN where a
    corner has no periodic orbit."""
    corners = box_corners(p)
    shape = (len(frequencies), len(corners))
    amp, bias = np.full(shape, np.nan), np.full(shape, np.nan)
    # one solve per corner (each point's orbit is its own): a rerun that moves one bound of the box changes
    # half the corners, and eq. 62's memo gives the other half back unsolved
    for j, c in enumerate(corners):
        ss = solve_points([p.at(f, **c) for f in frequencies], p)
        ok = ss.status == "periodic"
        amp[:, j], bias[:, j] = np.where(ok, ss.amplitude, np.nan), np.where(ok, ss.bias, np.nan)
    return amp, bias


@dataclass(frozen=True)
class FromRest:
    """Fixed-length runs from rest: the window's shape per point, its numerical error, the steps used."""

    window: Window          # whole-window half peak-to-peak, last period's, window mean (rad)
    error: np.ndarray       # |window mean at N − at 2N| (rad), the resolution of ``window.mean``
    steps: np.ndarray       # RK4 steps per period that met the accuracy (0, with NaN results, where none did)


#: a run from rest is accepted when doubling its RK4 steps moves the window mean by less than this (rad)
FROM_REST_ACCURACY = 1e-4


def from_rest(p: FactorOfThreeParams, frequencies, duration: float, *, n_steps: int, corners: bool = False,
              max_refine: int = 3) -> FromRest:
    """Fixed-length simulations of ``duration`` from rest at each frequency (Fig. S12 D/E's reading).

    Arrays of shape (frequencies,), or (frequencies, 8) over the box corners with ``corners``.  Each
    point is checked against the same run with twice the RK4 steps; a point that differs by more than
    ``FROM_REST_ACCURACY`` or is not finite (explicit RK4 beyond its stability limit where the drag is
    strongest) is run again with 2N, 4N, ... steps, up to ``max_refine`` times."""
    changes = box_corners(p) if corners else [{}]
    # one corner at a time (each point's run is its own): a rerun that moves one bound of the box changes
    # half the corners, and eq. 62's memo gives the other half back unsolved
    cols = [_from_rest_models([p.at(f, **c) for f in frequencies], duration, n_steps, max_refine) for c in changes]
    out, err, steps = (np.stack([c[k] for c in cols], axis=-1) for k in range(3))  # corners last
    shape = (len(frequencies), len(changes)) if corners else (len(frequencies),)
    return FromRest(Window(*(out[k].reshape(shape) for k in range(3))), err.reshape(shape), steps.reshape(shape))


def _from_rest_models(models, duration: float, n_steps: int, max_refine: int):
    """:func:`from_rest` for one list of scalar models: ((whole, last, mean) (3, n), error (n,), steps (n,))."""
    n = len(models)
    out = np.full((3, n), np.nan)
    err, steps = np.full(n, np.nan), np.zeros(n, dtype=int)
    todo, N = np.arange(n), n_steps
    coarse = window_amplitude(stack(models), duration, n_steps=N)
    for _ in range(max_refine + 1):
        if not todo.size:
            break
        fine = window_amplitude(stack([models[i] for i in todo]), duration, n_steps=2 * N)
        e = np.abs(coarse[2] - fine[2])
        ok = np.isfinite(e) & np.isfinite(coarse[0]) & (e <= FROM_REST_ACCURACY)
        for k in range(3):
            out[k][todo[ok]] = coarse[k][ok]
        err[todo[ok]], steps[todo[ok]] = e[ok], N
        todo, N, coarse = todo[~ok], 2 * N, tuple(a[~ok] for a in fine)  # the finer run is the next level's coarse
    return out, err, steps


def averaged_bias(p: PitchModel, amplitude) -> np.ndarray:
    """The bias that eq. 62 averaged over one period predicts for a sinusoid of ``amplitude`` (rad):
    with θ = b + a sin ωt the buoyancy term averages to F_b,b l J0(a) sin b, and the drag terms, odd
    in the chord speed, average to nearly zero, so sin b = −τ_o / (F_b,b l J0(a)).  No f enters
    except through a.  NaN where the buoyancy cannot hold τ_o."""
    s = -np.asarray(p.bias_torque) / (np.asarray(p.buoyancy_force) * np.asarray(p.buoyancy_arm)
                                      * special.j0(np.asarray(amplitude, dtype=float)))
    return np.where(np.abs(s) <= 1, np.arcsin(np.clip(s, -1, 1)), np.nan)


def slow_mode_time(frequency, floquet_max_abs) -> np.ndarray:
    """e-folding time (s) of the slowest Floquet mode, −1 / (f ln |μ|max); inf when it does not decay."""
    mu = np.asarray(floquet_max_abs, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where((mu > 0) & (mu < 1), -1.0 / (np.asarray(frequency) * np.log(mu)), np.inf)


def step_doubled(points, opts: ShootingOptions) -> SteadyState:
    """The same orbits with twice the RK4 steps and half the shooting tolerance (for error estimates)."""
    return solve_points(points, ShootingOptions(2 * opts.steps_per_period, opts.tolerance / 2,
                                                opts.warmup_periods))


def resolution(coarse: np.ndarray, fine: np.ndarray, tolerance: float) -> np.ndarray:
    """Numerical error of ``coarse`` by step doubling: |coarse − fine| plus the shooting tolerance (rad)."""
    return np.abs(np.asarray(coarse) - np.asarray(fine)) + tolerance
