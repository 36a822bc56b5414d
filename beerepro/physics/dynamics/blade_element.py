"""Quasi-steady blade-element forces on both wings, all strips at once (Text S5.3.2, eqs. 32-41).

For strip i of a wing (span station r_i, chord c_i, width dr):
  v_le   velocity of its leading-edge point, J_v qdot (eq. 32), body motion included;
  v_perp its part normal to the span; U = |v_perp|, v_hat = v_perp / U;
  AoA    angle between chord line and v_perp, in [0, 90 deg] (eq. 33, read as the unsigned angle:
         the printed arccos(c_hat . v_hat) exceeds 90 deg whenever the trailing edge trails);
  C_L = C_L0 sin 2AoA, C_D = (C_D0 + C_Dmax)/2 - (C_Dmax - C_D0)/2 cos 2AoA (eqs. 34-35);
  drag along -v_hat (eq. 37); lift normal to v_hat in the plane normal to the span, on the side the
         wing deflects the flow away from (for a fixed body this is the stroke-plane normal of eq. 36);
  force  1/2 rho U^2 c_i dr (C_L f_L + C_D f_D) (eqs. 38-39), applied at the centre of pressure
         r_cop(AoA) c_i behind the leading edge (eq. 41), and projected on q with that point's
         Jacobian (eq. 40).
At U = 0 a strip carries no force; no division by the speed is ever made (v_hat is taken as 0).
The lift vector is written without normalising its direction: C_L f_L = -2 C_L0 (n.v_hat)(n - (n.v_hat) v_hat),
which equals C_L0 sin 2AoA times the unit lift direction and stays finite at AoA = 90 deg.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from functools import lru_cache

from .kinematics import MASK_LEFT, MASK_RIGHT, Frames, cross
from .params import RobotParams


@dataclass(frozen=True)
class Strips:
    r: np.ndarray       # span stations from the pivot (N,), m
    chord: np.ndarray   # local chord (N,), m
    dr: float           # strip width, m


@lru_cache(maxsize=64)
def strips(P: RobotParams) -> Strips:
    """N equal strips along the membrane, chord from the planform at each strip's midpoint."""
    n = P.strips
    rh = (np.arange(n) + 0.5) / n
    return Strips(P.root_offset + rh * P.wing_length, P.mean_chord * P.planform.chord_at(rh), P.wing_length / n)


def cop_fraction(aoa, gamma):
    """Centre of pressure behind the leading edge, as a fraction of the chord (eq. 41)."""
    return 0.25 + 0.25 / (1.0 + np.exp(gamma * (1.0 - 4.0 / np.pi * aoa)))


def coefficients(aoa, P: RobotParams):
    """(C_L, C_D) at angles of attack ``aoa`` (eqs. 34-35)."""
    cl = P.lift_coefficient * np.sin(2 * aoa)
    cd = 0.5 * (P.drag_coefficient_min + P.drag_coefficient_max) - \
        0.5 * (P.drag_coefficient_max - P.drag_coefficient_min) * np.cos(2 * aoa)
    return cl, cd


@dataclass
class WingLoads:
    force: np.ndarray     # (2, N, 3) strip forces, world frame, N (right, left)
    cop: np.ndarray       # (2, N, 3) centre-of-pressure points, world frame, m
    aoa: np.ndarray       # (2, N) angle of attack, rad
    speed: np.ndarray     # (2, N) |v_perp|, m/s
    tau: np.ndarray       # (10,) generalised force (eq. 40)


def wing_loads(fr: Frames, qd, P: RobotParams, st: Strips | None = None) -> WingLoads:
    """Strip forces on both wings at one state (``fr`` built from a single state)."""
    st = st or strips(P)
    n = st.r.size
    local = np.zeros((n, 3))
    local[:, 1] = st.r
    forces, cops, aoas, speeds = [], [], [], []
    tau = np.zeros(10)
    rho = P.fluid_density
    A, O = fr.A[0], fr.O[0]
    Xd = qd[0:3]
    for R, o, mask in ((fr.Rr[0], fr.o_r[0], MASK_RIGHT), (fr.Rl[0], fr.o_l[0], MASK_LEFT)):
        x_le = o + local @ R.T                                   # (N, 3)
        # v = Xdot + sum_j qd_j a_j x (x - o_j) = Xdot + w x x - sum_j qd_j a_j x o_j  (eq. 32)
        wq = (mask * qd)[:, None] * A                            # (10, 3)
        w = wq.sum(axis=0)
        b = cross(wq, O).sum(axis=0)
        v = Xd + cross(w, x_le) - b
        s_hat, nrm, c_hat = R[:, 1], R[:, 0], -R[:, 2]
        vp = v - np.outer(v @ s_hat, s_hat)
        U = np.sqrt(np.einsum("ij,ij->i", vp, vp))
        vh = vp / np.where(U > 0, U, 1.0)[:, None]
        vh[U == 0] = 0.0
        nv = vh @ nrm
        cv = vh @ c_hat
        aoa = np.arctan2(np.abs(nv), np.abs(cv))
        _, cd = coefficients(aoa, P)
        lift_vec = -2.0 * P.lift_coefficient * nv[:, None] * (nrm[None, :] - nv[:, None] * vh)
        q_dyn = 0.5 * rho * U ** 2 * st.chord * st.dr
        f = q_dyn[:, None] * (lift_vec - cd[:, None] * vh)
        x_cp = x_le + (cop_fraction(aoa, P.cop_gamma) * st.chord)[:, None] * c_hat[None, :]
        # eq. 40: tau_j = f . dx/dq_j summed over strips = a_j . (sum x x f - o_j x sum f); translations: sum f
        F = f.sum(axis=0)
        M = cross(x_cp, f).sum(axis=0)
        tq = np.einsum("jk,jk->j", A, M[None, :] - cross(O, F[None, :])) * mask
        tq[0:3] = F
        tau += tq
        forces.append(f)
        cops.append(x_cp)
        aoas.append(aoa)
        speeds.append(U)
    return WingLoads(np.stack(forces), np.stack(cops), np.stack(aoas), np.stack(speeds), tau)


def wing_loads_loop(fr: Frames, qd, P: RobotParams, st: Strips | None = None) -> np.ndarray:
    """The same generalised force strip by strip in plain Python (the straightforward baseline)."""
    st = st or strips(P)
    tau = np.zeros(10)
    for R, o, mask in ((fr.Rr[0], fr.o_r[0], MASK_RIGHT), (fr.Rl[0], fr.o_l[0], MASK_LEFT)):
        s_hat, nrm, c_hat = R[:, 1], R[:, 0], -R[:, 2]
        for r, c in zip(st.r, st.chord):
            x = o + R @ np.array([0.0, r, 0.0])
            J = fr.point_jacobian(x[None, None], mask)[0, 0]
            v = J @ qd
            vp = v - (v @ s_hat) * s_hat
            U = float(np.linalg.norm(vp))
            if U == 0.0:
                continue
            vh = vp / U
            aoa = float(np.arccos(min(1.0, abs(float(vh @ c_hat)))))
            cl, cd = coefficients(aoa, P)
            lift_dir = -np.sign(vh @ nrm) * (nrm - (nrm @ vh) * vh)
            norm = np.linalg.norm(lift_dir)
            lift_dir = lift_dir / norm if norm > 0 else lift_dir
            f = 0.5 * P.fluid_density * U ** 2 * c * st.dr * (cl * lift_dir - cd * vh)
            xc = x + cop_fraction(aoa, P.cop_gamma) * c * c_hat
            Jc = fr.point_jacobian(xc[None, None], mask)[0, 0]
            tau += Jc.T @ f
    return tau


def torque_about_com(loads: WingLoads, com) -> np.ndarray:
    """Torque of all strip forces about the body COM (eq. 42), world frame, N m."""
    rel = loads.cop - np.asarray(com)[None, None, :]
    return cross(rel, loads.force).sum(axis=(0, 1))
