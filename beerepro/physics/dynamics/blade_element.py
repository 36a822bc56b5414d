"""Quasi-steady blade-element forces on both wings (Text S5.3.2, eqs. 32-41), computed by ``kernels.wing_loads``
(eqs. 34-35 are ``kernels.force_coefficients``, eq. 41 ``kernels.cop_fraction``).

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

from . import kernels
from .geometry import Strips, strips  # noqa: F401  (the strips are part of this module's interface)
from .kinematics import Frames, cross
from .packing import K_DR, packed
from .params import RobotParams


@dataclass
class WingLoads:
    force: np.ndarray     # (2, N, 3) strip forces, world frame, N (right, left)
    cop: np.ndarray       # (2, N, 3) centre-of-pressure points, world frame, m
    aoa: np.ndarray       # (2, N) angle of attack, rad
    speed: np.ndarray     # (2, N) |v_perp|, m/s
    tau: np.ndarray       # (10,) generalised force (eq. 40)


def wing_loads(fr: Frames, qd, P: RobotParams, st: Strips | None = None) -> WingLoads:
    """Strip forces on both wings at one state (``fr`` built from a single state).

    Computed by ``kernels.wing_loads``, the function the integrator calls: what is reported is what
    was integrated.
    """
    c, rs, chords, _ = packed(P)
    if st is not None and (st.r.size != rs.size or not np.array_equal(st.r, rs) or not np.array_equal(st.chord, chords)):
        c = c.copy()
        c[K_DR] = st.dr
        rs, chords = np.ascontiguousarray(st.r, float), np.ascontiguousarray(st.chord, float)
    q = np.ascontiguousarray(np.real(fr.q[0]), float)
    qd = np.ascontiguousarray(qd, float)
    n = rs.size
    force, cop = np.empty((2, n, 3)), np.empty((2, n, 3))
    aoa, speed, tau = np.empty((2, n)), np.empty((2, n)), np.zeros(10)
    kernels.wing_loads(q, qd, c, rs, chords, force, cop, aoa, speed, tau)
    return WingLoads(force, cop + q[None, None, :3], aoa, speed, tau)


def torque_about_com(loads: WingLoads, com) -> np.ndarray:
    """Torque of all strip forces about the body COM (eq. 42), world frame, N m."""
    rel = loads.cop - np.asarray(com)[None, None, :]
    return cross(rel, loads.force).sum(axis=(0, 1))
