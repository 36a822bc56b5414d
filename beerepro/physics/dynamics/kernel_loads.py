"""Compiled kernels of the Text S5 model, part 2: the loads (eqs. 28-29, 32-48) and the right-hand side.

Import through ``kernels`` (which places numba's cache by a hash of every kernel source file).
"""
from __future__ import annotations

import numpy as np

from .._numba import njit
from .kernel_core import _cholesky, _cholesky_solve, _cross, frames, gravity_in, mass_matrix_and_bias_in
from .packing import (K_AL, K_AR, K_CD, K_CD0, K_CDM, K_CL0, K_CLAMP, K_DH, K_DR, K_DTR, K_F, K_FLUID, K_GAM, K_HSTOP,
                      K_KH, K_KSTOP, K_KT, K_KTR, K_PH, K_RHO, K_S0)


# ----------------------------------------------------------------------------- loads


@njit(cache=True)
def drive(t, c):
    """The actuators' drive signal and its time derivative: (cos ωt, -ω sin ωt), ω = 2π f.

    It is the model's only explicit dependence on time (``rhs_and_rate`` differentiates through it)."""
    w = 2 * np.pi * c[K_F]
    return np.cos(w * t), -w * np.sin(w * t)


# the driven (stroke) joints and the index of their actuator amplitude: joint_torques and the rate of
# rhs_and_rate both read them from here
DRIVEN = ((6, K_AR), (8, K_AL))


@njit(cache=True)
def joint_torques(t, q, qd, c, tau):
    """Add the flexure, transmission, actuator and hinge-stop torques (eqs. 43-48) to ``tau``."""
    drive_now = drive(t, c)[0]
    for j, k in DRIVEN:
        tau[j] += c[k] * drive_now - c[K_KTR] * q[j] - c[K_DTR] * qd[j]
    stop = c[K_HSTOP]
    for j in (7, 9):
        b = q[j]
        tau[j] += -c[K_KH] * b - c[K_DH] * qd[j]
        if b > stop:                                     # never true for stop = inf (the paper's model)
            tau[j] -= c[K_KSTOP] * (b - stop)
        elif b < -stop:
            tau[j] -= c[K_KSTOP] * (b + stop)


@njit(cache=True)
def force_coefficients(nv, cv, cl0, cd0, cdmax):
    """Eqs. 34-35 at a strip whose unit relative velocity v̂ has components ``nv`` along the wing normal and
    ``cv`` along the chord (so sin α = |nv| and cos α = |cv| for the angle of attack α in [0, 90°]).

    Returns (lift, C_D): C_D = (C_D0 + C_Dmax)/2 - (C_Dmax - C_D0)/2 cos 2α with cos 2α = (cv² - nv²) / (cv² + nv²),
    and ``lift`` such that C_L f̂_L = lift (n - nv v̂), with C_L = C_L0 sin 2α: |n - nv v̂| = |cv| and
    sin 2α = 2 |nv| |cv|, so lift = -2 C_L0 nv, the sign putting the lift on the side the wing deflects the
    flow away from.  No trigonometric function and no division by the speed or by |cv| (finite at α = 90°).
    Plain arithmetic, so numpy arrays work too.
    """
    lift = -2.0 * cl0 * nv
    cd = 0.5 * (cd0 + cdmax) - 0.5 * (cdmax - cd0) * ((cv * cv - nv * nv) / (cv * cv + nv * nv))
    return lift, cd


@njit(cache=True)
def cop_fraction(aoa, gamma):
    """Centre of pressure behind the leading edge as a fraction of the chord (eq. 41); numpy arrays work too."""
    return 0.25 + 0.25 / (1.0 + np.exp(gamma * (1.0 - 4.0 / np.pi * aoa)))


@njit(cache=True)
def wing_loads(q, qd, c, rs, chords, force, cop, aoa_out, speed_out, tau):
    """Blade-element loads (eqs. 32-41) of both wings: strip forces (2, N, 3) and centres of pressure
    (2, N, 3) in the world frame (relative to the body COM), angle of attack and |v_perp| (2, N),
    and the generalised force added to ``tau`` (eq. 40)."""
    R, A, piv = frames(q, c)
    wing_loads_in(q, qd, c, rs, chords, force, cop, aoa_out, speed_out, tau, R, A, piv, True)


@njit(cache=True)
def wing_loads_in(q, qd, c, rs, chords, force, cop, aoa_out, speed_out, tau, R, A, piv, store):
    """``wing_loads`` with the frames of q given; with ``store`` false only ``tau`` is written."""
    rho = c[K_RHO]
    cl0 = c[K_CL0]
    cd0 = c[K_CD0]
    cdmax = c[K_CDM]
    gam = c[K_GAM]
    dr = c[K_DR]
    n = rs.size
    wpt0 = qd[5] * A[5, 0] + qd[4] * A[4, 0] + qd[3] * A[3, 0]
    wpt1 = qd[5] * A[5, 1] + qd[4] * A[4, 1] + qd[3] * A[3, 1]
    wpt2 = qd[5] * A[5, 2] + qd[4] * A[4, 2] + qd[3] * A[3, 2]
    for w in range(2):
        Rw = R[1 + w]
        lo = 6 + 2 * w
        d0, d1, d2 = piv[w, 0], piv[w, 1], piv[w, 2]
        # pivot velocity and wing angular velocity
        vo0 = qd[0] + wpt1 * d2 - wpt2 * d1
        vo1 = qd[1] + wpt2 * d0 - wpt0 * d2
        vo2 = qd[2] + wpt0 * d1 - wpt1 * d0
        om0 = wpt0 + qd[lo] * A[lo, 0] + qd[lo + 1] * A[lo + 1, 0]
        om1 = wpt1 + qd[lo] * A[lo, 1] + qd[lo + 1] * A[lo + 1, 1]
        om2 = wpt2 + qd[lo] * A[lo, 2] + qd[lo + 1] * A[lo + 1, 2]
        s0, s1, s2 = Rw[0, 1], Rw[1, 1], Rw[2, 1]          # span
        n0, n1, n2 = Rw[0, 0], Rw[1, 0], Rw[2, 0]          # wing normal
        h0, h1, h2 = -Rw[0, 2], -Rw[1, 2], -Rw[2, 2]       # chord, leading to trailing edge
        # ω × s (the leading-edge velocity grows linearly along the span)
        ws0 = om1 * s2 - om2 * s1
        ws1 = om2 * s0 - om0 * s2
        ws2 = om0 * s1 - om1 * s0
        F0 = F1 = F2 = 0.0
        M0 = M1 = M2 = 0.0                                   # moment about the pivot
        for k in range(n):
            r = rs[k]
            ch = chords[k]
            v0 = vo0 + ws0 * r
            v1 = vo1 + ws1 * r
            v2 = vo2 + ws2 * r
            vs = v0 * s0 + v1 * s1 + v2 * s2
            p0 = v0 - vs * s0
            p1 = v1 - vs * s1
            p2 = v2 - vs * s2
            U = np.sqrt(p0 * p0 + p1 * p1 + p2 * p2)
            x0 = s0 * r
            x1 = s1 * r
            x2 = s2 * r
            if U == 0.0:
                f0 = f1 = f2 = 0.0
                aoa = 0.0
                rc = 0.0
            else:
                e0, e1, e2 = p0 / U, p1 / U, p2 / U
                nv = e0 * n0 + e1 * n1 + e2 * n2
                cv = e0 * h0 + e1 * h1 + e2 * h2
                aoa = np.arctan2(abs(nv), abs(cv))
                lift, cd = force_coefficients(nv, cv, cl0, cd0, cdmax)
                qdyn = 0.5 * rho * U * U * ch * dr
                f0 = qdyn * (lift * (n0 - nv * e0) - cd * e0)
                f1 = qdyn * (lift * (n1 - nv * e1) - cd * e1)
                f2 = qdyn * (lift * (n2 - nv * e2) - cd * e2)
                rc = cop_fraction(aoa, gam) * ch
            x0 += rc * h0
            x1 += rc * h1
            x2 += rc * h2
            F0 += f0
            F1 += f1
            F2 += f2
            M0 += x1 * f2 - x2 * f1
            M1 += x2 * f0 - x0 * f2
            M2 += x0 * f1 - x1 * f0
            if store:
                force[w, k, 0] = f0
                force[w, k, 1] = f1
                force[w, k, 2] = f2
                cop[w, k, 0] = x0 + d0
                cop[w, k, 1] = x1 + d1
                cop[w, k, 2] = x2 + d2
                aoa_out[w, k] = aoa
                speed_out[w, k] = U
        # eq. 40 summed over strips: translations get F; a rotation about a_j through o_j gets a_j . (M_o + (o - o_j) x F)
        tau[0] += F0
        tau[1] += F1
        tau[2] += F2
        Mb0 = M0 + d1 * F2 - d2 * F1
        Mb1 = M1 + d2 * F0 - d0 * F2
        Mb2 = M2 + d0 * F1 - d1 * F0
        for j in (3, 4, 5):
            tau[j] += A[j, 0] * Mb0 + A[j, 1] * Mb1 + A[j, 2] * Mb2
        for j in (lo, lo + 1):
            tau[j] += A[j, 0] * M0 + A[j, 1] * M1 + A[j, 2] * M2


@njit(cache=True)
def body_fluid(q, qd, c, tau, FG):
    """Body drag at the centre of pressure (eq. 28) and damping torque (eq. 29): added to ``tau``;
    the drag force and the torque (world) written to FG (2, 3)."""
    R, A, piv = frames(q, c)
    body_fluid_in(q, qd, c, tau, FG, R, A)


@njit(cache=True)
def body_fluid_in(q, qd, c, tau, FG, R, A):
    """``body_fluid`` with the frames of q given."""
    Rb = R[0]
    wb = qd[5] * A[5] + qd[4] * A[4] + qd[3] * A[3]
    rp = Rb[:, 2] * c[K_PH]
    v = qd[:3] + _cross(wb, rp)
    area_speed = 0.0
    for i in range(3):
        vbi = Rb[0, i] * v[0] + Rb[1, i] * v[1] + Rb[2, i] * v[2]
        area_speed += abs(vbi) * c[K_S0 + i]
    F = -0.5 * c[K_RHO] * c[K_CD] * area_speed * v
    G = -c[K_KT] * np.sqrt(wb[0] ** 2 + wb[1] ** 2 + wb[2] ** 2) * wb
    M = _cross(rp, F) + G
    for i in range(3):
        tau[i] += F[i]
        FG[0, i] = F[i]
        FG[1, i] = G[i]
    for j in (3, 4, 5):
        tau[j] += A[j, 0] * M[0] + A[j, 1] * M[1] + A[j, 2] * M[2]


@njit(cache=True)
def generalized_forces(t, q, qd, c, rs, chords):
    """τ of eq. 10: joints and, in a fluid, the wings' and the body's fluid loads."""
    tau = np.zeros(10)
    joint_torques(t, q, qd, c, tau)
    if c[K_FLUID] > 0:
        n = rs.size
        wing_loads(q, qd, c, rs, chords, np.empty((2, n, 3)), np.empty((2, n, 3)), np.empty((2, n)),
                   np.empty((2, n)), tau)
        body_fluid(q, qd, c, tau, np.empty((2, 3)))
    return tau



@njit(cache=True)
def rhs(t, y, c, rs, chords, M6):
    """d/dt [q, q̇] for one state: q̈ = D⁻¹ (τ - C q̇ - g) (eq. 10).

    The same functions as ``generalized_forces``, ``mass_matrix_and_bias`` and ``gravity``, with the
    frames of q computed once and the strip tables (which only the reports read) not stored."""
    return rhs_and_rate(t, y, c, rs, chords, M6, False)[0]


@njit(cache=True)
def rhs_and_rate(t, y, c, rs, chords, M6, rate):
    """(``rhs``, its partial derivative in t at fixed state); with ``rate`` false the second is zeros.

    Time enters only through the drive (``drive``), so ∂f/∂t = (0, D⁻¹ ∂τ/∂t) with ∂τ/∂t on the two
    stroke joints: one more solve with the factor of D already made for q̈."""
    q = y[:10]
    qd = y[10:]
    clamped = c[K_CLAMP] > 0      # only the wing rows are solved: the body's terms are skipped
    R, A, piv = frames(q, c)
    D, h = mass_matrix_and_bias_in(q, qd, c, M6, R, A, piv, 1 if clamped else 0)
    tau = np.zeros(10)
    joint_torques(t, q, qd, c, tau)
    if c[K_FLUID] > 0:
        FG = np.empty((2, 3))
        none3 = np.empty((2, 0, 3))
        none2 = np.empty((2, 0))
        wing_loads_in(q, qd, c, rs, chords, none3, none3, none2, none2, tau, R, A, piv, False)
        if not clamped:
            body_fluid_in(q, qd, c, tau, FG, R, A)
    g = gravity_in(q, c, R, A, piv)
    r = np.empty(10)
    for i in range(10):
        r[i] = tau[i] - h[i] - g[i]
    out = np.zeros(20)
    out_t = np.zeros(20)
    out[:10] = qd
    lo = 6 if clamped else 0
    ok, L = _cholesky(D, lo)
    if not ok:
        out[10 + lo:] = np.nan
        out_t[10 + lo:] = np.nan
        return out, out_t
    out[10 + lo:] = _cholesky_solve(L, r, lo)
    if rate:
        rate_t = drive(t, c)[1]
        tau_t = np.zeros(10)
        for j, k in DRIVEN:
            tau_t[j] = c[k] * rate_t
        out_t[10 + lo:] = _cholesky_solve(L, tau_t, lo)
    return out, out_t


@njit(cache=True)
def loads_along(T, Q, QD, c, rs, chords):
    """Total wing force (n, 3) and its torque about the body COM (n, 3) at every sample (world frame)."""
    m = T.size
    n = rs.size
    F = np.zeros((m, 3))
    G = np.zeros((m, 3))
    force = np.empty((2, n, 3))
    cop = np.empty((2, n, 3))
    a = np.empty((2, n))
    u = np.empty((2, n))
    tau = np.zeros(10)
    for i in range(m):
        wing_loads(Q[i], QD[i], c, rs, chords, force, cop, a, u, tau)
        for w in range(2):
            for k in range(n):
                for d in range(3):
                    F[i, d] += force[w, k, d]
                G[i, 0] += cop[w, k, 1] * force[w, k, 2] - cop[w, k, 2] * force[w, k, 1]
                G[i, 1] += cop[w, k, 2] * force[w, k, 0] - cop[w, k, 0] * force[w, k, 2]
                G[i, 2] += cop[w, k, 0] * force[w, k, 1] - cop[w, k, 1] * force[w, k, 0]
    return F, G


