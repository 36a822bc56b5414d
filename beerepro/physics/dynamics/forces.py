"""Body fluid loads, flexures, transmission and actuators (eqs. 27-29, 43-48), as generalised forces.

Body drag (eq. 28): F_d = -1/2 rho C_d S_perp |v| v, with S_perp the body's projected area normal to v,
  S_perp |v| = |v_x| S_x + |v_y| S_y + |v_z| S_z (body axes; the box-projection of three frontal areas),
  so no division by |v| is needed at rest.  It acts at a centre of pressure `pressure_height` above
  the COM (Text S7.1: drag acting above the COM gives the restoring torque); 0 puts it at the COM as
  eq. 28 literally does.
Damping torque (eq. 29): Gamma_d = -1/2 C_T rho r S_w^2 |omega| omega on the body.
Flexures (eqs. 43-44), transmission (47-48) and actuator torques (45-46) act on the wing coordinates.
"""
from __future__ import annotations

import numpy as np

from .kinematics import IAL, IAR, IBL, IBR, MASK_BODY, Frames
from .params import RobotParams


def actuator_amplitudes(P: RobotParams) -> tuple[float, float]:
    """(A_r, A_l): a mirror-symmetric drive has A_l = -A_r (see params.py on R_f)."""
    return P.actuator_amplitude, -P.actuator_amplitude * (1.0 + P.actuator_asymmetry)


def body_fluid_tau(fr: Frames, qd, P: RobotParams):
    """Generalised force of body drag and damping torque, and the drag force itself (world)."""
    Rb = fr.Rb[0]
    x_cp = fr.X[0] + Rb @ np.array([0.0, 0.0, P.pressure_height])
    J = fr.point_jacobian(x_cp[None, None], MASK_BODY)[0, 0]
    v = J @ qd
    vb = Rb.T @ v
    area_speed = np.abs(vb) @ np.asarray(P.body_areas)
    F = -0.5 * P.fluid_density * P.body_drag_coefficient * area_speed * v
    Jw = fr.angular_jacobian(MASK_BODY)[0]
    w = Jw @ qd
    G = -0.5 * P.torque_coefficient * P.fluid_density * P.moment_arm * P.wetted_area ** 2 * np.linalg.norm(w) * w
    return J.T @ F + Jw.T @ G, F, G


def joint_tau(q, qd, t, P: RobotParams):
    """Flexure, transmission and actuator torques on (alpha_r, beta_r, alpha_l, beta_l)."""
    tau = np.zeros(10)
    Ar, Al = actuator_amplitudes(P)
    drive = np.cos(2 * np.pi * P.frequency * t)
    tau[IAR] = Ar * drive - P.transmission_stiffness * q[IAR] - P.transmission_damping * qd[IAR]
    tau[IAL] = Al * drive - P.transmission_stiffness * q[IAL] - P.transmission_damping * qd[IAL]
    tau[IBR] = -P.hinge_stiffness * q[IBR] - P.hinge_damping * qd[IBR]
    tau[IBL] = -P.hinge_stiffness * q[IBL] - P.hinge_damping * qd[IBL]
    return tau
