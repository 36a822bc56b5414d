"""Body fluid loads, flexures, transmission and actuators (eqs. 27-29, 43-48), as generalised forces.

Body drag (eq. 28): F_d = -1/2 rho C_d S_perp |v| v, with S_perp the body's projected area normal to v,
  S_perp |v| = |v_x| S_x + |v_y| S_y + |v_z| S_z (body axes; the box-projection of three frontal areas),
  so no division by |v| is needed at rest.  It acts at a centre of pressure `pressure_height` above
  the COM (Text S7.1: drag acting above the COM gives the restoring torque); 0 puts it at the COM as
  eq. 28 literally does.
Damping torque (eq. 29): Gamma_d = -1/2 C_T rho r S_w^2 |omega| omega on the body.
Flexures (eqs. 43-44), transmission (47-48) and actuator torques (45-46) act on the wing coordinates.
Hinge stop (not in the paper): beyond |β| = hinge_stop a one-sided spring of stiffness
  hinge_stop_stiffness adds -K_s (|β| - hinge_stop) sign β; hinge_stop = inf or K_s = 0 is eq. 43-44 exactly.
The equations are evaluated by ``kernels`` (one source for the integrator and the reports).
"""
from __future__ import annotations

import numpy as np

from . import kernels
from .geometry import actuator_amplitudes  # noqa: F401  (part of this module's interface)
from .kinematics import Frames
from .packing import packed
from .params import RobotParams


def body_fluid_tau(fr: Frames, qd, P: RobotParams):
    """Generalised force of body drag and damping torque, the drag force and the torque (world), by the kernels."""
    c = packed(P)[0]
    tau, FG = np.zeros(10), np.empty((2, 3))
    kernels.body_fluid(np.ascontiguousarray(np.real(fr.q[0]), float), np.ascontiguousarray(qd, float), c, tau, FG)
    return tau, FG[0], FG[1]


def joint_tau(q, qd, t, P: RobotParams):
    """Flexure, hinge-stop, transmission and actuator torques on (alpha_r, beta_r, alpha_l, beta_l), by the kernels."""
    tau = np.zeros(10)
    kernels.joint_torques(float(t), np.ascontiguousarray(q, float), np.ascontiguousarray(qd, float), packed(P)[0], tau)
    return tau
