"""Inertia matrix D(q), its derivatives, the Christoffel matrix C and the gravity vector (eqs. 10-13, 30-31).

D(q) = sum over body, right and left wing of J_v^T M_w J_v + J_w^T R I R^T J_w (eq. 11), where M_w is the
world-frame mass tensor: m 1 for a wing, and R_b (m 1 + M_add) R_b^T for the body, with the added
mass M_add = rho l diag(S_x, S_y, S_z) of eq. 31 taken along the body axes (eq. 11 rotates M by R_i,
so the tensor is read as body-fixed).  The actuator's reflected inertia adds to the two stroke
diagonal entries.

dD/dq is taken by the complex step (D is analytic in q; Im D(q + i h e_k) / h is exact to rounding
for h = 1e-30), all seven angle derivatives in one batched evaluation.  From it the Christoffel
matrix (eq. 12, with its first term corrected):
    C_kj = sum_i 1/2 (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k) qdot_i .
The printed eq. 12 differentiates D_kj by q_j instead of q_i; that C does not make Ddot - 2C skew
(tests/physics/dynamics/test_inertia.py shows it).
"""
from __future__ import annotations

import numpy as np

from .geometry import body_mass_tensor, wing_added_mass_6x6, wing_com_local  # noqa: F401
from .kinematics import IAL, IAR, IBL, IBR, MASK_BODY, MASK_LEFT, MASK_RIGHT, NQ, Frames, cross
from .params import RobotParams

ANGLES = np.arange(3, 10)
_MASKS = (MASK_BODY, MASK_RIGHT, MASK_LEFT)
_H = 1e-30


def mass_matrix(q, P: RobotParams, fr: Frames | None = None):
    """D(q) for a batch of states (B, 10) -> (B, 10, 10); complex input allowed."""
    q = np.atleast_2d(q)
    fr = fr if fr is not None else Frames(q, P)
    wc = wing_com_local(P)
    RbT = np.swapaxes(fr.Rb, -1, -2)
    x = np.stack([fr.X, fr.o_r + fr.Rr @ wc, fr.o_l + fr.Rl @ wc], axis=1)        # (B, 3 bodies, 3)
    Jv = np.stack([fr.point_jacobian(x[:, k:k + 1], m)[:, 0] for k, m in enumerate(_MASKS)], axis=1)
    Jw = np.stack([fr.angular_jacobian(m) for m in _MASKS], axis=1)              # (B, 3, 3, 10)
    Rs = np.stack([fr.Rb, fr.Rr, fr.Rl], axis=1)                                 # (B, 3, 3, 3)
    Mw = np.empty(Rs.shape, dtype=Rs.dtype)
    Mw[:, 0] = fr.Rb @ body_mass_tensor(P) @ RbT
    Mw[:, 1:] = P.wing_mass * np.eye(3)
    Ib = np.stack([np.diag(P.body_inertia), np.diag(P.wing_cm_inertia()), np.diag(P.wing_cm_inertia())])
    Iw = Rs @ Ib @ np.swapaxes(Rs, -1, -2)
    D = (np.swapaxes(Jv, -1, -2) @ Mw @ Jv + np.swapaxes(Jw, -1, -2) @ Iw @ Jw).sum(axis=1)
    D[:, IAR, IAR] += P.actuator_inertia
    D[:, IAL, IAL] += P.actuator_inertia
    if P.wing_added_mass > 0 and P.fluid_density > 0:
        D += wing_added_mass_matrix(fr, P)
    return D


def wing_added_mass_matrix(fr: Frames, P: RobotParams, M6: np.ndarray | None = None):
    """D contribution of both wings' added mass (B, 10, 10); see wing_added_mass_6x6."""
    M6 = wing_added_mass_6x6(P) if M6 is None else M6
    D = 0.0
    for R, o, mask in ((fr.Rr, fr.o_r, MASK_RIGHT), (fr.Rl, fr.o_l, MASK_LEFT)):
        Jv = fr.point_jacobian(o[:, None, :], mask)[:, 0]          # (B, 3, 10) pivot velocity
        Jw = fr.angular_jacobian(mask)                             # (B, 3, 10)
        RT = np.swapaxes(R, -1, -2)
        J6 = np.concatenate([RT @ Jv, RT @ Jw], axis=1)            # (B, 6, 10) in wing axes
        D = D + np.swapaxes(J6, -1, -2) @ M6 @ J6
    return D


def mass_matrix_and_derivatives(q, P: RobotParams):
    """D(q) (10, 10) and dD[k] = dD/dq_k (10, 10, 10) at one real state, by the complex step."""
    q = np.asarray(q, float).reshape(NQ)
    batch = np.empty((1 + ANGLES.size, NQ), complex)
    batch[:] = q
    batch[1 + np.arange(ANGLES.size), ANGLES] += 1j * _H
    Dall = mass_matrix(batch, P)
    D = Dall[0].real
    dD = np.zeros((NQ, NQ, NQ))
    dD[ANGLES] = Dall[1:].imag / _H
    return D, dD


def kinetic_twice(fr: Frames, qd, P: RobotParams):
    """qdot^T D(q) qdot for every state of ``fr`` (B,), from velocities only (no 10x10 matrices)."""
    wc = wing_com_local(P)
    A, O = fr.A, fr.O
    Xd = qd[0:3]
    out = 0.0
    bodies = ((fr.Rb, fr.X, MASK_BODY, None), (fr.Rr, fr.o_r, MASK_RIGHT, wc), (fr.Rl, fr.o_l, MASK_LEFT, wc))
    for k, (R, o, mask, local) in enumerate(bodies):
        wq = (mask * qd)[None, :, None] * A                       # (B, 10, 3)
        w = wq.sum(axis=1)                                        # angular velocity (B, 3)
        b = cross(wq, O).sum(axis=1)
        x = fr.X if local is None else o + np.einsum("bij,j->bi", R, local)
        v = Xd + cross(w, x) - b                                  # COM velocity
        vb = np.einsum("bji,bj->bi", R, v)                        # in body/wing axes
        wb = np.einsum("bji,bj->bi", R, w)
        if k == 0:
            out = out + np.einsum("bi,ij,bj->b", vb, body_mass_tensor(P), vb) + wb ** 2 @ np.asarray(P.body_inertia)
        else:
            out = out + P.wing_mass * np.einsum("bi,bi->b", v, v) + wb ** 2 @ P.wing_cm_inertia()
            if P.wing_added_mass > 0 and P.fluid_density > 0:
                vo = np.einsum("bji,bj->bi", R, Xd + cross(w, o) - b)   # pivot velocity, wing axes
                V = np.concatenate([vo, wb], axis=1)
                out = out + np.einsum("bi,ij,bj->b", V, wing_added_mass_6x6(P), V)
    return out + P.actuator_inertia * (qd[IAR] ** 2 + qd[IAL] ** 2)


def mass_matrix_and_coriolis(q, qd, P: RobotParams):
    """D(q) and the Coriolis/centrifugal vector C(q, qdot) qdot at one state, fast route.

    C qdot = Ddot qdot - 1/2 grad_q (qdot^T D qdot): Ddot by one complex step of D along qdot, the
    gradient by complex steps of the kinetic energy computed from velocities alone.
    """
    q = np.asarray(q, float).reshape(NQ)
    qd = np.asarray(qd, float).reshape(NQ)
    batch = np.empty((2 + ANGLES.size, NQ), complex)
    batch[:] = q
    batch[1] += 1j * _H * qd
    batch[2 + np.arange(ANGLES.size), ANGLES] += 1j * _H
    fr = Frames(batch, P)
    Dd = mass_matrix(batch[:2], P, fr.take(slice(0, 2)))
    D, Ddot = Dd[0].real, Dd[1].imag / _H
    grad = np.zeros(NQ)
    grad[ANGLES] = kinetic_twice(fr.take(slice(2, None)), qd, P).imag / _H
    return D, Ddot @ qd - 0.5 * grad


def christoffel_matrix(dD, qd):
    """C(q, qdot) from dD/dq (eq. 12 with the corrected first term)."""
    # G[i, k, j] = 1/2 (dD[i]_kj + dD[j]_ki - dD[k]_ij)
    G = 0.5 * (dD + np.transpose(dD, (2, 1, 0)) - np.transpose(dD, (1, 0, 2)))
    return np.einsum("ikj,i->kj", G, qd)


def christoffel_matrix_as_printed(dD, qd):
    """C as eq. 12 prints it (dD_kj/dq_j in the first term) — kept only to show the misprint."""
    n = dD.shape[0]
    C = np.zeros((n, n))
    for k in range(n):
        for j in range(n):
            C[k, j] = sum(0.5 * (dD[j][k, j] + dD[j][k, i] - dD[k][i, j]) * qd[i] for i in range(n))
    return C


def coriolis_vector(dD, qd):
    """C(q, qdot) qdot = (sum_i qdot_i dD_i) qdot - 1/2 [qdot^T dD_k qdot]_k."""
    Ddot = np.einsum("i,ikj->kj", qd, dD)
    return Ddot @ qd - 0.5 * np.einsum("i,kij,j->k", qd, dD, qd)


def gravity_vector(q, P: RobotParams, fr: Frames | None = None):
    """g(q) = dP/dq for weight and buoyancy (eqs. 13, 30); buoyancy acts at the centre of buoyancy.

    Only the vertical row of each point's Jacobian is needed: g_j = sum_n w_n (dz_n / dq_j).
    """
    q = np.atleast_2d(np.asarray(q, float))
    fr = fr or Frames(q, P)
    wc = wing_com_local(P)
    cb = fr.X + fr.Rb @ np.array([0.0, 0.0, P.buoyancy_height])
    pts = np.stack([fr.X, fr.o_r + fr.Rr @ wc, fr.o_l + fr.Rl @ wc, cb], axis=1)   # (B, 4, 3)
    w = P.gravity * np.array([P.body_mass, P.wing_mass, P.wing_mass, -P.fluid_density * P.displaced_volume])
    masks = np.stack([MASK_BODY, MASK_RIGHT, MASK_LEFT, MASK_BODY])                  # (4, 10)
    rel = pts[:, :, None, :] - fr.O[:, None, :, :]                                  # (B, 4, 10, 3)
    a = fr.A[:, None]
    dz = (a[..., 0] * rel[..., 1] - a[..., 1] * rel[..., 0]) * masks
    dz[..., 2] = 1.0
    return np.einsum("n,bnj->bj", w, dz)
