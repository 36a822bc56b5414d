"""Text S5: the 10-degree-of-freedom swimming and flying model of the hybrid RoboBee.

Generalised coordinates (eq. 9), in this order everywhere:
``q = [x, y, z, phi, theta, psi, alpha_r, beta_r, alpha_l, beta_l]`` (SI: m, rad).

Modules, in the order they import one another (each imports only modules above it)
  params            RobotParams (every model constant in SI), RobotSpec (the robot as a spec states it), the planform
  geometry          blade-element strips, body mass tensor (eq. 31), wing 6x6 inertia and added mass, drive amplitudes
  kinematics        frames, joint axes, point Jacobians (eqs. 14-26, derived), on numpy arrays
  packing           the kernels' constant vector: the K_* layout and pack(P)
  inertia           the numpy route to D(q) (eqs. 11, 31), dD/dq, Christoffel C (eq. 12, corrected), g(q) (13, 30)
  kernel_core       compiled: frames, D(q) and C(q, q̇) q̇ (analytic), g(q), Cholesky
  kernel_loads      compiled: joint torques (43-48), strip loads (32-41), body fluid loads (28-29), the right-hand side
  kernel_rk45       compiled: the step of scipy's RK45
  kernel_rosw       compiled: the step of the stiff Rosenbrock-W method ROS34PW2
  kernel_integrate  compiled: the one integration driver (step control, sampling, tip-over event)
  kernels           the compiled kernels in one namespace (numba's cache keyed by all their sources), warm()
  blade_element     the strip loads of one state as arrays (WingLoads), by the kernels
  forces            body fluid loads and joint torques of one state, by the kernels
  printed           the check of the printed eqs. 12 and 22-26
  simulate          the ODE right-hand side, integration, run summaries (Text S7.2 stability)
  scenarios         RunSettings and the runs of the swim, swim-sweep and hover experiments (calibration by brentq)
"""
from . import printed  # noqa: F401
from .params import Planform, RobotParams, RobotSpec, default_planform  # noqa: F401
from .simulate import SimResult, simulate, summarize  # noqa: F401

COORDINATES = ("x", "y", "z", "phi", "theta", "psi", "alpha_r", "beta_r", "alpha_l", "beta_l")
