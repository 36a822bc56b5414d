"""Text S5: the 10-degree-of-freedom swimming and flying model of the hybrid RoboBee.

Generalised coordinates (eq. 9), in this order everywhere:
``q = [x, y, z, phi, theta, psi, alpha_r, beta_r, alpha_l, beta_l]`` (SI: m, rad).

Modules
  params         RobotParams (every model constant in SI), RobotSpec (the robot as a spec states it), the planform
  kinematics     rotations, frames, joint axes, point Jacobians (eqs. 14-26, derived)
  inertia        D(q) (eqs. 11, 31), dD/dq, Christoffel C (eq. 12, corrected), g(q) (eqs. 13, 30), energy
  blade_element  quasi-steady strip forces on both wings at once (eqs. 32-41)
  forces         body drag and damping torque (28-29), flexures, actuators, transmission (43-48)
  simulate       the ODE right-hand side, integration, run summaries (Text S7.2 stability)
  runs           RunSettings and the runs of the swim, swim-sweep and hover experiments (calibration by brentq)
  kernels        the same right-hand side compiled with numba
  printed        the check of the printed eqs. 12 and 22-26
  symbolic       an independent sympy derivation of D, used by the tests
"""
from . import printed  # noqa: F401
from .params import Planform, RobotParams, RobotSpec, default_planform  # noqa: F401
from .simulate import SimResult, simulate, summarize  # noqa: F401

COORDINATES = ("x", "y", "z", "phi", "theta", "psi", "alpha_r", "beta_r", "alpha_l", "beta_l")
