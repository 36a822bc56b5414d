"""Integrating D(q) qddot + C(q, qdot) qdot + g(q) = tau (eq. 10), and summarising a run (Text S7.2).

The state is y = [q, qdot] (20 values, coordinate order of eq. 9).  The hinge-pitch and stroke
modes ring at hundreds of hertz against a stroke of ~10 Hz under water, so the default solver is
the implicit Radau IIA method of scipy (Jacobian by finite differences); explicit RK45/DOP853 and
LSODA can be chosen.  A run stops early (status ``tipped-over``) when |pitch| reaches 85 deg or
|roll| 90 deg: the Euler angles of eq. 20 are singular at pitch 90 deg, and such a run has broken
the first stability condition anyway.  A solver failure is returned as data (``status``), with
the trajectory up to the failure, never as NaNs.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

import beerepro.physics.dynamics.kernels as kernels
from beerepro.physics.held_signals import HeldSignals
from .packing import packed
from .inertia import coriolis_vector, gravity_vector, mass_matrix_and_coriolis, mass_matrix_and_derivatives
from .kinematics import IAL, IAR, IBL, IBR, IPHI, IPSI, ITHETA, NQ
from .params import RobotParams

METHODS = ("Radau", "BDF", "LSODA", "RK45", "DOP853", "ROS34PW2")
COMPILED = ("RK45", "ROS34PW2")  # methods of the compiled driver on the kernels (ROS34PW2 runs only there)
BACKENDS = ("auto", "numba", "numpy")
TIP_PITCH = kernels.TIP_PITCH
TIP_ROLL = kernels.TIP_ROLL


class Model:
    """The right-hand side of the 10-DOF model for one parameter set.

    Every load comes from ``kernels`` (the one definition of the model's equations).  The default
    route is ``kernels.rhs`` (analytic C q̇).  ``backend="numpy"`` is the reference route for checks:
    D(q) and C q̇ from the independent numpy derivation of ``inertia.py`` (complex step, or the full
    dD/dq Christoffel matrix with ``fast_coriolis=False``) and gravity from ``inertia.gravity_vector``,
    with the same kernel loads.  ``fluid=False`` drops every fluid load.
    """

    def __init__(self, P: RobotParams, *, fluid: bool = True, clamp_body: bool = False, backend: str = "auto",
                 fast_coriolis: bool = True):
        P.validate()
        if backend not in BACKENDS:
            raise ValueError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
        if backend == "numba" and not kernels.available():
            raise ValueError("backend 'numba' needs numba installed (pip install numba); use 'auto' or 'numpy'")
        self.P = P
        self.clamp_body = clamp_body
        self.fast_coriolis = fast_coriolis
        self.backend = "numpy" if backend == "numpy" else ("numba" if kernels.available() else "python")
        self.fluid = fluid and P.fluid_density > 0
        self._packed = kernels.pack(P, fluid, clamp_body)
        self.nfev = 0
        if self.backend != "numpy":
            kernels.warm()

    def generalized_forces(self, t, q, qd):
        c, rs, chords, _ = self._packed
        return kernels.generalized_forces(float(t), np.ascontiguousarray(q, float), np.ascontiguousarray(qd, float),
                                          c, rs, chords)

    def acceleration(self, t, q, qd):
        q = np.ascontiguousarray(q, float)
        qd = np.ascontiguousarray(qd, float)
        if self.backend != "numpy":
            return kernels.rhs(float(t), np.concatenate([q, qd]), *self._packed)[NQ:]
        if self.fast_coriolis:
            D, h = mass_matrix_and_coriolis(q, qd, self.P)
        else:
            D, dD = mass_matrix_and_derivatives(q, self.P)
            h = coriolis_vector(dD, qd)
        g = gravity_vector(q, self.P)[0]
        tau = self.generalized_forces(t, q, qd)
        if self.clamp_body:  # body held fixed (tethered): only the four wing coordinates move
            out = np.zeros(NQ)
            out[6:] = np.linalg.solve(D[6:, 6:], (tau - h - g)[6:])
            return out
        return np.linalg.solve(D, tau - h - g)

    def rhs(self, t, y):
        self.nfev += 1
        if self.backend != "numpy":
            return kernels.rhs(float(t), np.ascontiguousarray(y, float), *self._packed)
        q, qd = y[:NQ], y[NQ:]
        return np.concatenate([qd, self.acceleration(t, q, qd)])


@dataclass
class SimResult:
    t: np.ndarray                  # (n,) s
    q: np.ndarray                  # (n, 10)
    qd: np.ndarray                 # (n, 10)
    status: str                    # "ok", "tipped-over", "solver-failed"
    message: str
    params: RobotParams
    nfev: int = 0
    wall_s: float = 0.0
    method: str = "Radau"
    extra: dict = field(default_factory=dict)

    @property
    def t_end(self) -> float:
        return float(self.t[-1]) if self.t.size else 0.0


def initial_state(roll=0.0, pitch=0.0, yaw=0.0, z=0.0):
    """At rest, wings at their neutral angles, the given attitude (rad)."""
    q = np.zeros(NQ)
    q[2] = z
    q[IPHI], q[ITHETA], q[IPSI] = roll, pitch, yaw
    return q, np.zeros(NQ)


def simulate(P: RobotParams, duration: float, *, q0=None, qd0=None, method: str = "Radau",
             rtol: float = 1e-6, atol: float | None = None, samples_per_period: int = 40,
             fluid: bool = True, max_step: float | None = None,
             stop_on_tip: bool = True, clamp_body: bool = False, backend: str = "auto",
             fast_coriolis: bool = True, compiled: bool | None = None) -> SimResult:
    """Integrate from (q0, qd0) (default: upright at rest) for ``duration`` seconds.

    Output is sampled ``samples_per_period`` times per flapping period (1/frequency).
    ``backend``: ``auto``/``numba`` (the kernels, compiled when numba is installed) or ``numpy``
    (the reference route of :class:`Model`).  ``method="RK45"`` on the kernels runs scipy's RK45
    algorithm in the compiled driver (``kernels.integrate``) unless ``compiled=False``, which calls
    scipy's ``solve_ivp`` with the same right-hand side.  ``method="ROS34PW2"`` is the stiff
    Rosenbrock-W method in the same compiled driver, on the kernels only.
    """
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; choose one of {', '.join(METHODS)}")
    if not duration > 0:
        raise ValueError(f"duration must be > 0, got {duration!r}")
    model = Model(P, fluid=fluid, clamp_body=clamp_body, backend=backend, fast_coriolis=fast_coriolis)
    if q0 is None:
        q0, qd0 = initial_state()
    qd0 = np.zeros(NQ) if qd0 is None else qd0
    y0 = np.concatenate([np.asarray(q0, float), np.asarray(qd0, float)])
    dt = 1.0 / (P.frequency * samples_per_period)
    n = int(np.floor(duration / dt + 1e-9))
    t_eval = np.arange(n + 1) * dt
    t_eval = t_eval[t_eval <= duration]
    if t_eval[-1] < duration - 1e-12:
        t_eval = np.append(t_eval, duration)
    if atol is None:
        atol = np.concatenate([np.full(3, 1e-9), np.full(7, 1e-7), np.full(3, 1e-7), np.full(7, 1e-4)])

    def pitch_event(t, y):
        return TIP_PITCH - abs(y[ITHETA])

    def roll_event(t, y):
        return TIP_ROLL - abs(y[IPHI])

    pitch_event.terminal = roll_event.terminal = True
    events = [pitch_event, roll_event] if stop_on_tip else None
    t0 = time.perf_counter()
    can_compile = method in COMPILED and model.backend != "numpy"
    use_compiled = can_compile if compiled is None else compiled
    if use_compiled and not can_compile:
        raise ValueError("the compiled integrators run RK45 or ROS34PW2 on the kernels only")
    if method == "ROS34PW2" and not use_compiled:
        raise ValueError("ROS34PW2 runs only as the compiled loop on the kernels (backend auto or numba)")
    kw = {"max_step": max_step} if max_step else {}
    try:
        if use_compiled:
            with HeldSignals():  # a Ctrl-C or SIGTERM lands when the compiled loop returns, not inside numba
                T, Y, status_code, nfev = kernels.integrate(
                    y0, float(duration), t_eval, float(rtol), np.broadcast_to(np.asarray(atol, float), (2 * NQ,)).copy(),
                    float(max_step or np.inf), bool(stop_on_tip), *model._packed, *kernels.method_tables(method))
            model.nfev = int(nfev)
            message = {0: "The solver successfully reached the end of the integration interval.",
                       1: "A termination event occurred.", -1: "Required step size is less than spacing between "
                       "numbers."}[int(status_code)]
        else:
            from scipy.integrate import solve_ivp  # start-up time: scipy.integrate (0.5 s) only for scipy's solvers

            sol = solve_ivp(model.rhs, (0.0, duration), y0, method=method, t_eval=t_eval, rtol=rtol, atol=atol,
                            events=events, **kw)
            status_code, message = sol.status, sol.message
            T, Y = sol.t, sol.y.T
            if sol.status == 1:  # keep the state at which the run tipped over
                te = [e for e in sol.t_events if e.size]
                ye = [e for e in sol.y_events if e.size]
                if te and (T.size == 0 or te[0][0] > T[-1]):
                    T = np.append(T, te[0][0])
                    Y = np.vstack([Y, ye[0][0]])
    except np.linalg.LinAlgError as exc:  # a singular D: report, keep nothing past it
        status_code, message, T, Y = -1, f"singular inertia matrix ({exc})", np.array([0.0]), y0[None]
    wall = time.perf_counter() - t0
    good = np.all(np.isfinite(Y), axis=1)
    if not good.all():
        cut = int(np.argmin(good))
        T, Y = T[:cut], Y[:cut]
        status_code, message = -1, "the state became non-finite; trajectory cut before it"
    if status_code == -1:
        status = "solver-failed"
    elif status_code == 1:
        status = "tipped-over"
        message = "pitch reached 85 deg or roll 90 deg; run stopped"
    else:
        status = "ok"
    return SimResult(T, Y[:, :NQ], Y[:, NQ:], status, str(message), P, model.nfev, wall, method)


def steady_window(sim: SimResult, periods: int):
    """Index mask of the last ``periods`` flapping periods of the run."""
    T = 1.0 / sim.params.frequency
    start = sim.t_end - periods * T
    return sim.t >= start - 1e-12, start


#: the angles of a summary and of a trajectory (rad, like every number the physics returns)
SUMMARY_ANGLES = ("max_abs_pitch", "max_abs_roll", "pitch_amplitude", "pitch_bias")
TRAJECTORY_ANGLES = ("roll", "pitch", "yaw", "stroke_right", "pitch_right", "stroke_left", "pitch_left")
#: Text S7.2's first condition: max |pitch| and max |roll| below this (rad)
UPRIGHT_LIMIT = np.pi / 2
#: a run stopped by the tip-over event at a |pitch| of at least this (rad) reports max |pitch| = UPRIGHT_LIMIT
_TIPPED_PITCH = np.radians(84.9)


def summarize(sim: SimResult, steady_periods: int = 3) -> dict:
    """The Text S7.2 summary of a run (SI: angles in rad, speed in m/s).

    max_abs_pitch/roll over the whole run; pitch amplitude (half peak-to-peak) and bias (mean) of
    body pitch over the last ``steady_periods`` periods; mean ascent speed = rise of the body COM over
    those periods / their duration.  stable: both Text S7.2 conditions (max |pitch|, |roll| < 90 deg
    and mean ascent speed > 0) and a complete run.
    """
    pitch = sim.q[:, ITHETA]
    roll = sim.q[:, IPHI]
    T = 1.0 / sim.params.frequency
    enough = sim.t_end >= steady_periods * T - 1e-12 and sim.t.size > 2
    if enough:
        m, start = steady_window(sim, steady_periods)
        tw, zw, pw = sim.t[m], sim.q[m, 2], pitch[m]
        amp = 0.5 * (pw.max() - pw.min())
        bias = float(pw.mean())
        ascent = (np.interp(sim.t_end, tw, zw) - np.interp(start, sim.t, sim.q[:, 2])) / (sim.t_end - start)
    else:
        amp = bias = ascent = float("nan")
    max_p = float(np.abs(pitch).max()) if pitch.size else float("nan")
    max_r = float(np.abs(roll).max()) if roll.size else float("nan")
    tipped = sim.status == "tipped-over"
    stable = bool(sim.status == "ok" and max_p < UPRIGHT_LIMIT and max_r < UPRIGHT_LIMIT and np.isfinite(ascent)
                  and ascent > 0)
    return {
        "max_abs_pitch": UPRIGHT_LIMIT if tipped and max_p >= _TIPPED_PITCH else max_p,
        "max_abs_roll": max_r,
        "pitch_amplitude": float(amp),
        "pitch_bias": float(bias),
        "mean_ascent_speed_mps": float(ascent),
        "stable": stable,
    }


def trajectory_columns(sim: SimResult) -> dict:
    """The trajectory table of the swim experiment (SI: time in s, position in m, angles in rad)."""
    q = sim.q
    angles = dict(zip(TRAJECTORY_ANGLES, (q[:, IPHI], q[:, ITHETA], q[:, IPSI], q[:, IAR], q[:, IBR], q[:, IAL],
                                          q[:, IBL])))
    return {"t_s": sim.t, "x_m": q[:, 0], "y_m": q[:, 1], "z_m": q[:, 2], **angles}


def wing_loads_along(sim: SimResult) -> dict:
    """Total wing fluid force and its torque about the body COM (eq. 42) at every output sample (world frame),
    by ``kernels.loads_along`` (the integrator's own wing loads)."""
    c, rs, chords, _ = packed(sim.params)
    F, G = kernels.loads_along(np.ascontiguousarray(sim.t, float), np.ascontiguousarray(sim.q, float),
                               np.ascontiguousarray(sim.qd, float), c, rs, chords)
    return {"force": F, "torque": G}


def cycle_mean_wing_force(sim: SimResult, periods: int = 3) -> np.ndarray:
    """Mean world-frame fluid force of both wings over the last ``periods`` periods (N)."""
    m, _ = steady_window(sim, periods)
    c, rs, chords, _ = packed(sim.params)
    F, _ = kernels.loads_along(np.ascontiguousarray(sim.t[m], float), np.ascontiguousarray(sim.q[m], float),
                               np.ascontiguousarray(sim.qd[m], float), c, rs, chords)
    tw = sim.t[m]
    return np.trapezoid(F, tw, axis=0) / (tw[-1] - tw[0])
