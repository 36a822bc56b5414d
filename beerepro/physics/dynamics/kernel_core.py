"""Compiled kernels of the Text S5 model, part 1: frames, D(q), C(q, q̇) q̇ and g(q) (see kernels.py).

Import through ``kernels`` (which places numba's cache by a hash of every kernel source file).
"""
from __future__ import annotations

import numpy as np

from .._numba import njit
from ..rotations import fill_rotation
from .packing import (K_BH, K_BUOY, K_G, K_IB0, K_JA, K_MT0, K_MW, K_PY, K_PZ, K_WCC,  # noqa: F401
                      K_WCS, K_MB)

# ----------------------------------------------------------------------------- frames

# the elementary rotation of rotations.py, compiled (its one definition; numba compiles the same source)
_fill_rotation = njit(cache=True)(fill_rotation)


@njit(cache=True)
def _rot_into(a, axis, R):
    """The rotation by ``a`` about body axis ``axis`` (0 x, 1 y, 2 z), written into the 3x3 array R."""
    R[:, :] = 0.0
    _fill_rotation(np.cos(a), np.sin(a), axis, R)


@njit(cache=True)
def _mm_into(A, B, C):
    """C = A B for 3x3 arrays (C distinct from A and B)."""
    for i in range(3):
        for j in range(3):
            C[i, j] = A[i, 0] * B[0, j] + A[i, 1] * B[1, j] + A[i, 2] * B[2, j]


@njit(cache=True)
def _cross(a, b):
    out = np.empty(3)
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]
    return out


@njit(cache=True)
def frames(q, c):
    """Rotations (3, 3, 3: body, right, left), joint axes (10, 3, zero for translations), pivots (2, 3).

    The intermediate rotations live in one work array (no allocation per product)."""
    W = np.empty((6, 3, 3))
    T = W[0]
    Rpsi = W[1]
    Rpt = W[2]
    RbF = W[3]
    Rbr = W[4]
    Rbl = W[5]
    R = np.empty((3, 3, 3))
    Rb = R[0]
    _rot_into(q[5], 2, Rpsi)
    _rot_into(q[4], 1, T)
    _mm_into(Rpsi, T, Rpt)
    _rot_into(q[3], 0, T)
    _mm_into(Rpt, T, Rb)
    for i in range(3):
        RbF[i, 0] = -Rb[i, 0]
        RbF[i, 1] = -Rb[i, 1]
        RbF[i, 2] = Rb[i, 2]
    _rot_into(q[6], 2, T)
    _mm_into(Rb, T, Rbr)
    _rot_into(q[8], 2, T)
    _mm_into(RbF, T, Rbl)
    _rot_into(q[7], 1, T)
    _mm_into(Rbr, T, R[1])
    _rot_into(q[9], 1, T)
    _mm_into(Rbl, T, R[2])
    A = np.zeros((10, 3))
    piv = np.empty((2, 3))
    for i in range(3):
        A[3, i] = Rpt[i, 0]
        A[4, i] = Rpsi[i, 1]
        A[6, i] = Rb[i, 2]
        A[7, i] = Rbr[i, 1]
        A[8, i] = RbF[i, 2]
        A[9, i] = Rbl[i, 1]
        piv[0, i] = Rb[i, 1] * c[K_PY] + Rb[i, 2] * c[K_PZ]     # pivot - COM, world frame
        piv[1, i] = -Rb[i, 1] * c[K_PY] + Rb[i, 2] * c[K_PZ]
    A[5, 2] = 1.0
    return R, A, piv


# ----------------------------------------------------------------------------- inertia


@njit(cache=True)
def _cr(a0, a1, a2, b0, b1, b2):
    """a × b of scalars (no array)."""
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(cache=True)
def _twists(q, qd, c, R, A, piv):
    """Body-frame twist Jacobians B (3, 6, 10) and Ḃ q̇ (3, 6) of body, right wing, left wing.

    Only the columns a body moves with are written (the body: 0-5; a wing: 0-5 and its own two joints);
    the others stay zero.  Vectors are scalar triples, so nothing is allocated but B and Ḃ q̇."""
    B = np.zeros((3, 6, 10))
    Bd = np.zeros((3, 6))
    # world angular velocity of the body and the axis rates of the body rotations
    wpsi2 = qd[5]
    at0, at1, at2 = _cr(0.0, 0.0, wpsi2, A[4, 0], A[4, 1], A[4, 2])
    wpt0 = 0.0 + qd[4] * A[4, 0]
    wpt1 = 0.0 + qd[4] * A[4, 1]
    wpt2 = wpsi2 + qd[4] * A[4, 2]
    ap0, ap1, ap2 = _cr(wpt0, wpt1, wpt2, A[3, 0], A[3, 1], A[3, 2])
    wb0 = wpt0 + qd[3] * A[3, 0]
    wb1 = wpt1 + qd[3] * A[3, 1]
    wb2 = wpt2 + qd[3] * A[3, 2]
    alb0 = qd[4] * at0 + qd[3] * ap0                 # angular acceleration at zero q̈
    alb1 = qd[4] * at1 + qd[3] * ap1
    alb2 = qd[4] * at2 + qd[3] * ap2
    X0, X1, X2 = qd[0], qd[1], qd[2]
    wJ = np.zeros((6, 10))
    for k in range(3):
        Rk = R[k]
        if k == 0:
            for i in range(3):
                wJ[i, i] = 1.0
                for j in (3, 4, 5):
                    wJ[3 + i, j] = A[j, i]
            a0, a1, a2 = _cr(wb0, wb1, wb2, X0, X1, X2)
            acc0, acc1, acc2 = -a0, -a1, -a2             # a_X - ω × v with a_X = 0 at zero q̈
            al0, al1, al2 = alb0, alb1, alb2
            lo = 0
        else:
            lo = 4 + 2 * k
            d0, d1, d2 = piv[k - 1, 0], piv[k - 1, 1], piv[k - 1, 2]
            wJ[:, :] = 0.0
            for i in range(3):
                wJ[i, i] = 1.0
            for j in (3, 4, 5):
                cj = _cr(A[j, 0], A[j, 1], A[j, 2], d0, d1, d2)
                for i in range(3):
                    wJ[i, j] = cj[i]
                    wJ[3 + i, j] = A[j, i]
            for j in (lo, lo + 1):
                for i in range(3):
                    wJ[3 + i, j] = A[j, i]
            qa = qd[lo]
            qb = qd[lo + 1]
            aa0, aa1, aa2 = _cr(wb0, wb1, wb2, A[lo, 0], A[lo, 1], A[lo, 2])
            wa0 = wb0 + qa * A[lo, 0]
            wa1 = wb1 + qa * A[lo, 1]
            wa2 = wb2 + qa * A[lo, 2]
            ab0, ab1, ab2 = _cr(wa0, wa1, wa2, A[lo + 1, 0], A[lo + 1, 1], A[lo + 1, 2])
            om0 = wa0 + qb * A[lo + 1, 0]
            om1 = wa1 + qb * A[lo + 1, 1]
            om2 = wa2 + qb * A[lo + 1, 2]
            al0 = alb0 + qa * aa0 + qb * ab0
            al1 = alb1 + qa * aa1 + qb * ab1
            al2 = alb2 + qa * aa2 + qb * ab2
            e0, e1, e2 = _cr(wb0, wb1, wb2, d0, d1, d2)
            v0, v1, v2 = X0 + e0, X1 + e1, X2 + e2
            f0, f1, f2 = _cr(alb0, alb1, alb2, d0, d1, d2)
            g0, g1, g2 = _cr(wb0, wb1, wb2, e0, e1, e2)
            o0, o1, o2 = _cr(om0, om1, om2, v0, v1, v2)
            acc0 = (f0 + g0) - o0
            acc1 = (f1 + g1) - o1
            acc2 = (f2 + g2) - o2
        nc = 6 if k == 0 else 8
        for i in range(3):
            for jj in range(nc):
                j = jj if jj < 6 else lo + jj - 6
                B[k, i, j] = Rk[0, i] * wJ[0, j] + Rk[1, i] * wJ[1, j] + Rk[2, i] * wJ[2, j]
                B[k, 3 + i, j] = Rk[0, i] * wJ[3, j] + Rk[1, i] * wJ[4, j] + Rk[2, i] * wJ[5, j]
            Bd[k, i] = Rk[0, i] * acc0 + Rk[1, i] * acc1 + Rk[2, i] * acc2
            Bd[k, 3 + i] = Rk[0, i] * al0 + Rk[1, i] * al1 + Rk[2, i] * al2
    return B, Bd


@njit(cache=True)
def mass_matrix_and_bias(q, qd, c, M6):
    """D(q) (10, 10) and the Coriolis/centrifugal vector C(q, q̇) q̇ (10,), analytic."""
    R, A, piv = frames(q, c)
    return mass_matrix_and_bias_in(q, qd, c, M6, R, A, piv, 0)


@njit(cache=True)
def mass_matrix_and_bias_in(q, qd, c, M6, R, A, piv, first):
    """``mass_matrix_and_bias`` with the frames of q given.  Sums run over the columns each body moves
    with (``_twists``), in the same order as over all ten, so they are the same numbers.  Bodies before
    ``first`` are left out: with ``first = 1`` (body clamped) the wing rows and columns, which the body
    never adds to, are still exact and the body's own rows are incomplete."""
    B, Bd = _twists(q, qd, c, R, A, piv)
    D = np.zeros((10, 10))
    h = np.zeros(10)
    MB = np.zeros((6, 10))
    M = np.zeros((6, 6))
    u = np.zeros(6)
    w6 = np.zeros(6)
    Pm = np.zeros(6)
    cols = np.empty(8, dtype=np.int64)
    for k in range(first, 3):
        if k == 0:
            M[:, :] = 0.0
            for i in range(3):
                M[i, i] = c[K_MT0 + i]
                M[3 + i, 3 + i] = c[K_IB0 + i]
            nc = 6
        else:
            M[:, :] = M6
            nc = 8
        for jj in range(8):
            cols[jj] = jj if jj < 6 else 2 * k + jj - 2
        Bk = B[k]
        for i in range(6):
            s = 0.0
            for jj in range(nc):
                j = cols[jj]
                s += Bk[i, j] * qd[j]
            u[i] = s
        for i in range(6):
            for jj in range(nc):
                j = cols[jj]
                s = 0.0
                for m in range(6):
                    s += M[i, m] * Bk[m, j]
                MB[i, j] = s
        for ii in range(nc):
            i = cols[ii]
            for jj in range(nc):
                j = cols[jj]
                s = 0.0
                for m in range(6):
                    s += Bk[m, i] * MB[m, j]
                D[i, j] += s
        # M Ḃq̇ + ad*: (Ω × P, Ω × L + V × P), (P, L) = M u
        for i in range(6):
            s = 0.0
            s2 = 0.0
            for m in range(6):
                s += M[i, m] * u[m]
                s2 += M[i, m] * Bd[k, m]
            Pm[i] = s
            w6[i] = s2
        t10, t11, t12 = _cr(u[3], u[4], u[5], Pm[0], Pm[1], Pm[2])
        a0, a1, a2 = _cr(u[3], u[4], u[5], Pm[3], Pm[4], Pm[5])
        b0, b1, b2 = _cr(u[0], u[1], u[2], Pm[0], Pm[1], Pm[2])
        w6[0] += t10
        w6[1] += t11
        w6[2] += t12
        w6[3] += a0 + b0
        w6[4] += a1 + b1
        w6[5] += a2 + b2
        for jj in range(nc):
            j = cols[jj]
            s = 0.0
            for m in range(6):
                s += Bk[m, j] * w6[m]
            h[j] += s
    D[6, 6] += c[K_JA]
    D[8, 8] += c[K_JA]
    return D, h


@njit(cache=True)
def gravity(q, c):
    """g(q) = dU/dq of weight and buoyancy (eqs. 13, 30), buoyancy at the centre of buoyancy."""
    R, A, piv = frames(q, c)
    return gravity_in(q, c, R, A, piv)


@njit(cache=True)
def gravity_in(q, c, R, A, piv):
    """``gravity`` with the frames of q given."""
    g = np.zeros(10)
    Rb = R[0]
    # body weight at the COM, buoyancy at cb = X + R_b (0, 0, buoyancy_height)
    net = c[K_G] * c[K_MB] - c[K_BUOY]
    g[2] += net + 2.0 * c[K_G] * c[K_MW]
    for j in (3, 4, 5):
        # z-row of a_j x r: a_x r_y - a_y r_x
        rbx, rby = Rb[0, 2] * c[K_BH], Rb[1, 2] * c[K_BH]
        g[j] -= c[K_BUOY] * (A[j, 0] * rby - A[j, 1] * rbx)
    for w in range(2):
        Rw = R[1 + w]
        lo = 6 + 2 * w
        # wing COM relative to the body COM and to its pivot
        rx = Rw[0, 1] * c[K_WCS] - Rw[0, 2] * c[K_WCC]
        ry = Rw[1, 1] * c[K_WCS] - Rw[1, 2] * c[K_WCC]
        wg = c[K_G] * c[K_MW]
        for j in (3, 4, 5):
            g[j] += wg * (A[j, 0] * (ry + piv[w, 1]) - A[j, 1] * (rx + piv[w, 0]))
        for j in (lo, lo + 1):
            g[j] += wg * (A[j, 0] * ry - A[j, 1] * rx)
    return g



@njit(cache=True)
def _cholesky(D, lo):
    """(ok, L): the lower Cholesky factor of D[lo:, lo:]; ok is False when D is not positive definite."""
    n = D.shape[0] - lo
    L = np.zeros((n, n))
    for i in range(n):
        for j in range(i + 1):
            s = D[lo + i, lo + j]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            if i == j:
                if not s > 0.0:
                    return False, L
                L[i, i] = np.sqrt(s)
            else:
                L[i, j] = s / L[j, j]
    return True, L


@njit(cache=True)
def _cholesky_solve(L, b, lo):
    """x with L Lᵀ x = b[lo:] (L from ``_cholesky``)."""
    n = L.shape[0]
    x = np.empty(n)
    for i in range(n):
        s = b[lo + i]
        for k in range(i):
            s -= L[i, k] * x[k]
        x[i] = s / L[i, i]
    for i in range(n - 1, -1, -1):
        s = x[i]
        for k in range(i + 1, n):
            s -= L[k, i] * x[k]
        x[i] = s / L[i, i]
    return x
