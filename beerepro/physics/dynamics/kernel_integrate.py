"""Compiled kernels of the Text S5 model, part 5: the one integration driver.

Following scipy's ``OdeSolver``, the driver owns what every method shares: the initial step
(Hairer, Nørsett & Wanner, as scipy's ``select_initial_step``), the error norm, step-size control,
sampling at the requested times on the method's dense output, the tip-over event and termination.
A method supplies only its step, its dense output and, for a W-method, the upkeep of its
approximate Jacobian: ``kernel_rk45`` (scipy's RK45) and ``kernel_rosw`` (ROS34PW2).  The method
is an integer switch (``RK45``, ``ROS34PW2``) in a handful of small dispatch functions rather
than a function passed as an argument: numba compiles and caches this driver once for both
methods, where a first-class function argument would compile one driver per method and defeat
the on-disk cache.  The controllers differ in parameters only (the error estimator's order, the
largest growth and whether Gustafsson's predictive limit applies), so the loop exists once.

Import through ``kernels`` (which places numba's cache by a hash of every kernel source file).
"""
from __future__ import annotations

import numpy as np

from .._numba import njit
import beerepro.physics.dynamics.kernel_rk45 as rk45
import beerepro.physics.dynamics.kernel_rosw as rosw
from .kernel_loads import rhs, rhs_and_rate

RK45 = 0
ROS34PW2 = 1
TIP_PITCH = np.radians(85.0)
TIP_ROLL = np.radians(90.0)


def method_tables(name: str) -> tuple:
    """The trailing arguments of :func:`integrate` for method ``name`` ("RK45" or "ROS34PW2"):
    (method, A, G, b, e, P, nodes, gamma, jac_every, error_order, fac_max, predictive).

    RK45: A, b, nodes, e, P are scipy's Dormand-Prince A, B, C, E, P; G is unused.  ROS34PW2: A, G, b, e, P,
    nodes, gamma are ``kernel_rosw.ros34pw2``'s A, C, M, E, P, alpha, gamma (transformed variables)."""
    if name == "RK45":
        A, B, C, E, P = rk45.tableau()
        return (RK45, A, np.zeros((1, 1)), B, E, P, C, 0.0, 0, rk45.ERROR_ORDER, rk45.FAC_MAX, False)
    if name == "ROS34PW2":
        A, C, M, E, P, alpha, gamma, jac_every = rosw.ros34pw2()
        return (ROS34PW2, A, C, M, E, P, alpha, gamma, jac_every, rosw.ERROR_ORDER, rosw.FAC_MAX, True)
    raise ValueError(f"no compiled method {name!r}")


@njit(cache=True)
def _tip(y):
    return min(TIP_PITCH - abs(y[4]), TIP_ROLL - abs(y[3]))


@njit(cache=True)
def _norm(v, y, y_new, atol, rtol):
    """The RMS norm of v scaled by atol + rtol max(|y|, |y_new|) (scipy's)."""
    s = 0.0
    for i in range(v.size):
        sc = atol[i] + max(abs(y[i]), abs(y_new[i])) * rtol
        e = v[i] / sc
        s += e * e
    return np.sqrt(s / v.size)


@njit(cache=True)
def _step(method, t, y, f, ft, hh, S, J, W, piv, ut, Ys, r, c, rs, chords, M6, A, G, b, e, nodes, gamma):
    """The method's step: (ok, y_new, error estimate, f at the end if the method made it, right-hand sides)."""
    if method == RK45:
        y_new, err, f_new = rk45.step(t, y, f, hh, S, c, rs, chords, M6, A, b, nodes, e)
        return True, y_new, err, f_new, 6
    ok, y_new, err, nfev = rosw.step(t, y, f, ft, hh, S, J, W, piv, ut, Ys, r, c, rs, chords, M6, A, G, b, e, nodes,
                                     gamma)
    return ok, y_new, err, f, nfev


@njit(cache=True)
def _dense(method, y, S, P, hh, x):
    if method == RK45:
        return rk45.dense(y, S, P, hh, x)
    return rosw.dense(y, S, P, x)


@njit(cache=True)
def integrate(y0, t_end, t_eval, rtol, atol, max_step, stop_on_tip, c, rs, chords, M6,
              method, A, G, b, e, P, nodes, gamma, jac_every, error_order, fac_max, predictive):
    """Integrate d/dt y = ``kernel_loads.rhs`` from (0, y0) to t_end by ``method`` (the tail of
    :func:`method_tables`); returns (t, y, status, nfev) with y sampled at ``t_eval``.

    status 0: reached t_end; 1: |pitch| reached 85 deg or |roll| 90 deg (the state there, located on the
    dense output, is the last row); -1: the step size fell below the spacing of floats (the rows up to the
    failure are kept).  nfev counts every right-hand side, a Jacobian's included.
    """
    n = y0.size
    ne = t_eval.size
    w_method = method == ROS34PW2      # a W-method: needs ∂f/∂t and keeps an approximate Jacobian
    ex = 1.0 / (error_order + 1.0)
    Tout = np.empty(ne + 1)
    Yout = np.empty((ne + 1, n))
    nout = 0
    y = y0.copy()
    t = 0.0
    f, ft = rhs_and_rate(t, y, c, rs, chords, M6, w_method)
    nfev = 1
    # initial step (Hairer, Norsett & Wanner, as scipy's select_initial_step)
    d0 = _norm(y, y, y, atol, rtol)
    d1 = _norm(f, y, y, atol, rtol)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, t_end)
    f1 = rhs(t + h0, y + h0 * f, c, rs, chords, M6)
    nfev += 1
    d2 = _norm(f1 - f, y, y, atol, rtol) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** ex
    h = min(100 * h0, h1, max_step)
    if not h > 0:            # a non-finite start: let the step control shrink to its failure
        h = min(1e-6, t_end)
    while nout < ne and t_eval[nout] <= t:
        Tout[nout] = t
        Yout[nout] = y
        nout += 1
    S = np.empty((P.shape[0], n))   # the stages the dense output reads
    J = np.empty((n, n))
    W = np.empty((n, n))
    piv = np.empty(n, dtype=np.int64)
    ut = np.empty(P.shape[0])
    Ys = np.empty(n)
    r = np.empty(n)
    thresh = np.empty(n)
    jac = np.zeros(2, dtype=np.int64)
    if w_method:
        nfev += rosw.jacobian_start(t, y, f, atol, rtol, thresh, J, jac, c, rs, chords, M6)
    h_prev = 0.0              # the last accepted step and its error norm (for the predictive control)
    en_prev = 1.0
    g_old = _tip(y)
    while t < t_end:
        min_step = 10 * np.abs(np.nextafter(t, np.inf) - t)
        h = min(h, max_step)
        if h < min_step:
            h = min_step
        rejected = False
        while True:
            if not h >= min_step:
                return Tout[:nout], Yout[:nout], -1, nfev
            t_new = t + h
            if t_new - t_end > 0:
                t_new = t_end
            hh = t_new - t
            ok, y_new, err, f_new, used = _step(method, t, y, f, ft, hh, S, J, W, piv, ut, Ys, r, c, rs, chords, M6,
                                                A, G, b, e, nodes, gamma)
            nfev += used
            en = _norm(err, y, y_new, atol, rtol) if ok else np.nan
            if not np.isfinite(en):
                h = 0.2 * hh
                rejected = True
                if w_method:
                    nfev += rosw.jacobian_after_reject(False, t, y, f, thresh, J, jac, c, rs, chords, M6)
                continue
            if en < 1:
                if en == 0:
                    fac = fac_max
                else:
                    fac = min(fac_max, 0.9 * en ** (-ex))
                    if predictive and h_prev > 0.0:
                        # Gustafsson's predictive control (Hairer & Wanner II, eq. IV.8.21)
                        fac = min(fac, 0.9 * (hh / h_prev) * (en_prev / en) ** ex * en ** (-ex))
                if rejected:
                    fac = min(1.0, fac)
                h_prev = hh
                en_prev = max(en, 1e-4)
                h = hh * fac
                break
            h = hh * max(0.2, 0.9 * en ** (-ex))
            rejected = True
            if w_method:
                nfev += rosw.jacobian_after_reject(True, t, y, f, thresh, J, jac, c, rs, chords, M6)
        ft_new = ft
        if w_method:         # the W-method's stages need f and ∂f/∂t at the new point
            f_new, ft_new = rhs_and_rate(t_new, y_new, c, rs, chords, M6, True)
            nfev += 1
        # tip-over event on the dense output (bisection)
        t_stop = t_new
        g_new = _tip(y_new) if stop_on_tip else 1.0
        hit = stop_on_tip and g_old > 0 and g_new <= 0
        if hit:
            lo, hi = 0.0, 1.0
            for _ in range(60):
                m = 0.5 * (lo + hi)
                if _tip(_dense(method, y, S, P, hh, m)) > 0:
                    lo = m
                else:
                    hi = m
            t_stop = t + hi * hh
        while nout < ne and t_eval[nout] <= t_stop:
            x = (t_eval[nout] - t) / hh
            Tout[nout] = t_eval[nout]
            Yout[nout] = _dense(method, y, S, P, hh, x) if t_eval[nout] < t_new else y_new
            nout += 1
        if hit:
            Tout[nout] = t_stop
            Yout[nout] = _dense(method, y, S, P, hh, (t_stop - t) / hh)
            nout += 1
            return Tout[:nout], Yout[:nout], 1, nfev
        t, y, f, ft, g_old = t_new, y_new, f_new, ft_new, g_new
        if w_method:
            nfev += rosw.jacobian_after_advance(t < t_end, t, y, f, thresh, J, jac, jac_every, c, rs, chords, M6)
    return Tout[:nout], Yout[:nout], 0, nfev
