"""Text S7.1, eqs. 52–56: passive upright stability in unpowered free fall.

Eq. 52:  I θ̈ = −c1 ż² r sin θ − c2 |θ̇| θ̇
Eq. 54:  I θ̈ + α1 θ + α2 θ̇ = 0,  α1 = c1 ż² r,  α2 = c2 |θ̇0|
Eq. 55:  V = ½ I θ̇² + ½ α1 θ²,   eq. 56: V̇ = −α2 θ̇²

:func:`solve` runs the whole Text S7.1 check, eq. 57 (:mod:`.eq57`) included.
Everything is SI: angles in rad, rates in rad/s, times in s, torques in N·m.
"""
from __future__ import annotations

import cmath
import math
from dataclasses import dataclass

import numpy as np

from ...params import integer, quantity
import beerepro.physics.stability.eq57 as e57


def linear_coefficients(c1: float, zdot: float, r: float, c2: float, thetadot0: float) -> tuple[float, float]:
    """α1 = c1 ż² r (N·m/rad) and α2 = c2 |θ̇0| (N·m·s/rad) of eq. 54."""
    return c1 * zdot ** 2 * r, c2 * abs(thetadot0)


def characteristic_roots(inertia: float, alpha1: float, alpha2: float) -> np.ndarray:
    """Roots s of I s² + α2 s + α1 = 0 (eq. 54 with θ ∝ e^{st}), in 1/s (complex)."""
    sq = cmath.sqrt(alpha2 ** 2 - 4 * inertia * alpha1)
    return np.array([(-alpha2 + sq) / (2 * inertia), (-alpha2 - sq) / (2 * inertia)])


def linear_decay_rate(inertia: float, alpha1: float, alpha2: float) -> float:
    """Slowest decay rate −max Re(s) of eq. 54 (1/s); α2/(2I) when under-damped."""
    return float(-max(characteristic_roots(inertia, alpha1, alpha2).real)) + 0.0  # no "-0"


def natural_frequency(inertia: float, alpha1: float) -> float:
    """√(α1 / I) / 2π of eq. 54 (Hz)."""
    return math.sqrt(alpha1 / inertia) / (2 * math.pi)


def linear_solution(t, inertia, alpha1, alpha2, theta0, thetadot0):
    """Exact θ(t), θ̇(t) of eq. 54 from θ(0) = θ0, θ̇(0) = θ̇0 (rad, rad/s)."""
    t = np.asarray(t, dtype=float)
    s1, s2 = characteristic_roots(inertia, alpha1, alpha2)
    if abs(s1 - s2) < 1e-12 * max(1.0, abs(s1)):  # critical damping
        s = s1.real
        c2 = thetadot0 - s * theta0
        th = (theta0 + c2 * t) * np.exp(s * t)
        om = (c2 + s * (theta0 + c2 * t)) * np.exp(s * t)
        return th, om
    k1 = (thetadot0 - s2 * theta0) / (s1 - s2)
    k2 = theta0 - k1
    th = k1 * np.exp(s1 * t) + k2 * np.exp(s2 * t)
    om = k1 * s1 * np.exp(s1 * t) + k2 * s2 * np.exp(s2 * t)
    return th.real, om.real


def lyapunov_linear(theta, thetadot, inertia, alpha1):
    """V = ½ I θ̇² + ½ α1 θ² of eq. 55 (J)."""
    return 0.5 * inertia * np.asarray(thetadot) ** 2 + 0.5 * alpha1 * np.asarray(theta) ** 2


def lyapunov_rate_linear(thetadot, alpha2):
    """V̇ = −α2 θ̇² of eq. 56 (W)."""
    return -alpha2 * np.asarray(thetadot) ** 2


def energy_nonlinear(theta, thetadot, inertia, alpha1):
    """E = ½ I θ̇² + α1 (1 − cos θ): the analogue of eq. 55 for the nonlinear eq. 52 (J)."""
    return 0.5 * inertia * np.asarray(thetadot) ** 2 + alpha1 * (1 - np.cos(theta))


def energy_rate_nonlinear(thetadot, c2):
    """Ė = −c2 |θ̇| θ̇² along eq. 52 (W)."""
    w = np.asarray(thetadot)
    return -c2 * np.abs(w) * w ** 2


def linear_acceleration(theta, thetadot, inertia, alpha1, alpha2):
    """θ̈ of eq. 54: −(α1 θ + α2 θ̇) / I (rad/s²)."""
    return (-alpha1 * np.asarray(theta) - alpha2 * np.asarray(thetadot)) / inertia


#: complex-step size: dV/dx = Im V(x + ih) / h, exact to rounding for any h this small (no subtraction)
COMPLEX_STEP = 1e-30


def _chain_terms(theta, thetadot, inertia, alpha1, alpha2):
    """The two terms of dV/dt along eq. 54, ∂V/∂θ θ̇ and ∂V/∂θ̇ θ̈, with the partials of eq. 55's V by
    complex step and θ̈ from eq. 54 (W)."""
    th, w = np.asarray(theta, dtype=float), np.asarray(thetadot, dtype=float)
    h = COMPLEX_STEP
    dV_dth = lyapunov_linear(th + 1j * h, w, inertia, alpha1).imag / h
    dV_dw = lyapunov_linear(th, w + 1j * h, inertia, alpha1).imag / h
    return dV_dth * w, dV_dw * linear_acceleration(th, w, inertia, alpha1, alpha2)


def lyapunov_rate_chain(theta, thetadot, inertia, alpha1, alpha2):
    """dV/dt along eq. 54, exactly (the chain rule of :func:`_chain_terms`), in W: equal to eq. 56's
    −α2 θ̇² to rounding if eq. 56 follows from eqs. 54-55."""
    a, b = _chain_terms(theta, thetadot, inertia, alpha1, alpha2)
    return a + b


def lyapunov_rate_rounding_scale(theta, thetadot, inertia, alpha1, alpha2):
    """|∂V/∂θ θ̇| + |∂V/∂θ̇ θ̈|: what the rounding of :func:`lyapunov_rate_chain` is relative to (its two
    terms nearly cancel when the damping is light)."""
    a, b = _chain_terms(theta, thetadot, inertia, alpha1, alpha2)
    return np.abs(a) + np.abs(b)


def integrate_freefall(t, inertia, alpha1, c2, alpha2, theta0, thetadot0, *, nonlinear: bool, rtol=1e-11):
    """Integrate eq. 52 (``nonlinear``; uses α1 = c1 ż² r and c2) or eq. 54 (uses α1, α2).

    Returns (θ, θ̇) sampled at ``t`` (t[0] is the start).
    """
    from scipy.integrate import solve_ivp

    if nonlinear:
        def f(_, y):
            return [y[1], (-alpha1 * math.sin(y[0]) - c2 * abs(y[1]) * y[1]) / inertia]
    else:
        def f(_, y):
            return [y[1], float(linear_acceleration(y[0], y[1], inertia, alpha1, alpha2))]
    sol = solve_ivp(f, (t[0], t[-1]), [theta0, thetadot0], t_eval=t, method="DOP853", rtol=rtol, atol=1e-14)
    if not sol.success:  # pragma: no cover - smooth problem
        raise RuntimeError(sol.message)
    return sol.y[0], sol.y[1]


def derivative(y: np.ndarray, h: float) -> np.ndarray:
    """dy/dt on a uniform grid: five-point central differences (fourth order), second order at the ends."""
    d = np.gradient(y, h, edge_order=2)
    d[2:-2] = (y[:-4] - 8 * y[1:-3] + 8 * y[3:-1] - y[4:]) / (12 * h)
    return d


# --------------------------------------------------------------------- the Text S7.1 check as one solve

#: DOP853 relative tolerance of the eq. 52/54 traces; the resolution rerun uses RTOL / RESOLUTION_FACTOR
RTOL = 1e-11
#: eq. 57's numerical check (eq57.eq57_numeric's default rtol)
RTOL_EQ57 = 1e-12
RESOLUTION_FACTOR = 10
#: "never increases" up to the integrator's own drift (rtol 1e-11 on θ, θ̇): largest rise / max
DRIFT = 1e-9
#: eq. 57's closed form matches the numerics when they agree to this times max(|θ0|, 1e-3 rad)
EQ57_MATCH = 1e-8
#: eq. 56 holds when the exact dV/dt matches −α2 θ̇² to this, relative to the size of dV/dt's terms:
#: ten thousand roundings of a double, and below any part of α2 θ̇² that a wrong eq. 56 would leave
EQ56_TOLERANCE = 1e-12
#: the resolution of eq. 56's check: sixteen roundings of a double, what another machine's libm may move it by
EQ56_ROUNDING = 16 * 2.0 ** -52


@dataclass(frozen=True)
class FreefallParams:
    """Inputs of Text S7.1 (SI)."""

    inertia: float = quantity("kg*m^2", "I, body pitch moment of inertia", positive=True, symbol="I")
    drag_coefficient: float = quantity("kg/m", "c1, lateral drag coefficient of eq. 52", positive=True, symbol="c1")
    moment_arm: float = quantity("mm", "r, centre of mass to centre of pressure", positive=True, symbol="r")
    rotational_damping: float = quantity("kg*m^2", "c2, rotational drag coefficient of eq. 52", min=0, symbol="c2")
    descent_speed: float = quantity("m/s", "ż, constant descent speed (terminal velocity) of eq. 54", positive=True,
                                    symbol="ż")
    gravity: float = quantity("m/s^2", "g of ż = -g t (eq. 57)", positive=True, symbol="g")
    initial_pitch: float = quantity("deg", "θ0, pitch perturbation", min=-math.pi / 2, max=math.pi / 2, symbol="θ0")
    initial_pitch_rate: float = quantity("deg/s", "θ̇0, pitch-rate perturbation", symbol="θ̇0")
    duration: float = quantity("s", "length of the constant-speed simulations", positive=True)
    eq57_decay_times: float = quantity("1", "length of the eq. 57 check in decay times 2/a", positive=True, max=50)
    n_points: int = integer("samples per trace", min=20, max=20000)
    eq57_max_cycles: float = quantity("1", "the eq. 57 check ends after at most this many cycles of its chirp "
                                      "(angular frequency √b t), whatever its decay times ask", positive=True,
                                      default=1000.0)


@dataclass(frozen=True)
class Traces:
    """Eqs. 52 and 54 from the perturbed start, sampled at ``t`` (SI)."""

    t: np.ndarray
    theta_linear: np.ndarray
    thetadot_linear: np.ndarray
    theta_nonlinear: np.ndarray
    theta_exact: np.ndarray            # closed form of eq. 54
    lyapunov: np.ndarray               # V of eq. 55 along eq. 54
    lyapunov_rate_numeric: np.ndarray  # dV/dt of the numerical solution (finite differences, for figures)
    lyapunov_rate_eq56: np.ndarray     # −α2 θ̇²
    energy: np.ndarray                 # E along eq. 52
    energy_rate: np.ndarray
    lyapunov_rate_chain: np.ndarray    # dV/dt at each state, exact (chain rule, complex step): eq. 56's check
    lyapunov_rate_scale: np.ndarray    # the size of its two terms, which its rounding is relative to


@dataclass(frozen=True)
class Eq57Check:
    a: float                  # 1/s
    b: float                  # 1/s^4
    horizon: float            # s
    kummer: tuple[complex, complex]
    t: np.ndarray
    closed: np.ndarray        # rad
    numeric: np.ndarray       # rad
    t_early: np.ndarray       # the first ``duration`` s, for the figure
    closed_early: np.ndarray
    numeric_early: np.ndarray
    max_error: float          # rad
    peak_pitch: float         # rad, largest |θ| (small-angle validity)
    matches: bool


@dataclass(frozen=True)
class FreefallResult:
    alpha1: float                 # N·m
    alpha2: float                 # N·m·s
    roots: np.ndarray             # characteristic roots (1/s, complex)
    natural_frequency: float      # Hz
    decay_rate: float             # 1/s
    decay_rate_fitted: float      # 1/s, from ln V of the numerical solution
    linear_max_error: float       # rad, numerical eq. 54 against its closed form
    lyapunov_largest_rise: float  # largest step-to-step rise of V / max V
    eq56_relative_error: float
    energy_largest_rise: float    # the same for E of eq. 52
    stable_in_window: bool
    attenuation_in_window: float  # √(V_end / V_0)
    traces: Traces
    eq57: Eq57Check | None  # None when solve() was asked to leave eq. 57 out
    eq58: e57.Eq58Check

    @property
    def lyapunov_nonincreasing(self) -> bool:
        return self.lyapunov_largest_rise <= DRIFT

    @property
    def pitch_rate_zeros(self) -> int:
        """How often θ̇ of eq. 54 passes through zero along the run (a sign change between samples, or a
        sample at zero): at each such instant eq. 56's V̇ = −α2 θ̇² is zero, not negative."""
        w = self.traces.thetadot_linear
        return int(np.count_nonzero(w == 0) + np.count_nonzero(np.signbit(w[:-1]) != np.signbit(w[1:])))

    @property
    def eq56_holds(self) -> bool:
        return self.eq56_relative_error < EQ56_TOLERANCE

    @property
    def energy_nonincreasing(self) -> bool:
        return self.energy_largest_rise <= DRIFT


def _traces(p: FreefallParams, alpha1: float, alpha2: float, *, rtol: float = RTOL, n_points: int | None = None) -> Traces:
    I, c2, th0, w0 = p.inertia, p.rotational_damping, p.initial_pitch, p.initial_pitch_rate
    t = np.linspace(0.0, p.duration, n_points or p.n_points)
    lin_th, lin_w = integrate_freefall(t, I, alpha1, c2, alpha2, th0, w0, nonlinear=False, rtol=rtol)
    nl_th, nl_w = integrate_freefall(t, I, alpha1, c2, alpha2, th0, w0, nonlinear=True, rtol=rtol)
    exact_th, _ = linear_solution(t, I, alpha1, alpha2, th0, w0)
    V = lyapunov_linear(lin_th, lin_w, I, alpha1)
    return Traces(t, lin_th, lin_w, nl_th, exact_th, V, derivative(V, t[1] - t[0]), lyapunov_rate_linear(lin_w, alpha2),
                  energy_nonlinear(nl_th, nl_w, I, alpha1), energy_rate_nonlinear(nl_w, c2),
                  lyapunov_rate_chain(lin_th, lin_w, I, alpha1, alpha2),
                  lyapunov_rate_rounding_scale(lin_th, lin_w, I, alpha1, alpha2))


def solve_eq57(p: FreefallParams, alpha2: float) -> Eq57Check:
    """Eq. 57 (ż = −g t) in closed form against DOP853 over ``eq57_decay_times`` decay times 2/a."""
    th0, w0 = p.initial_pitch, p.initial_pitch_rate
    a, b = e57.eq57_coefficients(p.inertia, alpha2, p.drag_coefficient, p.gravity, p.moment_arm)
    horizon = p.eq57_decay_times * 2.0 / a if a > 0 else p.duration
    # ω = √b t, so the check's cost grows with the square of its length: a weakly damped start (small
    # c2 |θ̇0|) would otherwise ask for ten thousand cycles and over 25 minutes of DOP853 at 1e-12
    if b > 0:
        horizon = min(horizon, math.sqrt(4 * math.pi * p.eq57_max_cycles / math.sqrt(b)))
    horizon = max(horizon, p.duration)
    tt = np.linspace(0.0, horizon, p.n_points)
    closed = e57.eq57_closed_form(tt, a, b, th0, w0)
    numeric = e57.eq57_numeric(tt, a, b, th0, w0)
    err = float(np.abs(closed - numeric).max())
    early = np.linspace(0.0, min(horizon, p.duration), p.n_points)
    return Eq57Check(a, b, horizon, e57.eq57_kummer_parameters(a, b), tt, closed, numeric, early,
                     e57.eq57_closed_form(early, a, b, th0, w0), e57.eq57_numeric(early, a, b, th0, w0), err,
                     float(np.abs(closed).max()), err < eq57_match_limit(p))


def eq57_match_limit(p: FreefallParams) -> float:
    """The largest |closed form − numerics| (rad) at which eq. 57's closed form counts as matching."""
    return EQ57_MATCH * max(abs(p.initial_pitch), 1e-3)


def _fitted_decay(t, V, alpha2) -> float:
    return float(-0.5 * np.polyfit(t[V > 0], np.log(V[V > 0]), 1)[0]) if alpha2 > 0 else 0.0


def _eq56_error(tr: Traces, alpha2: float, duration: float) -> float:
    """Largest |exact dV/dt − eq. 56's rate| along the solution, relative to the size of dV/dt's two terms
    there.  Exact, not a finite difference: it is rounding (~1e-16) if eq. 56 holds, far below its tolerance,
    so noise cannot decide it; a wrong eq. 56 (a factor, a sign) leaves a part of order one of α2 θ̇²."""
    err = np.abs(tr.lyapunov_rate_chain - tr.lyapunov_rate_eq56)
    return float(err.max() / max(tr.lyapunov_rate_scale.max(), 1e-300))


@dataclass(frozen=True)
class FreefallResolution:
    """Numerical error of the solver outputs of :func:`solve`: each against a rerun with the DOP853
    tolerance divided by ``RESOLUTION_FACTOR`` and, for the traces, twice the samples (so the
    finite-difference dV/dt of eq. 56 is step-doubled too).  Same units as the values."""

    lyapunov: np.ndarray        # |V − V_fine| at each sample (J), plus rtol_fine |V_fine|
    energy: np.ndarray          # the same for E of eq. 52
    decay_rate_fitted: float
    linear_max_error: float
    eq56_relative_error: float
    attenuation_in_window: float
    eq57_max_error: float       # max |θ_numeric − θ_numeric,fine| of eq. 57 (rad)

    def steps(self, which: str) -> np.ndarray:
        """Resolution of each step of V (``lyapunov``) or E (``energy``): the sum of its two ends'."""
        r = getattr(self, which)
        return r[:-1] + r[1:]


def resolve(p: FreefallParams, sol: "FreefallResult") -> FreefallResolution:
    """The error estimate of every solver output of ``sol`` (see :class:`FreefallResolution`)."""
    fine_rtol = RTOL / RESOLUTION_FACTOR
    n = 2 * p.n_points - 1  # the coarse samples are every other fine sample
    tr = _traces(p, sol.alpha1, sol.alpha2, rtol=fine_rtol, n_points=n)
    c = sol.traces
    Vf, Ef = tr.lyapunov[::2], tr.energy[::2]
    th_exact = c.theta_exact
    lin_err_f = float(np.abs(tr.theta_linear[::2] - th_exact).max())
    att_f = float(math.sqrt(Vf[-1] / Vf[0])) if Vf[0] > 0 else 1.0
    e = sol.eq57
    a, b = e57.eq57_coefficients(p.inertia, sol.alpha2, p.drag_coefficient, p.gravity, p.moment_arm)
    num_f = e57.eq57_numeric(e.t, a, b, p.initial_pitch, p.initial_pitch_rate, rtol=RTOL_EQ57 / RESOLUTION_FACTOR)
    return FreefallResolution(
        lyapunov=np.abs(c.lyapunov - Vf) + fine_rtol * np.abs(Vf),
        energy=np.abs(c.energy - Ef) + fine_rtol * np.abs(Ef),
        decay_rate_fitted=abs(sol.decay_rate_fitted - _fitted_decay(tr.t, tr.lyapunov, sol.alpha2)),
        linear_max_error=abs(sol.linear_max_error - lin_err_f),
        # the check is rounding by construction: its spread between machines is its own size, some ulps
        eq56_relative_error=max(abs(sol.eq56_relative_error - _eq56_error(tr, sol.alpha2, p.duration)),
                                EQ56_ROUNDING),
        attenuation_in_window=abs(sol.attenuation_in_window - att_f),
        eq57_max_error=float(np.abs(e.numeric - num_f).max()))


def solve(p: FreefallParams, *, eq57: bool = True) -> FreefallResult:
    """Every number of Text S7.1: eqs. 52/54 from the perturbed start, the Lyapunov function of eqs. 55–56,
    eq. 57 in closed form (left out, ``None``, with ``eq57=False``: most of the cost) and the printed eq. 58
    element by element."""
    I = p.inertia
    alpha1, alpha2 = linear_coefficients(p.drag_coefficient, p.descent_speed, p.moment_arm, p.rotational_damping,
                                         p.initial_pitch_rate)
    tr = _traces(p, alpha1, alpha2)
    t, V, E = tr.t, tr.lyapunov, tr.energy
    # decay rate seen in the numerical solution: V ∝ e^{-2 λ t} on average for light damping
    fitted = _fitted_decay(t, V, alpha2)
    vdot_err = _eq56_error(tr, alpha2, p.duration)
    return FreefallResult(
        alpha1=alpha1, alpha2=alpha2, roots=characteristic_roots(I, alpha1, alpha2),
        natural_frequency=natural_frequency(I, alpha1), decay_rate=linear_decay_rate(I, alpha1, alpha2),
        decay_rate_fitted=fitted, linear_max_error=float(np.abs(tr.theta_linear - tr.theta_exact).max()),
        lyapunov_largest_rise=float(max(np.diff(V).max(), 0.0) / V.max()), eq56_relative_error=vdot_err,
        energy_largest_rise=max(np.diff(E).max(), 0.0) / E.max(),
        stable_in_window=bool(abs(tr.theta_nonlinear[-1]) <= abs(p.initial_pitch) + 1e-15 and V[-1] <= V[0]),
        attenuation_in_window=float(math.sqrt(V[-1] / V[0])) if V[0] > 0 else 1.0,
        traces=tr, eq57=solve_eq57(p, alpha2) if eq57 else None, eq58=e57.check_eq58())
