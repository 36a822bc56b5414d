"""Reference solutions for the Text S7 shooting solver (test and benchmark code, not the package).

``LinearKernel`` is a forced linear oscillator with a closed-form steady state, to test the
detector of :mod:`beerepro.physics.stability.shooting` on a problem with a known answer;
``steady_state_reference`` is the straightforward per-point loop the vectorised solver is
compared against (tests/physics/test_stability.py, benchmarks/bench_stability.py).
Both load it by its path (the tests run with ``--import-mode=importlib``).
"""
from __future__ import annotations

import math

import numpy as np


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


def forced_linear_amplitude(inertia: float, damping: float, stiffness: float, torque: float, omega: float) -> float:
    """Steady amplitude of I θ̈ + c θ̇ + k θ = τ cos ωt: τ / √((k − I ω²)² + (c ω)²)."""
    return torque / math.hypot(stiffness - inertia * omega ** 2, damping * omega)


def steady_state_reference(point, *, rtol: float = 1e-10, tol: float = 1e-9, max_periods: int = 20000):
    """The straightforward per-point reference for eq. 62: ``solve_ivp`` period after period from rest
    until the period-to-period change of both θ and θ̇/ω is below ``tol`` (or ``max_periods``).

    ``point`` is a scalar :class:`~beerepro.physics.stability.PitchModel`.
    Returns (amplitude rad, bias rad, periods used, converged).
    """
    from scipy.integrate import solve_ivp

    A0, A1, A2 = point.A0, point.A1, point.A2
    Fl = point.buoyancy_force * point.buoyancy_arm
    tau = point.bias_torque
    R, Rp, a0, f = point.wing_span, point.mean_chord, point.stroke_amplitude, point.frequency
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

