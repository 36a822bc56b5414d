"""numba-compiled right-hand side of the 10-DOF model: the same equations as the numpy route.

The numpy modules (kinematics, inertia, blade_element, forces) are the reference; this module
re-expresses one state's right-hand side in compiled scalar code (loops over 3 bodies, 10
coordinates and the N strips of each wing).  The derivatives behind C q̇ are taken by the complex
step exactly as in ``inertia.mass_matrix_and_coriolis``; every kernel is generic over real and
complex states.  ``tests/physics/dynamics/test_kernels.py`` requires the two routes to agree.
numba is optional: ``available()`` says whether it can be used.
"""
from __future__ import annotations

import numpy as np

from .._numba import available, njit  # noqa: F401  (available: for this module's users)
from .params import RobotParams

# indices into the constant vector
(K_PY, K_PZ, K_WCS, K_WCC, K_MB, K_MW, K_IB0, K_IB1, K_IB2, K_IW0, K_IW1, K_IW2, K_MT0, K_MT1, K_MT2, K_JA, K_G,
 K_BUOY, K_BH, K_PH, K_S0, K_S1, K_S2, K_RHO, K_CD, K_KT, K_CL0, K_CD0, K_CDM, K_GAM, K_KH, K_DH, K_KTR, K_DTR,
 K_AR, K_AL, K_F, K_ADD, K_CLAMP, K_FLUID, K_DR) = range(41)
NK = 41
_H = 1e-30


def pack(P: RobotParams, fluid: bool = True, clamp_body: bool = False):
    """(constants, strip radii, strip chords, 6x6 wing added mass) for the kernels."""
    from .blade_element import strips
    from .forces import actuator_amplitudes
    from .inertia import body_mass_tensor, wing_added_mass_6x6

    st = strips(P)
    c = np.zeros(NK)
    c[K_PY], c[K_PZ] = P.pivot_offset, P.pivot_height
    c[K_WCS], c[K_WCC] = P.wing_cm_span, P.wing_cm_chord
    c[K_MB], c[K_MW] = P.body_mass, P.wing_mass
    c[K_IB0:K_IB2 + 1] = P.body_inertia
    c[K_IW0:K_IW2 + 1] = P.wing_cm_inertia()
    c[K_MT0:K_MT2 + 1] = np.diag(body_mass_tensor(P))
    c[K_JA], c[K_G] = P.actuator_inertia, P.gravity
    c[K_BUOY] = P.fluid_density * P.gravity * P.displaced_volume
    c[K_BH], c[K_PH] = P.buoyancy_height, P.pressure_height
    c[K_S0:K_S2 + 1] = P.body_areas
    c[K_RHO], c[K_CD] = P.fluid_density, P.body_drag_coefficient
    c[K_KT] = 0.5 * P.torque_coefficient * P.fluid_density * P.moment_arm * P.wetted_area ** 2
    c[K_CL0], c[K_CD0], c[K_CDM], c[K_GAM] = (P.lift_coefficient, P.drag_coefficient_min,
                                              P.drag_coefficient_max, P.cop_gamma)
    c[K_KH], c[K_DH], c[K_KTR], c[K_DTR] = (P.hinge_stiffness, P.hinge_damping, P.transmission_stiffness,
                                            P.transmission_damping)
    c[K_AR], c[K_AL] = actuator_amplitudes(P)
    c[K_F] = P.frequency
    c[K_ADD] = 1.0 if (P.wing_added_mass > 0 and P.fluid_density > 0) else 0.0
    c[K_CLAMP] = 1.0 if clamp_body else 0.0
    c[K_FLUID] = 1.0 if (fluid and P.fluid_density > 0) else 0.0
    c[K_DR] = st.dr
    M6 = np.array(wing_added_mass_6x6(P)) if c[K_ADD] else np.zeros((6, 6))
    return c, np.ascontiguousarray(st.r), np.ascontiguousarray(st.chord), M6


@njit(cache=True)
def _rot(a, axis, dt):
    R = np.zeros((3, 3), dtype=dt)
    c = np.cos(a)
    s = np.sin(a)
    if axis == 0:
        R[0, 0] = 1.0
        R[1, 1] = c
        R[2, 2] = c
        R[1, 2] = -s
        R[2, 1] = s
    elif axis == 1:
        R[1, 1] = 1.0
        R[0, 0] = c
        R[2, 2] = c
        R[2, 0] = -s
        R[0, 2] = s
    else:
        R[2, 2] = 1.0
        R[0, 0] = c
        R[1, 1] = c
        R[0, 1] = -s
        R[1, 0] = s
    return R


@njit(cache=True)
def _frames(q, c):
    """Rb, Rr, Rl, A (10,3), O (10,3), pivots o_r, o_l for one state."""
    dt = q.dtype
    Rpsi = _rot(q[5], 2, dt)
    Rpt = Rpsi @ _rot(q[4], 1, dt)
    Rb = Rpt @ _rot(q[3], 0, dt)
    RF = np.zeros((3, 3), dtype=dt)
    RF[0, 0] = -1.0
    RF[1, 1] = -1.0
    RF[2, 2] = 1.0
    Rbr = Rb @ _rot(q[6], 2, dt)
    RbF = Rb @ RF
    Rbl = RbF @ _rot(q[8], 2, dt)
    Rr = Rbr @ _rot(q[7], 1, dt)
    Rl = Rbl @ _rot(q[9], 1, dt)
    o_r = np.zeros(3, dtype=dt)
    o_l = np.zeros(3, dtype=dt)
    for i in range(3):
        o_r[i] = q[i] + Rb[i, 1] * c[K_PY] + Rb[i, 2] * c[K_PZ]
        o_l[i] = q[i] - Rb[i, 1] * c[K_PY] + Rb[i, 2] * c[K_PZ]
    A = np.zeros((10, 3), dtype=dt)
    O = np.zeros((10, 3), dtype=dt)
    for i in range(3):
        A[3, i] = Rpt[i, 0]
        A[4, i] = Rpsi[i, 1]
        A[6, i] = Rb[i, 2]
        A[7, i] = Rbr[i, 1]
        A[8, i] = RbF[i, 2]
        A[9, i] = Rbl[i, 1]
        for j in (3, 4, 5):
            O[j, i] = q[i]
        O[6, i] = o_r[i]
        O[7, i] = o_r[i]
        O[8, i] = o_l[i]
        O[9, i] = o_l[i]
    A[5, 2] = 1.0
    return Rb, Rr, Rl, A, O, o_r, o_l


@njit(cache=True)
def _point_jac(x, A, O, lo, hi):
    """3x10 velocity Jacobian of point x moved by the body coordinates and wing coordinates lo..hi-1."""
    J = np.zeros((3, 10), dtype=x.dtype)
    for i in range(3):
        J[i, i] = 1.0
    for j in range(3, 10):
        if j >= 6 and (j < lo or j >= hi):
            continue
        r0 = x[0] - O[j, 0]
        r1 = x[1] - O[j, 1]
        r2 = x[2] - O[j, 2]
        J[0, j] = A[j, 1] * r2 - A[j, 2] * r1
        J[1, j] = A[j, 2] * r0 - A[j, 0] * r2
        J[2, j] = A[j, 0] * r1 - A[j, 1] * r0
    return J


@njit(cache=True)
def _ang_jac(A, lo, hi, dt):
    J = np.zeros((3, 10), dtype=dt)
    for j in range(3, 10):
        if j >= 6 and (j < lo or j >= hi):
            continue
        for i in range(3):
            J[i, j] = A[j, i]
    return J


@njit(cache=True)
def mass_matrix(q, c, M6):
    """D(q) (eq. 11 with eq. 31 added mass, actuator inertia and optional wing added mass)."""
    dt = q.dtype
    Rb, Rr, Rl, A, O, o_r, o_l = _frames(q, c)
    D = np.zeros((10, 10), dtype=dt)
    # body
    X = q[:3].copy()
    Jv = _point_jac(X, A, O, 10, 10)
    Jw = _ang_jac(A, 10, 10, dt)
    Mb = np.zeros((3, 3), dtype=dt)
    Ib = np.zeros((3, 3), dtype=dt)
    for i in range(3):
        Mb[i, i] = c[K_MT0 + i]
        Ib[i, i] = c[K_IB0 + i]
    Mw = Rb @ Mb @ Rb.T
    Iw = Rb @ Ib @ Rb.T
    D += Jv.T @ Mw @ Jv + Jw.T @ Iw @ Jw
    Icm = np.zeros((3, 3), dtype=dt)
    for i in range(3):
        Icm[i, i] = c[K_IW0 + i]
    for w in range(2):
        R = Rr if w == 0 else Rl
        o = o_r if w == 0 else o_l
        lo = 6 + 2 * w
        x = np.zeros(3, dtype=dt)
        for i in range(3):
            x[i] = o[i] + R[i, 1] * c[K_WCS] - R[i, 2] * c[K_WCC]
        Jv = _point_jac(x, A, O, lo, lo + 2)
        Jw = _ang_jac(A, lo, lo + 2, dt)
        D += c[K_MW] * (Jv.T @ Jv) + Jw.T @ (R @ Icm @ R.T) @ Jw
        if c[K_ADD] > 0:
            Jo = _point_jac(o, A, O, lo, lo + 2)
            J6 = np.zeros((6, 10), dtype=dt)
            J6[:3] = R.T @ Jo
            J6[3:] = R.T @ Jw
            D += J6.T @ M6.astype(dt) @ J6
    D[6, 6] += c[K_JA]
    D[8, 8] += c[K_JA]
    return D


@njit(cache=True)
def kinetic_twice(q, qd, c, M6):
    """qd^T D(q) qd from velocities only (generic over complex q)."""
    dt = q.dtype
    Rb, Rr, Rl, A, O, o_r, o_l = _frames(q, c)
    X = q[:3].copy()
    out = 0.0 * q[0]
    for k in range(3):
        lo = 10 if k == 0 else 6 + 2 * (k - 1)
        hi = 10 if k == 0 else lo + 2
        R = Rb if k == 0 else (Rr if k == 1 else Rl)
        o = X if k == 0 else (o_r if k == 1 else o_l)
        if k == 0:
            x = X
        else:
            x = np.zeros(3, dtype=dt)
            for i in range(3):
                x[i] = o[i] + R[i, 1] * c[K_WCS] - R[i, 2] * c[K_WCC]
        Jv = _point_jac(x, A, O, lo, hi)
        Jw = _ang_jac(A, lo, hi, dt)
        v = Jv @ qd.astype(dt)
        w = Jw @ qd.astype(dt)
        wb = R.T @ w
        if k == 0:
            vb = R.T @ v
            for i in range(3):
                out += c[K_MT0 + i] * vb[i] * vb[i] + c[K_IB0 + i] * wb[i] * wb[i]
        else:
            for i in range(3):
                out += c[K_MW] * v[i] * v[i] + c[K_IW0 + i] * wb[i] * wb[i]
            if c[K_ADD] > 0:
                Jo = _point_jac(o, A, O, lo, hi)
                V = np.zeros(6, dtype=dt)
                V[:3] = R.T @ (Jo @ qd.astype(dt))
                V[3:] = wb
                out += V @ (M6.astype(dt) @ V)
    return out + c[K_JA] * (qd[6] * qd[6] + qd[8] * qd[8])


@njit(cache=True)
def _gravity(q, c):
    Rb, Rr, Rl, A, O, o_r, o_l = _frames(q, c)
    X = q[:3].copy()
    g = np.zeros(10)
    J = _point_jac(X, A, O, 10, 10)
    g += c[K_G] * c[K_MB] * J[2]
    cb = X + Rb[:, 2] * c[K_BH]
    J = _point_jac(cb, A, O, 10, 10)
    g -= c[K_BUOY] * J[2]
    for w in range(2):
        R = Rr if w == 0 else Rl
        o = o_r if w == 0 else o_l
        x = o + R[:, 1] * c[K_WCS] - R[:, 2] * c[K_WCC]
        J = _point_jac(x, A, O, 6 + 2 * w, 8 + 2 * w)
        g += c[K_G] * c[K_MW] * J[2]
    return g


@njit(cache=True)
def _fluid_tau(q, qd, c, rs, chords):
    Rb, Rr, Rl, A, O, o_r, o_l = _frames(q, c)
    tau = np.zeros(10)
    rho = c[K_RHO]
    n = rs.size
    for w in range(2):
        R = Rr if w == 0 else Rl
        o = o_r if w == 0 else o_l
        lo = 6 + 2 * w
        s_hat = R[:, 1].copy()
        nrm = R[:, 0].copy()
        c_hat = -R[:, 2]
        # v(x) = Xdot + w x x - b with w = sum_j qd_j a_j and b = sum_j qd_j a_j x o_j over the wing's coordinates
        wv = np.zeros(3)
        b = np.zeros(3)
        for j in range(3, 10):
            if j >= 6 and (j < lo or j >= lo + 2):
                continue
            a = A[j] * qd[j]
            wv += a
            b += np.cross(a, O[j])
        Ftot = np.zeros(3)
        Mtot = np.zeros(3)
        for k in range(n):
            x = o + s_hat * rs[k]
            v = qd[:3] + np.cross(wv, x) - b
            vs = v @ s_hat
            vp = v - vs * s_hat
            U = np.sqrt(vp @ vp)
            if U == 0.0:
                continue
            vh = vp / U
            nv = vh @ nrm
            cv = vh @ c_hat
            aoa = np.arctan2(abs(nv), abs(cv))
            cd = 0.5 * (c[K_CD0] + c[K_CDM]) - 0.5 * (c[K_CDM] - c[K_CD0]) * np.cos(2 * aoa)
            qdyn = 0.5 * rho * U * U * chords[k] * c[K_DR]
            f = qdyn * (-2.0 * c[K_CL0] * nv * (nrm - nv * vh) - cd * vh)
            rcop = 0.25 + 0.25 / (1.0 + np.exp(c[K_GAM] * (1.0 - 4.0 / np.pi * aoa)))
            xc = x + (rcop * chords[k]) * c_hat
            Ftot += f
            Mtot += np.cross(xc, f)
        # eq. 40 summed over strips: translations get F, rotation j gets a_j . (M - o_j x F)
        for i in range(3):
            tau[i] += Ftot[i]
        for j in range(3, 10):
            if j >= 6 and (j < lo or j >= lo + 2):
                continue
            tau[j] += A[j] @ (Mtot - np.cross(O[j], Ftot))
    # body drag at the centre of pressure and damping torque
    xp = q[:3] + Rb[:, 2] * c[K_PH]
    J = _point_jac(xp, A, O, 10, 10)
    v = J @ qd
    vb = Rb.T @ v
    area_speed = abs(vb[0]) * c[K_S0] + abs(vb[1]) * c[K_S1] + abs(vb[2]) * c[K_S2]
    F = -0.5 * rho * c[K_CD] * area_speed * v
    Jw = _ang_jac(A, 10, 10, np.float64)
    om = Jw @ qd
    G = -c[K_KT] * np.sqrt(om @ om) * om
    tau += J.T @ F + Jw.T @ G
    return tau


@njit(cache=True)
def rhs(t, y, c, rs, chords, M6):
    """d/dt [q, qdot] for one real state."""
    q = y[:10].copy()
    qd = y[10:].copy()
    # D, Ddot (one complex step along qd) and the kinetic-energy gradient (complex steps)
    qc = q.astype(np.complex128)
    D = mass_matrix(q, c, M6)
    Dd = mass_matrix(qc + 1j * _H * qd, c, M6)
    Ddot = np.zeros((10, 10))
    for i in range(10):
        for j in range(10):
            Ddot[i, j] = Dd[i, j].imag / _H
    grad = np.zeros(10)
    for k in range(3, 10):
        qk = qc.copy()
        qk[k] += 1j * _H
        grad[k] = kinetic_twice(qk, qd, c, M6).imag / _H
    h = Ddot @ qd - 0.5 * grad
    tau = np.zeros(10)
    drive = np.cos(2 * np.pi * c[K_F] * t)
    tau[6] = c[K_AR] * drive - c[K_KTR] * q[6] - c[K_DTR] * qd[6]
    tau[8] = c[K_AL] * drive - c[K_KTR] * q[8] - c[K_DTR] * qd[8]
    tau[7] = -c[K_KH] * q[7] - c[K_DH] * qd[7]
    tau[9] = -c[K_KH] * q[9] - c[K_DH] * qd[9]
    if c[K_FLUID] > 0:
        tau += _fluid_tau(q, qd, c, rs, chords)
    rhs_vec = tau - h - _gravity(q, c)
    out = np.zeros(20)
    out[:10] = qd
    if c[K_CLAMP] > 0:
        out[16:] = np.linalg.solve(D[6:, 6:], rhs_vec[6:])
    else:
        out[10:] = np.linalg.solve(D, rhs_vec)
    return out
