"""Text S7: passive upright stability — unpowered free fall (eqs. 52–58) and the
simplified swimming pitch model (eqs. 59–62).

Everything is SI: angles in rad, rates in rad/s, times in s, torques in N·m.
No I/O, no globals that change.

Free fall
---------
Eq. 52:  I θ̈ = −c1 ż² r sin θ − c2 |θ̇| θ̇
Eq. 54:  I θ̈ + α1 θ + α2 θ̇ = 0,  α1 = c1 ż² r,  α2 = c2 |θ̇0|
Eq. 57:  θ̈ + a θ̇ + b t² θ = 0  (ż = −g t: a = α2/I, b = c1 g² r / I)

Closed form of eq. 57 (derived here, see docs/stability.md).  With
θ = e^{−a t/2} u the damping drops out, u'' + (b t² − a²/4) u = 0; with
u = e^{−iω t²/2} w(s), ω = √b, s = iω t², w obeys Kummer's equation
s w'' + (½ − s) w' − κ w = 0 with κ = ¼ − i a²/(16 ω).  Hence

    θ(t) = e^{−a t/2 − i√b t²/2} [ C1 M(¼ − i a²/(16√b), ½, i√b t²)
                                 + C2 t M(¾ − i a²/(16√b), 3/2, i√b t²) ]

Both basis functions are real (Kummer's transformation M(κ, β, s) = e^s M(β−κ, β, −s)
maps each onto its complex conjugate), and θ(0) = C1, θ̇(0) = C2 − a C1/2.

Swimming
--------
Eq. 62:  A0 θ̈ + A1 |x| x + A2 |θ̇| θ̇ + F_bb l sin θ + τ_o = 0,
         x = R α̇ + R' θ̇,  α = α0 sin(2π f t)  (eq. 61)

The periodic response is found by shooting: a fixed point of the one-period map
P(θ, θ̇), solved by Newton's method with the monodromy matrix from the variational
equations; its eigenvalues (Floquet multipliers) confirm the orbit attracts.
The integrator is classical RK4 with a fixed number of steps per drive period,
vectorised over sweep points: each point's arithmetic is element-wise and its
step size depends only on its own frequency, so a point's result does not depend
on which other points share its batch.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# --------------------------------------------------------------------- free fall


def linear_coefficients(c1: float, zdot: float, r: float, c2: float, thetadot0: float) -> tuple[float, float]:
    """α1 = c1 ż² r (N·m/rad) and α2 = c2 |θ̇0| (N·m·s/rad) of eq. 54."""
    return c1 * zdot ** 2 * r, c2 * abs(thetadot0)


def characteristic_roots(inertia: float, alpha1: float, alpha2: float) -> np.ndarray:
    """Roots s of I s² + α2 s + α1 = 0 (eq. 54 with θ ∝ e^{st}), in 1/s (complex)."""
    import cmath

    sq = cmath.sqrt(alpha2 ** 2 - 4 * inertia * alpha1)
    return np.array([(-alpha2 + sq) / (2 * inertia), (-alpha2 - sq) / (2 * inertia)])


def linear_decay_rate(inertia: float, alpha1: float, alpha2: float) -> float:
    """Slowest decay rate −max Re(s) of eq. 54 (1/s); α2/(2I) when under-damped."""
    return float(-max(characteristic_roots(inertia, alpha1, alpha2).real)) + 0.0  # no "-0"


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
            return [y[1], (-alpha1 * y[0] - alpha2 * y[1]) / inertia]
    sol = solve_ivp(f, (t[0], t[-1]), [theta0, thetadot0], t_eval=t, method="DOP853", rtol=rtol, atol=1e-14)
    if not sol.success:  # pragma: no cover - smooth problem
        raise RuntimeError(sol.message)
    return sol.y[0], sol.y[1]


def eq57_kummer_parameters(a: float, b: float) -> tuple[complex, complex]:
    """First Kummer parameters of the two basis solutions: (¼ − iκ, ¾ − iκ), κ = a²/(16√b)."""
    k = a * a / (16 * math.sqrt(b))
    return complex(0.25, -k), complex(0.75, -k)


def eq57_basis(t: float, a: float, b: float, *, dps: int = 30) -> tuple[float, float, float]:
    """The two real basis solutions (y1, y2) of eq. 57 at time ``t`` (derived closed form),
    and the size of their imaginary parts (≈ 0: a check that both are real).

    y1(0) = 1, y1'(0) = −a/2;  y2(0) = 0, y2'(0) = 1.
    """
    import mpmath as mp

    with mp.workdps(dps):
        tt = mp.mpf(t)
        sb = mp.sqrt(mp.mpf(b))
        k1, k2 = eq57_kummer_parameters(a, b)
        s = 1j * sb * tt ** 2
        pref = mp.exp(-mp.mpf(a) * tt / 2 - s / 2)
        y1 = pref * mp.hyp1f1(mp.mpc(k1), mp.mpf(1) / 2, s)
        y2 = pref * tt * mp.hyp1f1(mp.mpc(k2), mp.mpf(3) / 2, s)
        return float(mp.re(y1)), float(mp.re(y2)), float(abs(mp.im(y1)) + abs(mp.im(y2)))


def eq57_closed_form(t, a: float, b: float, theta0: float, thetadot0: float, *, dps: int = 30) -> np.ndarray:
    """θ(t) of eq. 57 from the closed form, with C1 = θ0, C2 = θ̇0 + a θ0/2 (rad)."""
    c1, c2 = theta0, thetadot0 + 0.5 * a * theta0
    out = []
    for ti in np.atleast_1d(np.asarray(t, dtype=float)):
        y1, y2, _ = eq57_basis(float(ti), a, b, dps=dps)
        out.append(c1 * y1 + c2 * y2)
    return np.array(out)


def eq57_numeric(t, a: float, b: float, theta0: float, thetadot0: float, *, rtol=1e-12) -> np.ndarray:
    """θ(t) of eq. 57 by numerical integration (DOP853)."""
    from scipy.integrate import solve_ivp

    t = np.asarray(t, dtype=float)
    sol = solve_ivp(lambda tt, y: [y[1], -a * y[1] - b * tt * tt * y[0]], (0.0, t[-1]), [theta0, thetadot0],
                    t_eval=t, method="DOP853", rtol=rtol, atol=1e-15 * max(1.0, abs(theta0) + abs(thetadot0)))
    if not sol.success:  # pragma: no cover
        raise RuntimeError(sol.message)
    return sol.y[0]


def eq58_variant(a: float, b: float, which: str, *, fix: frozenset = frozenset()):
    """A callable θ(t) (mpmath) for one basis solution of eq. 57, with selected printed
    (eq. 58) elements swapped in, to test each element of the printed form separately.

    ``which``: ``"y1"`` or ``"y2"``.  ``fix`` holds the printed elements to use:
      ``exponent``  e^{−½ t (a + i√(b t))} instead of e^{−a t/2 − i√b t²/2}
      ``argument``  1F1(…, i√(b t)) instead of 1F1(…, i√b t²)
      ``sign``      +i a²/(16√b) in the second function's first parameter
      ``second``    second parameter 3/4 instead of 3/2 in the second function
      ``factor``    no factor t before the second function
    """
    import mpmath as mp

    k = mp.mpf(a) ** 2 / (16 * mp.sqrt(b))

    def theta(t):
        t = mp.mpf(t) if not isinstance(t, mp.mpf) else t
        sb = mp.sqrt(b)
        if "exponent" in fix:
            ex = -0.5 * t * (a + 1j * mp.sqrt(b * t))
        else:
            ex = -a * t / 2 - 1j * sb * t ** 2 / 2
        arg = 1j * mp.sqrt(b * t) if "argument" in fix else 1j * sb * t ** 2
        if which == "y1":
            f = mp.hyp1f1(mp.mpf(1) / 4 - 1j * k, mp.mpf(1) / 2, arg)
        else:
            p1 = mp.mpf(3) / 4 + (1j * k if "sign" in fix else -1j * k)
            p2 = mp.mpf(3) / 4 if "second" in fix else mp.mpf(3) / 2
            f = mp.hyp1f1(p1, p2, arg) * (1 if "factor" in fix else t)
        return mp.exp(ex) * f

    return theta


def eq57_residual(theta_fn, a: float, b: float, t_grid, *, dps: int = 30) -> float:
    """Relative residual of eq. 57 for a candidate θ(t) (a complex mpmath callable).

    max_t |θ'' + a θ' + b t² θ| / max_t (|θ''| + |a θ'| + |b t² θ|): ≈ 0 for a solution.
    Both real and imaginary parts count (a real ODE's solutions stay solutions in each).
    """
    import mpmath as mp

    num, den = 0.0, 0.0
    with mp.workdps(dps):
        for t in t_grid:
            tt = mp.mpf(float(t))
            d0 = theta_fn(tt)
            d1 = mp.diff(theta_fn, tt, 1)
            d2 = mp.diff(theta_fn, tt, 2)
            r = d2 + a * d1 + b * tt ** 2 * d0
            num = max(num, float(abs(r)))
            den = max(den, float(abs(d2) + abs(a * d1) + abs(b * tt ** 2 * d0)))
    return num / den if den > 0 else float("inf")


# --------------------------------------------------------------------- swimming


@dataclass(frozen=True)
class PitchModel:
    """Coefficients of eq. 62 and the drive of eq. 61, each a float or an array (one per point)."""

    A0: object                 # kg·m², body pitch inertia term
    A1: object                 # kg, wing drag coefficient (½ ρ_w C_D S_0)
    A2: object                 # kg·m², body rotational drag (eq. 59)
    buoyancy_force: object     # N, F_b,b
    buoyancy_arm: object       # m, l
    bias_torque: object        # N·m, τ_o
    wing_span: object          # m, R
    mean_chord: object         # m, R'
    stroke_amplitude: object   # rad, α0
    frequency: object          # Hz, f

    def arrays(self) -> dict[str, np.ndarray]:
        names = ("A0", "A1", "A2", "buoyancy_force", "buoyancy_arm", "bias_torque", "wing_span", "mean_chord",
                 "stroke_amplitude", "frequency")
        vals = np.broadcast_arrays(*[np.atleast_1d(np.asarray(getattr(self, n), dtype=float)) for n in names])
        return {n: np.array(v, dtype=float) for n, v in zip(names, vals)}


# RK4 stage phases as fractions of a step; the drive is tabulated at these phases
_STAGES = (0.0, 0.5, 0.5, 1.0)


def _drive_table(n_steps: int) -> np.ndarray:
    """cos(2π (k + c)/N) for step k and RK4 stage offset c: shape (N, 4).

    The drive phase at every stage depends only on N (fixed steps per period), so
    it is the same table for every point and batch.
    """
    k = np.arange(n_steps)[:, None] + np.array(_STAGES)[None, :]
    return np.cos(2 * np.pi * k / n_steps)


class Eq62Kernel:
    """θ̈ of eq. 62 and its partial derivatives, vectorised over points.

    ``acc(θ, θ̇, cos ωt)`` returns (θ̈, cache); ``jac(θ, cache)`` returns (∂θ̈/∂θ, ∂θ̈/∂θ̇).
    """

    def __init__(self, arr: dict[str, np.ndarray]):
        w = 2 * np.pi * arr["frequency"]
        self.omega = w
        self.period = 1.0 / arr["frequency"]
        self.A1, self.A2, self.invA0 = arr["A1"], arr["A2"], 1.0 / arr["A0"]
        self.Fl = arr["buoyancy_force"] * arr["buoyancy_arm"]
        self.tau = arr["bias_torque"]
        self.Ra0w = arr["wing_span"] * arr["stroke_amplitude"] * w  # R α0 ω (m/s)
        self.Rp = arr["mean_chord"]

    def acc(self, th, om, cs):
        x = self.Ra0w * cs + self.Rp * om  # wing chord speed R α̇ + R' θ̇ (eq. 60)
        ax, aw = np.abs(x), np.abs(om)
        a = -(self.A1 * ax * x + self.A2 * aw * om + self.Fl * np.sin(th) + self.tau) * self.invA0
        return a, (ax, aw)

    def jac(self, th, cache):
        ax, aw = cache
        return (-self.Fl * np.cos(th) * self.invA0,
                -(2 * self.A1 * ax * self.Rp + 2 * self.A2 * aw) * self.invA0)


class LinearKernel:
    """I θ̈ + c θ̇ + k θ = τ cos ωt: a forced linear oscillator with a closed-form steady state
    (used to test the steady-state detector)."""

    def __init__(self, inertia, damping, stiffness, torque, frequency):
        b = np.broadcast_arrays(*[np.atleast_1d(np.asarray(v, float)) for v in
                                  (inertia, damping, stiffness, torque, frequency)])
        self.I, self.c, self.k, self.tq, f = (np.array(v) for v in b)
        self.omega = 2 * np.pi * f
        self.period = 1.0 / f

    def acc(self, th, om, cs):
        return (self.tq * cs - self.c * om - self.k * th) / self.I, None

    def jac(self, th, cache):
        return -self.k / self.I, -self.c / self.I


def integrate_periods(th, om, kern, n_steps: int, n_periods: int, *, jacobian: bool = False,
                      record: bool = False):
    """Advance (θ, θ̇) by whole drive periods with RK4, N = ``n_steps`` per period.

    Returns (θ, θ̇, Φ, samples): Φ is the monodromy matrix of the last period (shape
    (n, 2, 2), rows (θ, θ̇), columns (θ0, θ̇0)) when ``jacobian``; ``samples`` is θ at the
    N+1 step points of the last period (shape (N+1, n)) when ``record``.
    """
    table = _drive_table(n_steps)
    h = kern.period / n_steps
    th = np.array(th, dtype=float)
    om = np.array(om, dtype=float)
    n = th.shape[0]
    phi = None
    samples = None
    for period in range(n_periods):
        last = period == n_periods - 1
        do_j = jacobian and last
        if do_j:
            # columns: (δθ, δθ̇) for unit initial perturbations in θ and in θ̇
            p_th = np.array([np.ones(n), np.zeros(n)])
            p_om = np.array([np.zeros(n), np.ones(n)])
        if record and last:
            samples = np.empty((n_steps + 1, n))
            samples[0] = th
        for k in range(n_steps):
            cs = table[k]
            a1, c1 = kern.acc(th, om, cs[0])
            t2, o2 = th + 0.5 * h * om, om + 0.5 * h * a1
            a2, c2 = kern.acc(t2, o2, cs[1])
            t3, o3 = th + 0.5 * h * o2, om + 0.5 * h * a2
            a3, c3 = kern.acc(t3, o3, cs[2])
            t4, o4 = th + h * o3, om + h * a3
            a4, c4 = kern.acc(t4, o4, cs[3])
            if do_j:
                # variational equations δθ̈ = J_θ δθ + J_θ̇ δθ̇ with the same RK4 stages
                jt, jo = kern.jac(th, c1)
                l1t, l1o = p_om, jt * p_th + jo * p_om
                q2t, q2o = p_th + 0.5 * h * l1t, p_om + 0.5 * h * l1o
                jt, jo = kern.jac(t2, c2)
                l2t, l2o = q2o, jt * q2t + jo * q2o
                q3t, q3o = p_th + 0.5 * h * l2t, p_om + 0.5 * h * l2o
                jt, jo = kern.jac(t3, c3)
                l3t, l3o = q3o, jt * q3t + jo * q3o
                q4t, q4o = p_th + h * l3t, p_om + h * l3o
                jt, jo = kern.jac(t4, c4)
                l4t, l4o = q4o, jt * q4t + jo * q4o
                p_th = p_th + h / 6 * (l1t + 2 * l2t + 2 * l3t + l4t)
                p_om = p_om + h / 6 * (l1o + 2 * l2o + 2 * l3o + l4o)
            th = th + h / 6 * (om + 2 * o2 + 2 * o3 + o4)
            om = om + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
            if samples is not None:
                samples[k + 1] = th
        if do_j:
            phi = np.empty((n, 2, 2))
            phi[:, 0, 0], phi[:, 0, 1] = p_th[0], p_th[1]
            phi[:, 1, 0], phi[:, 1, 1] = p_om[0], p_om[1]
    return th, om, phi, samples


def kernel_for(model):
    """The integration kernel of a :class:`PitchModel` (or a kernel passed through)."""
    return Eq62Kernel(model.arrays()) if isinstance(model, PitchModel) else model


def simulate(model: PitchModel, duration: float, *, n_steps: int = 200, theta0=0.0, thetadot0=0.0):
    """θ(t) from (θ0, θ̇0) for ``duration`` seconds (rounded up to whole periods) for every point.

    Returns (t, θ) with t of shape (M, n) and θ of shape (M, n), M = periods·N + 1.
    """
    c = kernel_for(model)
    n = c.omega.shape[0]
    periods = np.ceil(duration / c.period - 1e-9).astype(int)
    m = int(periods.max())
    th = np.full(n, float(theta0))
    om = np.full(n, float(thetadot0))
    ts, ths = [np.zeros(n)], [th.copy()]
    for j in range(m):
        th, om, _, smp = integrate_periods(th, om, c, n_steps, 1, record=True)
        ths.extend(smp[1:])
        ts.extend((j + np.arange(1, n_steps + 1)[:, None] / n_steps * np.ones((1, n))) * c.period)
    return np.array(ts), np.array(ths)


STATUSES = ("periodic", "unstable-orbit", "not-converged", "inaccurate", "tumbling", "diverged")


@dataclass
class SteadyState:
    """The periodic response of eq. 62 per point (arrays of length n)."""

    theta: np.ndarray            # rad, θ at phase 0 on the orbit
    thetadot: np.ndarray         # rad/s
    amplitude: np.ndarray        # rad, half the peak-to-peak of θ over one period
    bias: np.ndarray             # rad, period mean of θ
    max_abs: np.ndarray          # rad, max |θ| over the period
    multipliers: np.ndarray      # (n, 2) complex Floquet multipliers
    residual: np.ndarray         # rad, |P(y) − y| in θ (and θ̇ / ω), max of the two
    iterations: np.ndarray       # Newton iterations used
    status: np.ndarray           # one of STATUSES
    samples: np.ndarray | None = None  # (N+1, n) θ over the steady period (one step count only)
    steps: np.ndarray | None = None     # RK4 steps per period used for each point
    accuracy: np.ndarray | None = None  # estimated error of the fixed point (rad), from the 2N check


def _peak(samples: np.ndarray, sign: float) -> np.ndarray:
    """Max of ``sign``·θ over periodic samples, refined by a parabola through the best three."""
    y = sign * samples[:-1]  # drop the duplicate end point (periodic)
    n = y.shape[0]
    i = np.argmax(y, axis=0)
    cols = np.arange(y.shape[1])
    ym, y0, yp = y[(i - 1) % n, cols], y[i, cols], y[(i + 1) % n, cols]
    den = ym - 2 * y0 + yp
    with np.errstate(divide="ignore", invalid="ignore"):
        delta = np.where(den < 0, 0.5 * (ym - yp) / den, 0.0)
    return sign * (y0 - 0.25 * (ym - yp) * delta)


def _subset(kern, idx):
    """The kernel restricted to the points ``idx`` (every per-point array is indexed)."""
    import copy

    sub = copy.copy(kern)
    n = kern.omega.shape[0]
    for k, v in vars(kern).items():
        if isinstance(v, np.ndarray) and v.shape[:1] == (n,):
            setattr(sub, k, v[idx])
    return sub


def _column_mean(samples: np.ndarray) -> np.ndarray:
    """Mean over the rows, accumulated row by row (the same bits whatever the number of columns)."""
    acc = np.zeros(samples.shape[1])
    for row in samples:
        acc = acc + row
    return acc / samples.shape[0]


def _shoot(c, n_steps, warmup_periods, max_newton, tol, theta0, thetadot0, max_angle):
    n = c.omega.shape[0]
    th = np.broadcast_to(np.asarray(theta0, float), (n,)).copy()
    om = np.broadcast_to(np.asarray(thetadot0, float), (n,)).copy()
    with np.errstate(all="ignore"):
        th, om, _, _ = integrate_periods(th, om, c, n_steps, warmup_periods)
        done = np.zeros(n, bool)
        nonfinite = ~np.isfinite(th) | ~np.isfinite(om)
        bad = nonfinite | (np.abs(th) > max_angle)
        iters = np.zeros(n, int)
        resid = np.full(n, np.inf)
        for it in range(max_newton):
            active = ~done & ~bad
            if not active.any():
                break
            th1, om1, phi, _ = integrate_periods(th, om, c, n_steps, 1, jacobian=True)
            fth, fom = th1 - th, om1 - om
            r = np.maximum(np.abs(fth), np.abs(fom) / c.omega)
            resid = np.where(active, r, resid)
            conv = active & (r < tol)
            done |= conv
            iters = np.where(active, it + 1, iters)
            step = active & ~conv
            dth, dom = _newton_step(phi, fth, fom)
            # damped Newton: a step over 0.3 rad in θ is shortened to 0.3 rad (same direction);
            # a singular step falls back to one period of plain simulation
            ok = np.isfinite(dth) & np.isfinite(dom)
            scale = np.where(np.abs(dth) > 0.3, 0.3 / np.where(ok, np.abs(dth), 1.0), 1.0)
            nth = np.where(ok, th + scale * dth, th1)
            nom = np.where(ok, om + scale * dom, om1)
            th = np.where(step, nth, th)
            om = np.where(step, nom, om)
            nf = step & (~np.isfinite(th) | ~np.isfinite(om))
            nonfinite |= nf
            bad |= nf | (step & (np.abs(th) > max_angle))
        # final, checked period on the orbit
        th1, om1, phi, smp = integrate_periods(th, om, c, n_steps, 1, jacobian=True, record=True)
        final = np.maximum(np.abs(th1 - th), np.abs(om1 - om) / c.omega)
        resid = np.where(done, final, resid)
        mult = np.linalg.eigvals(np.where(np.isfinite(phi), phi, 0.0))
        amp = 0.5 * (_peak(smp, 1.0) - _peak(smp, -1.0))
        bias = _column_mean(smp[:-1])  # periodic trapezoid rule
        mx = np.max(np.abs(smp), axis=0)
        # accuracy: how far the fixed point moves with twice the steps (one Newton step on P_2N)
        th2, om2, _, _ = integrate_periods(th, om, c, 2 * n_steps, 1)
        dth, dom = _newton_step(phi, th2 - th, om2 - om)
        acc = np.maximum(np.abs(dth), np.abs(dom) / c.omega)
    status = np.where(nonfinite, "diverged", np.where(bad, "tumbling", np.where(~done, "not-converged",
                      np.where(np.max(np.abs(mult), axis=1) < 1.0, "periodic", "unstable-orbit"))))
    # a converged orbit must also pass the check on the final period
    status = np.where((status == "periodic") & ~(final < 10 * tol), "not-converged", status)
    acc = np.where(np.isfinite(acc), acc, np.inf)
    return SteadyState(th, om, amp, bias, mx, mult, resid, iters, status.astype(object), smp,
                       np.full(n, n_steps), acc)


def _newton_step(phi, fth, fom):
    """Δ solving (Φ − I) Δ = −F for every point (2 × 2, by Cramer's rule)."""
    m00, m01 = phi[:, 0, 0] - 1, phi[:, 0, 1]
    m10, m11 = phi[:, 1, 0], phi[:, 1, 1] - 1
    det = m00 * m11 - m01 * m10
    return (-fth * m11 + m01 * fom) / det, (-m00 * fom + m10 * fth) / det


def steady_state(model, *, n_steps: int = 200, warmup_periods: int = 20, max_newton: int = 30,
                 tol: float = 1e-9, accuracy: float = 1e-5, max_refine: int = 3, theta0: float = 0.0,
                 thetadot0: float = 0.0, max_angle: float = 2 * math.pi, tumble_periods: int = 200,
                 record: bool = False) -> SteadyState:
    """Periodic response of eq. 62 (or of any kernel) by shooting on the one-period map.

    From (θ0, θ̇0) the system runs ``warmup_periods`` periods, then Newton's method solves
    P(y) = y with the monodromy matrix Φ; a step larger than 0.3 rad in θ is shortened to
    0.3 rad, and a singular one is replaced by a plain period of simulation.  A point is
    converged when |Δθ| < ``tol`` rad and |Δθ̇|/ω < ``tol`` over one period, and is then
    frozen, so its result does not depend on the other points of the batch.

    Accuracy is checked, not assumed: one period with 2N steps from the orbit, turned into
    the shift of the fixed point by one Newton step, must be below ``accuracy`` (rad, and
    rad/ω for θ̇); a point that fails is solved again with 2N, 4N, ... steps (up to
    ``max_refine`` doublings; each point on its own), starting from its coarser orbit, and a
    point whose integration blew up starts again from (θ0, θ̇0).

    Status: ``periodic`` when all Floquet multipliers (eigenvalues of Φ at the fixed point)
    lie inside the unit circle, ``unstable-orbit`` otherwise; ``not-converged`` when Newton
    fails in ``max_newton`` iterations; ``inaccurate`` when the step check still fails after
    the last refinement; ``tumbling`` when |θ| passes ``max_angle`` rad (the body turns over
    and over: no periodic orbit in θ), during the search or within ``tumble_periods`` further
    periods of simulation after Newton failed; ``diverged`` for a non-finite state at every
    step count.
    """
    kern = kernel_for(model)
    args = (warmup_periods, max_newton, tol, theta0, thetadot0, max_angle)
    out = _shoot(kern, n_steps, *args)

    def needs(ss):
        return (ss.status == "diverged") | ((ss.status == "periodic") & ~(ss.accuracy < accuracy))

    need = needs(out)
    for level in range(1, max_refine + 1):
        if not need.any():
            break
        # an orbit found with fewer steps is a good start (no warm-up); a blown-up one starts from rest
        warm = need & np.isfinite(out.theta) & np.isfinite(out.thetadot) & (out.status != "diverged")
        new_need = np.zeros_like(need)
        for idx, start in ((np.where(warm)[0], True), (np.where(need & ~warm)[0], False)):
            if not idx.size:
                continue
            if start:
                sub = _shoot(_subset(kern, idx), n_steps * 2 ** level, 0, max_newton, tol, out.theta[idx],
                             out.thetadot[idx], max_angle)
            else:
                sub = _shoot(_subset(kern, idx), n_steps * 2 ** level, *args)
            for name in ("theta", "thetadot", "amplitude", "bias", "max_abs", "residual", "iterations", "status",
                         "steps", "accuracy"):
                getattr(out, name)[idx] = getattr(sub, name)
            out.multipliers[idx] = sub.multipliers
            new_need[idx] = needs(sub)
        out.samples = None  # mixed step counts: no common sample grid
        need = new_need
    out.status[need & (out.status == "periodic")] = "inaccurate"
    # a point without a fixed point: does the body turn over?  Simulate on from the last state.
    idx = np.where(out.status == "not-converged")[0]
    if idx.size:
        sub = _subset(kern, idx)
        th, om = out.theta[idx].copy(), out.thetadot[idx].copy()
        steps = int(out.steps[idx].max())
        over = np.zeros(idx.size, bool)
        with np.errstate(all="ignore"):
            for _ in range(tumble_periods):
                th, om, _, _ = integrate_periods(th, om, sub, steps, 1)
                over |= ~(np.abs(th) <= max_angle)
                if over.all():
                    break
        out.status[idx[over]] = "tumbling"
    if not record:
        out.samples = None
    return out


def steady_state_reference(point: dict, *, rtol: float = 1e-10, tol: float = 1e-9, max_periods: int = 20000):
    """The straightforward per-point reference: ``solve_ivp`` period after period from rest until
    the period-to-period change of both θ and θ̇/ω is below ``tol`` (or ``max_periods``).

    Returns (amplitude rad, bias rad, periods used, converged).
    """
    from scipy.integrate import solve_ivp

    A0, A1, A2 = point["A0"], point["A1"], point["A2"]
    Fl = point["buoyancy_force"] * point["buoyancy_arm"]
    tau = point["bias_torque"]
    R, Rp, a0, f = point["wing_span"], point["mean_chord"], point["stroke_amplitude"], point["frequency"]
    w = 2 * np.pi * f
    T = 1.0 / f

    def rhs(t, y):
        x = R * a0 * w * math.cos(w * t) + Rp * y[1]
        return [y[1], -(A1 * abs(x) * x + A2 * abs(y[1]) * y[1] + Fl * math.sin(y[0]) + tau) / A0]

    y = np.array([0.0, 0.0])
    frac = np.linspace(0, 1, 401)
    for k in range(max_periods):
        t_span = (k * T, (k + 1) * T)
        t_eval = np.clip(t_span[0] + frac * T, *t_span)
        sol = solve_ivp(rhs, t_span, y, method="DOP853", rtol=rtol, atol=1e-12, t_eval=t_eval)
        y_new = sol.y[:, -1]
        ch = max(abs(y_new[0] - y[0]), abs(y_new[1] - y[1]) / w)
        y = y_new
        if ch < tol:
            th = sol.y[0]
            return 0.5 * (th.max() - th.min()), float(np.mean(th[:-1])), k + 1, True
    th = sol.y[0]
    return 0.5 * (th.max() - th.min()), float(np.mean(th[:-1])), max_periods, False


def forced_linear_amplitude(inertia: float, damping: float, stiffness: float, torque: float, omega: float) -> float:
    """Steady amplitude of I θ̈ + c θ̇ + k θ = τ cos ωt: τ / √((k − I ω²)² + (c ω)²)."""
    return torque / math.hypot(stiffness - inertia * omega ** 2, damping * omega)


# --------------------------------------------------------------------- readings and calibration

POINT_KEYS = ("A0", "A1", "A2", "buoyancy_force", "buoyancy_arm", "bias_torque", "wing_span", "mean_chord",
              "stroke_amplitude", "frequency")


def model_from_points(points: list[dict]) -> PitchModel:
    """A vectorised :class:`PitchModel` from a list of per-point parameter dicts (SI)."""
    return PitchModel(**{k: np.array([float(p[k]) for p in points]) for k in POINT_KEYS})


def torque_limited_stroke(stroke_amplitude, frequency, reference_frequency):
    """Stroke amplitude under a fixed actuator torque against quadratic wing drag (rad).

    Drag torque ∝ (α0 ω)², so a fixed drive torque gives α0 ∝ 1/f:
    α0(f) = α0(f_ref) · f_ref / f (a reading of the torque drive of Text S5, eq. 45).
    """
    return np.asarray(stroke_amplitude) * reference_frequency / np.asarray(frequency)


def window_amplitude(model: PitchModel, duration: float, *, n_steps: int = 200):
    """A fixed-length simulation from rest (another reading of Fig. S12 D/E).

    Returns (half peak-to-peak over the whole window, over its last period, window mean) in rad.
    """
    t, th = simulate(model, duration, n_steps=n_steps)
    last = th[-(n_steps + 1):]
    return 0.5 * (th.max(0) - th.min(0)), 0.5 * (last.max(0) - last.min(0)), th.mean(0)


def amplitude_ratio(base: dict, f_low: float, f_high: float, *, stroke_low=None, stroke_high=None,
                    n_steps: int = 200, **over) -> np.ndarray:
    """Steady pitch amplitude at ``f_low`` over that at ``f_high`` for arrays of overrides.

    ``over`` maps parameter names to arrays (broadcast together); ``stroke_low``/``stroke_high``
    replace the stroke amplitude at each frequency (for the torque-limited reading).
    Returns the ratio (NaN where either orbit is not ``periodic``).
    """
    arrs = np.broadcast_arrays(*[np.atleast_1d(np.asarray(v, float)) for v in over.values()]) if over else []
    shape = arrs[0].shape if arrs else (1,)
    cols = {k: np.full(shape, float(base[k])) for k in POINT_KEYS}
    for k, v in zip(over, arrs):
        cols[k] = np.array(v, float)
    lo, hi = dict(cols), dict(cols)
    lo["frequency"] = np.full(shape, float(f_low))
    hi["frequency"] = np.full(shape, float(f_high))
    if stroke_low is not None:
        lo["stroke_amplitude"] = np.broadcast_to(stroke_low, shape).astype(float)
    if stroke_high is not None:
        hi["stroke_amplitude"] = np.broadcast_to(stroke_high, shape).astype(float)
    both = {k: np.concatenate([lo[k].ravel(), hi[k].ravel()]) for k in POINT_KEYS}
    ss = steady_state(PitchModel(**both), n_steps=n_steps)
    n = int(np.prod(shape))
    ok = (ss.status[:n] == "periodic") & (ss.status[n:] == "periodic")
    ratio = np.where(ok, ss.amplitude[:n] / np.where(ok, ss.amplitude[n:], 1.0), np.nan)
    return ratio.reshape(shape)


@dataclass
class Calibration:
    """Result of the search for (R, R', α0) reproducing a target amplitude ratio."""

    target: float
    found: bool
    best: dict                # wing_span, mean_chord, stroke_amplitude (SI) of the closest ratio
    best_ratio: float
    ratio_range: tuple        # (min, max) ratio over the searched box
    grid: dict                # arrays: wing_span, mean_chord, stroke_amplitude, ratio
    sensitivity: dict         # d ln(ratio) / d ln(x) at the nominal point, per parameter
    nominal_ratio: float


def calibrate_ratio(base: dict, ranges: dict, *, target: float = 3.0, f_low: float = 5.0, f_high: float = 10.0,
                    n: int = 9, rel_tol: float = 0.05, n_steps: int = 200) -> Calibration:
    """Search the box ``ranges`` (name -> (low, high), SI) of (wing_span, mean_chord,
    stroke_amplitude) for a steady amplitude ratio amp(f_low)/amp(f_high) equal to ``target``.

    Eq. 62 contains R and α0 only through R α0 (with R' apart), so the search runs over
    (R α0, R') on an n × n log grid; each product is mapped back to an (R, α0) inside its
    ranges.  ``found`` when the closest ratio is within ``rel_tol`` of the target.
    Sensitivities are central differences (±5 %) of ln ratio at the nominal ``base``.
    """
    (r0, r1), (c0, c1), (a0, a1) = ranges["wing_span"], ranges["mean_chord"], ranges["stroke_amplitude"]
    prod = np.geomspace(r0 * a0, r1 * a1, n)
    chord = np.geomspace(c0, c1, n)
    P, C = np.meshgrid(prod, chord, indexing="ij")
    # split R α0 = P: prefer the nominal R, clipped into its range
    R = np.clip(np.full_like(P, base["wing_span"]), np.maximum(r0, P / a1), np.minimum(r1, P / a0))
    A = P / R
    ratio = amplitude_ratio(base, f_low, f_high, wing_span=R, mean_chord=C, stroke_amplitude=A, n_steps=n_steps)
    err = np.abs(np.log(np.where(np.isfinite(ratio), ratio, np.inf) / target))
    i = np.unravel_index(np.nanargmin(err), err.shape) if np.isfinite(err).any() else (0, 0)
    best = {"wing_span": float(R[i]), "mean_chord": float(C[i]), "stroke_amplitude": float(A[i])}
    names = ("wing_span", "mean_chord", "stroke_amplitude")
    over = {k: np.array([base[k]] * (2 * len(names) + 1), float) for k in names}
    for j, k in enumerate(names):
        over[k][1 + 2 * j] *= 1.05
        over[k][2 + 2 * j] /= 1.05
    rs = amplitude_ratio(base, f_low, f_high, n_steps=n_steps, **over)
    sens = {k: float((math.log(rs[1 + 2 * j]) - math.log(rs[2 + 2 * j])) / (2 * math.log(1.05)))
            for j, k in enumerate(names)}
    fin = ratio[np.isfinite(ratio)]
    best_ratio = float(ratio[i]) if np.isfinite(ratio[i]) else float("nan")
    return Calibration(target, bool(np.isfinite(best_ratio) and abs(best_ratio / target - 1) <= rel_tol), best,
                       best_ratio, (float(fin.min()), float(fin.max())) if fin.size else (math.nan, math.nan),
                       {"wing_span": R.ravel(), "mean_chord": C.ravel(), "stroke_amplitude": A.ravel(),
                        "ratio": ratio.ravel()}, sens, float(rs[0]))


def stroke_exponent_for_ratio(base: dict, target: float, f_low: float, f_high: float, *, n_steps: int = 200,
                              p_max: float = 4.0, rtol: float = 1e-4, max_iter: int = 8) -> float:
    """Exponent p of a stroke amplitude α0 ∝ f^−p (α0 at ``f_high`` = base value) that makes the
    steady amplitude ratio amp(f_low)/amp(f_high) equal ``target`` (NaN when there is none with a
    periodic orbit, a stroke up to 180° and p ≤ ``p_max``).

    p = 1 is a fixed torque against quadratic drag, p = 2 a fixed force on an inertia-dominated
    stroke.  The amplitude is close to proportional to α0, so a fixed-point iteration
    p ← p + ln(target / ratio) / ln(f_high / f_low) converges in a few steps.
    """
    a_hi = float(base["stroke_amplitude"])
    lf = math.log(f_high / f_low)
    p_cap = min(p_max, math.log(math.pi / a_hi) / lf) if a_hi < math.pi else 0.0
    p = min(math.log(target) / lf, p_cap)
    for _ in range(max_iter):
        r = float(amplitude_ratio(base, f_low, f_high, stroke_low=a_hi * (f_high / f_low) ** p, stroke_high=a_hi,
                                  n_steps=n_steps)[0])
        if not math.isfinite(r) or r <= 0:
            return float("nan")
        if abs(r / target - 1) < rtol:
            return p
        p_new = p + math.log(target / r) / lf
        if p_new > p_cap + 1e-12 and p >= p_cap - 1e-12:
            return float("nan")
        p = min(p_new, p_cap)
    return float("nan")
