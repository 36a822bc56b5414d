"""Runs of the Text S5 model as the swim, swim-sweep and hover experiments make them.

:class:`RunSettings` holds how a run is made (duration, initial attitude, solver, output
sampling, the steady window of Text S7.2); :class:`~.params.RobotParams` holds what is
simulated.  Each function here returns every number an experiment reports:

- :func:`swim`: one run from rest, its Text S7.2 summary, the wing loads along it and the
  check of the printed eqs. 12 and 22-26;
- :func:`sweep_point` / :func:`run_point`: one row of a frequency sweep (picklable job);
- :func:`calibrate_amplitude`: the actuator amplitude giving a target ascent speed (Brent's
  method on log A, scipy ``brentq``);
- :func:`hover`: the last period's wing kinematics and the cycle-mean lift against the weight;
- :func:`eq62_beside`: the simplified pitch model of eq. 62 driven with the model's stroke.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from ...params import choice, integer, quantity
from .. import stability as st
from . import kernels, printed
from .kinematics import IAL, IAR, IBL, IBR
from .params import RobotParams
from .simulate import (BACKENDS, METHODS, SUMMARY_ANGLES, UPRIGHT_LIMIT, SimResult, cycle_mean_wing_force, initial_state, simulate,
                       summarize, wing_loads_along)


@dataclass(frozen=True)
class RunSettings:
    """How a run is made (SI; angles in rad)."""

    duration: float = quantity("s", "simulated time from rest", positive=True, max=60.0, default=2.0)
    initial_roll: float = quantity("deg", "φ at t = 0", min=-np.radians(80), max=np.radians(80), symbol="φ0",
                                   default=0.0)
    initial_pitch: float = quantity("deg", "θ at t = 0", min=-np.radians(80), max=np.radians(80), symbol="θ0",
                                    default=0.0)
    initial_yaw: float = quantity("deg", "ψ at t = 0", min=-np.pi, max=np.pi, symbol="ψ0", default=0.0)
    steady_periods: int = integer("K: the steady part is the last K flapping periods", min=1, max=1000,
                                  symbol="K", default=5)
    solver: str = choice(*METHODS, doc="solve_ivp method, or ROS34PW2 (compiled stiff Rosenbrock-W)", default="RK45")
    backend: str = choice(*BACKENDS, doc="right-hand side: the kernels (auto, numba) or the numpy reference route for D and C q̇",
                          default="auto")
    rtol: float = quantity("1", "relative tolerance of the solver", positive=True, max=1e-2, default=1e-4)
    samples_per_period: int = integer("output samples per flapping period", min=4, max=1000, default=40)


def run(P: RobotParams, s: RunSettings, *, clamp_body: bool = False) -> SimResult:
    """One run from rest at the initial attitude of ``s``, with its solver settings."""
    q0, qd0 = initial_state(s.initial_roll, s.initial_pitch, s.initial_yaw)
    return simulate(P, s.duration, q0=q0, qd0=qd0, method=s.solver, rtol=s.rtol,
                    samples_per_period=s.samples_per_period, backend=s.backend, clamp_body=clamp_body)


# ----------------------------------------------------------------------------- swim


@dataclass
class SwimResult:
    sim: SimResult
    summary: dict                          # summarize(): the Text S7.2 summary (rad, m/s)
    upright: bool                          # first Text S7.2 condition over a complete run
    wing_force: np.ndarray                 # (n, 3) world-frame fluid force of both wings, N
    wing_torque: np.ndarray                # (n, 3) its torque about the body COM (eq. 42), N m
    mean_wing_vertical_force: float | None  # cycle mean over the steady window (None if the run is shorter)
    net_weight: float                      # weight net of buoyancy, N
    printed: dict                          # printed.check_printed_equations at a random state


def swim(P: RobotParams, s: RunSettings, rng: np.random.Generator) -> SwimResult:
    """A swimming (or flying) run from rest; ``rng`` draws the state at which the printed equations are checked."""
    sim = run(P, s)
    summ = summarize(sim, s.steady_periods)
    upright = sim.status == "ok" and summ["max_abs_pitch"] < UPRIGHT_LIMIT and summ["max_abs_roll"] < UPRIGHT_LIMIT
    wl = wing_loads_along(sim)
    fz = None
    if sim.t_end >= s.steady_periods / P.frequency:
        fz = cycle_mean_wing_force(sim, s.steady_periods)[2]
    q = rng.uniform(-0.8, 0.8, 10)
    qd = rng.normal(0, 3, 10)
    chk = printed.check_printed_equations(q, qd, P)
    w_net = (P.total_mass - P.fluid_density * P.displaced_volume) * P.gravity
    return SwimResult(sim, summ, upright, wl["force"], wl["torque"], fz, w_net, chk)


# ----------------------------------------------------------------------------- sweeps


#: the angles of a sweep row (rad): the summary's and the wing amplitudes
SWEEP_ANGLES = SUMMARY_ANGLES + ("stroke_amplitude", "hinge_pitch_amplitude")


def sweep_point(P: RobotParams, s: RunSettings) -> dict:
    """One sweep row (SI): the Text S7.2 summary plus stroke and hinge amplitudes (rad) over the steady window."""
    sim = run(P, s)
    row = {"frequency_hz": P.frequency}
    row.update(summarize(sim, s.steady_periods))
    m = sim.t >= sim.t_end - s.steady_periods / P.frequency - 1e-12
    row["stroke_amplitude"] = float(0.5 * np.ptp(sim.q[m, IAR])) if m.any() else float("nan")
    row["hinge_pitch_amplitude"] = float(0.5 * np.ptp(sim.q[m, IBR])) if m.any() else float("nan")
    row["status"] = sim.status
    row["simulated_s"] = sim.t_end
    row["wall_s"] = sim.wall_s
    row["rhs_evaluations"] = sim.nfev
    return row


def warm_kernels() -> None:
    """Compile the kernels (or load numba's on-disk cache) in this process, with one line on stderr when it
    compiles: call it in the parent before mapping jobs over worker processes, so that they load the
    cache instead of each compiling its own copy."""
    kernels.warm()


def run_point(job: tuple[RobotParams, RunSettings]) -> dict:
    """:func:`sweep_point` of a ``(P, settings)`` job (module level, so every sweep executor can ship it)."""
    return sweep_point(*job)


@dataclass(frozen=True)
class Calibration:
    amplitude: float                       # A (N m) at which the target is met; NaN when out of reach
    row: dict                              # the sweep row at that amplitude (the last one tried if NaN)
    tried: tuple[tuple[float, float], ...]  # (A, mean ascent speed) of every run, in order (-inf: failed run)


class _CloseEnough(Exception):
    def __init__(self, x: float):
        self.x = x


def calibrate_amplitude(P: RobotParams, s: RunSettings, target: float, *, max_factor: float = 8.0,
                        rel_tol: float = 0.02, maxiter: int = 40,
                        evaluate: Callable[[RobotParams], dict] | None = None) -> Calibration:
    """Actuator amplitude at which the mean ascent speed at ``P.frequency`` equals ``target`` (m/s).

    From A0 = max(P.actuator_amplitude, 1e-7) the drive is doubled until the target is reached
    (NaN beyond ``max_factor`` A0), then Brent's method (scipy ``brentq``) on log A finds the root of
    speed(A) - target, stopping as soon as a run is within ``rel_tol`` of the target.  A failed run
    counts as below the target.  ``evaluate(P) -> row`` runs one point (default :func:`sweep_point`).
    """
    evaluate = evaluate or (lambda p: sweep_point(p, s))
    tried: list[tuple[float, float]] = []
    rows: dict[float, dict] = {}

    def speed(a: float) -> float:
        row = evaluate(replace(P, actuator_amplitude=a))
        v = row["mean_ascent_speed_mps"] if row["status"] == "ok" else -np.inf
        tried.append((a, v))
        rows[a] = row
        return v

    start = max(P.actuator_amplitude, 1e-7)
    lo, v_lo = start, speed(start)
    if v_lo >= target:
        return Calibration(lo, rows[lo], tuple(tried))
    hi, v_hi = lo, v_lo
    while v_hi < target:  # bracket the target by doubling the drive
        if hi * 2.0 > max_factor * start * (1 + 1e-12):
            return Calibration(float("nan"), rows[hi], tuple(tried))
        hi *= 2.0
        v_hi = speed(hi)
        if v_hi < target:
            lo, v_lo = hi, v_hi
    if abs(v_hi - target) <= rel_tol * abs(target):
        return Calibration(hi, rows[hi], tuple(tried))
    known = {np.log(lo): (lo, v_lo), np.log(hi): (hi, v_hi)}

    def f(x: float) -> float:
        a, v = known[x] if x in known else (float(np.exp(x)), None)
        if v is None:
            v = speed(a)
            if abs(v - target) <= rel_tol * abs(target):
                raise _CloseEnough(a)
        return (v if np.isfinite(v) else -1.0 - abs(target)) - target

    from scipy.optimize import brentq  # here for start-up time: scipy.optimize costs ~0.4 s to import

    try:
        x = brentq(f, np.log(lo), np.log(hi), xtol=1e-12, maxiter=maxiter, disp=False)
        a = float(np.exp(x))
        if a not in rows:
            a = lo if x == np.log(lo) else hi if x == np.log(hi) else a
        if a not in rows:
            speed(a)
    except _CloseEnough as c:
        a = c.x
    return Calibration(a, rows[a], tuple(tried))


def eq62_beside(stroke_amplitude, frequency, P: RobotParams):
    """Eq. 62 (Text S7.2) with its printed coefficients, R = wing length and R' = mean chord, driven with the
    10-DOF model's stroke amplitude (rad) at each frequency (Hz); NaN amplitudes take the mean of the others.

    Returns the steady state (amplitude, bias in rad, status) or None when nothing can be driven.
    """
    a0 = np.asarray(stroke_amplitude, float)
    ok = np.isfinite(a0)
    if not ok.any():
        return None
    model = st.PitchModel(**st.PRINTED, wing_span=P.wing_length, mean_chord=P.mean_chord,
                          stroke_amplitude=np.where(ok, a0, np.nanmean(a0)), frequency=np.asarray(frequency, float))
    ss = st.steady_state(model)
    return ss.amplitude, ss.bias, ss.status


# ----------------------------------------------------------------------------- hover


@dataclass
class HoverResult:
    sim: SimResult
    complete: bool                 # the run reached steady_periods full periods without failing
    phase: np.ndarray              # time / period over the last period
    wing_angles: dict              # stroke/pitch of both wings (rad) over the last period
    stroke_amplitude: float        # half range of alpha_r over the last K periods, rad
    hinge_pitch_amplitude: float   # half range of beta_r, rad
    mean_lift: float               # cycle-mean vertical wing force over the last K periods, N
    weight: float                  # total mass x g, N

    @property
    def lift_to_weight(self) -> float:
        return self.mean_lift / self.weight


def hover(P: RobotParams, s: RunSettings, *, clamp_body: bool = True) -> HoverResult:
    """A run at the flight frequency: the last period's wing kinematics and the cycle-mean lift (last K periods)."""
    sim = run(P, s, clamp_body=clamp_body)
    K = s.steady_periods
    T = 1.0 / P.frequency
    complete = sim.status == "ok" and sim.t_end >= K / P.frequency
    if not complete:
        nan = float("nan")
        return HoverResult(sim, False, np.array([]), {}, nan, nan, nan, P.total_mass * P.gravity)
    m = sim.t >= sim.t_end - T - 1e-12
    angles = {"stroke_right": sim.q[m, IAR], "pitch_right": sim.q[m, IBR], "stroke_left": sim.q[m, IAL],
              "pitch_left": sim.q[m, IBL]}
    F = cycle_mean_wing_force(sim, K)
    mk = sim.t >= sim.t_end - K * T - 1e-12
    return HoverResult(sim, True, (sim.t[m] - (sim.t_end - T)) / T, angles, 0.5 * np.ptp(sim.q[mk, IAR]),
                       0.5 * np.ptp(sim.q[mk, IBR]), F[2], P.total_mass * P.gravity)
