"""numba-compiled RK4 over whole drive periods for eq. 62: the same arithmetic as the numpy route.

:func:`.shooting.integrate_periods_numpy` with :class:`.eq62.Eq62Kernel` is the reference; this
module compiles the very functions of eq. 62 that route calls (``_eq62_rhs``: θ̈ and its derivatives,
written once) and runs the same RK4 stages, the same variational equations and the same operation order,
one point at a time with its state in registers, so the per-step numpy overhead (a few dozen
array operations per step, whatever the batch size) is gone.  Every point's arithmetic is its
own, as in the numpy route.  ``tests/physics/test_stability.py`` requires the two routes to
agree bit for bit.  numba is optional: :func:`available` says whether it can be used.  Import it through
:func:`.eq62.compiled_kernels`, which places its cache.
"""
from __future__ import annotations

import numpy as np

from .._numba import available, njit  # noqa: F401  (available: for this module's users)
import beerepro.physics.stability._eq62_rhs as _eq62_rhs  # by its full name: "from ." names the package, whose __init__ imports eq62, which imports this module

# eq. 62 itself, θ̈ and its derivatives: the numpy route's own functions, compiled for one point's floats
_acc = njit(cache=True)(_eq62_rhs.acceleration)
_jac = njit(cache=True)(_eq62_rhs.jacobian)


@njit(cache=True)
def _step(A1, A2, invA0, Fl, tau, Ra0w, Rp, th, om, h, cs):
    """One RK4 step from (θ, θ̇) with the drive ``cs`` at its four stages: (θ, θ̇ after it, then the
    stage states and |chord speed|, |θ̇| of each stage, for the variational equations)."""
    a1, ax1, aw1 = _acc(A1, A2, invA0, Fl, tau, Ra0w, Rp, th, om, cs[0])
    t2, o2 = th + 0.5 * h * om, om + 0.5 * h * a1
    a2, ax2, aw2 = _acc(A1, A2, invA0, Fl, tau, Ra0w, Rp, t2, o2, cs[1])
    t3, o3 = th + 0.5 * h * o2, om + 0.5 * h * a2
    a3, ax3, aw3 = _acc(A1, A2, invA0, Fl, tau, Ra0w, Rp, t3, o3, cs[2])
    t4, o4 = th + h * o3, om + h * a3
    a4, ax4, aw4 = _acc(A1, A2, invA0, Fl, tau, Ra0w, Rp, t4, o4, cs[3])
    return (th + h / 6 * (om + 2 * o2 + 2 * o3 + o4), om + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4),
            t2, t3, t4, ax1, aw1, ax2, aw2, ax3, aw3, ax4, aw4)


@njit(cache=True)
def integrate(th_in, om_in, A1v, A2v, invA0v, Flv, tauv, Ra0wv, Rpv, period, table, n_periods, jacobian, record):
    """(θ, θ̇, Φ (n, 2, 2), samples (N+1, n)) after ``n_periods`` periods; Φ and samples of the last period."""
    n = th_in.shape[0]
    n_steps = table.shape[0]
    th_out = np.empty(n)
    om_out = np.empty(n)
    phi = np.zeros((n, 2, 2))
    samples = np.empty((n_steps + 1 if record else 0, n))
    for i in range(n):
        A1, A2, invA0, Fl, tau, Ra0w, Rp = A1v[i], A2v[i], invA0v[i], Flv[i], tauv[i], Ra0wv[i], Rpv[i]
        h = period[i] / n_steps
        th = th_in[i]
        om = om_in[i]
        pt0 = pt1 = po0 = po1 = 0.0
        for per in range(n_periods):
            last = per == n_periods - 1
            do_j = jacobian and last
            if do_j:
                pt0, pt1, po0, po1 = 1.0, 0.0, 0.0, 1.0
            if record and last:
                samples[0, i] = th
            for k in range(n_steps):
                th1, om1, t2, t3, t4, ax1, aw1, ax2, aw2, ax3, aw3, ax4, aw4 = _step(
                    A1, A2, invA0, Fl, tau, Ra0w, Rp, th, om, h, table[k])
                if do_j:
                    # variational equations, columns 0 (δθ0) and 1 (δθ̇0), the same RK4 stages
                    jt, jo = _jac(A1, A2, invA0, Fl, Rp, th, ax1, aw1)
                    l1t0, l1o0 = po0, jt * pt0 + jo * po0
                    l1t1, l1o1 = po1, jt * pt1 + jo * po1
                    q2t0, q2o0 = pt0 + 0.5 * h * l1t0, po0 + 0.5 * h * l1o0
                    q2t1, q2o1 = pt1 + 0.5 * h * l1t1, po1 + 0.5 * h * l1o1
                    jt, jo = _jac(A1, A2, invA0, Fl, Rp, t2, ax2, aw2)
                    l2t0, l2o0 = q2o0, jt * q2t0 + jo * q2o0
                    l2t1, l2o1 = q2o1, jt * q2t1 + jo * q2o1
                    q3t0, q3o0 = pt0 + 0.5 * h * l2t0, po0 + 0.5 * h * l2o0
                    q3t1, q3o1 = pt1 + 0.5 * h * l2t1, po1 + 0.5 * h * l2o1
                    jt, jo = _jac(A1, A2, invA0, Fl, Rp, t3, ax3, aw3)
                    l3t0, l3o0 = q3o0, jt * q3t0 + jo * q3o0
                    l3t1, l3o1 = q3o1, jt * q3t1 + jo * q3o1
                    q4t0, q4o0 = pt0 + h * l3t0, po0 + h * l3o0
                    q4t1, q4o1 = pt1 + h * l3t1, po1 + h * l3o1
                    jt, jo = _jac(A1, A2, invA0, Fl, Rp, t4, ax4, aw4)
                    l4t0, l4o0 = q4o0, jt * q4t0 + jo * q4o0
                    l4t1, l4o1 = q4o1, jt * q4t1 + jo * q4o1
                    pt0 = pt0 + h / 6 * (l1t0 + 2 * l2t0 + 2 * l3t0 + l4t0)
                    pt1 = pt1 + h / 6 * (l1t1 + 2 * l2t1 + 2 * l3t1 + l4t1)
                    po0 = po0 + h / 6 * (l1o0 + 2 * l2o0 + 2 * l3o0 + l4o0)
                    po1 = po1 + h / 6 * (l1o1 + 2 * l2o1 + 2 * l3o1 + l4o1)
                th, om = th1, om1
                if record and last:
                    samples[k + 1, i] = th
        th_out[i] = th
        om_out[i] = om
        if jacobian:
            phi[i, 0, 0], phi[i, 0, 1] = pt0, pt1
            phi[i, 1, 0], phi[i, 1, 1] = po0, po1
    return th_out, om_out, phi, samples


@njit(cache=True)
def window(A1v, A2v, invA0v, Flv, tauv, Ra0wv, Rpv, period, table, n_periods, x):
    """Runs from rest of ``n_periods[i]`` periods, read on the fly: (whole, last, mean), each (n,).

    whole and last are half the peak-to-peak of θ over all the run's step points and over its last
    period's; mean is the window mean of :func:`.eq62.window_amplitude` over ``x[i]`` periods (the
    per-period trapezoid of the step points, summed in sample order, then over periods in order),
    the same operations in the same order as that function's reading of recorded samples.  A point
    whose state stops being finite ends at once with NaN."""
    n = A1v.shape[0]
    n_steps = table.shape[0]
    whole = np.full(n, np.nan)
    last_pp = np.full(n, np.nan)
    mean = np.full(n, np.nan)
    for i in range(n):
        A1, A2, invA0, Fl, tau, Ra0w, Rp = A1v[i], A2v[i], invA0v[i], Flv[i], tauv[i], Ra0wv[i], Rpv[i]
        h = period[i] / n_steps
        m = n_periods[i]
        k_in = min(int(np.floor(x[i] + 1e-9)), m)  # whole periods inside the window
        th = 0.0
        om = 0.0
        wmax = wmin = th
        lmax = lmin = th
        full = 0.0
        part = 0.0
        finite = True
        for per in range(m):
            start = th
            left = th  # the period's samples, from its start, summed in order (a cumsum's last entry)
            if per == m - 1:
                lmax = lmin = th
            for k in range(n_steps):
                th, om = _step(A1, A2, invA0, Fl, tau, Ra0w, Rp, th, om, h, table[k])[:2]
                if k < n_steps - 1:
                    left = left + th
                wmax = max(wmax, th)
                wmin = min(wmin, th)
                if per == m - 1:
                    lmax = max(lmax, th)
                    lmin = min(lmin, th)
            if not (np.isfinite(th) and np.isfinite(om)):
                finite = False
                break
            p_mean = (left + 0.5 * (th - start)) / n_steps
            if per < k_in:
                full = full + p_mean
            elif per == k_in:
                part = (x[i] - k_in) * p_mean
        if finite:
            whole[i] = 0.5 * (wmax - wmin)
            last_pp[i] = 0.5 * (lmax - lmin)
            mean[i] = (full + part) / x[i]
    return whole, last_pp, mean
