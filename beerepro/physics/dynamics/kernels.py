"""The compiled kernels of the 10-DOF model in one namespace (compiled by numba when installed).

Everything the integrator and the reports use comes from here, each equation written once in the
kernel files: the joint torques with the optional hinge stop (eqs. 43-48), the blade-element strip
loads (eqs. 32-41, with eqs. 34-35 in ``force_coefficients`` and eq. 41 in ``cop_fraction``), the body
drag and damping torque (28-29), gravity and buoyancy (13, 30), D(q) (eq. 11 with eq. 31) and the
Coriolis and centrifugal vector C(q, q̇) q̇ (kernel_core.py, kernel_loads.py).
``blade_element.wing_loads``, ``forces.joint_tau`` and ``forces.body_fluid_tau`` call these functions;
``inertia.py`` keeps an independent numpy derivation of D (by explicit Jacobians) and of C q̇ (by the
complex step), which the tests check this one against and ``backend="numpy"`` runs.

C q̇ is analytic: each rigid body has a constant 6x6 inertia M about a body-fixed point in body axes
(the body about its COM, with the eq. 31 added mass; a wing about its pivot, with the optional
strip-theory added mass), body-frame twist u = B(q) q̇, and
    D = Σ Bᵀ M B,    C q̇ = Σ Bᵀ [M (Ḃ q̇) + (Ω × P, Ω × L + V × P)],   (P, L) = M u
(Kirchhoff's equations projected on q), with Ḃ q̇ from the joint axes' rates ȧ_j = ω_parent × a_j.
The strip loops are scalar (no temporary arrays).  ``integrate`` is the one integration driver
(kernel_integrate.py: initial step, error norm, step-size control, sampling on the dense output,
tip-over event) with the step of scipy's RK45 (kernel_rk45.py, the same Dormand-Prince tableau, read
from scipy) or of the stiff Rosenbrock-W method ROS34PW2 (kernel_rosw.py); ``method_tables(name)``
gives its trailing arguments.  numba is optional: ``available()`` says whether it is compiled.
"""
from __future__ import annotations

import contextlib

import numpy as np

from .. import _numba
from .._numba import available  # noqa: F401  (for this module's users)
from .packing import *  # noqa: F401,F403  (the K_* indices and NK, for this module's users)
from .packing import pack
from .params import RobotParams

_SOURCES = ("../rotations.py", "packing.py", "kernel_core.py", "kernel_loads.py", "kernel_rk45.py", "kernel_rosw.py",
            "kernel_integrate.py")
_CACHE = _numba.cache_dir(__file__, _SOURCES)
with _numba.caching_in(_CACHE):  # numba's cache keyed by all kernel sources (it tracks no cross-file dependency)
    from .kernel_core import _rot_into, frames, gravity, mass_matrix_and_bias  # noqa: E402,F401
    from .kernel_loads import (body_fluid, cop_fraction, force_coefficients, generalized_forces,  # noqa: E402,F401
                               joint_torques, loads_along, rhs, rhs_and_rate, wing_loads)
    from .kernel_integrate import TIP_PITCH, TIP_ROLL, integrate, method_tables  # noqa: E402,F401
    # the modules themselves, by their full names ("from . import" would name the package, whose __init__
    # imports simulate, which imports this module): what _numba.compile_progress counts the functions of
    import beerepro.physics.dynamics.kernel_core as _kernel_core  # noqa: E402
    import beerepro.physics.dynamics.kernel_integrate as _kernel_integrate  # noqa: E402
    import beerepro.physics.dynamics.kernel_loads as _kernel_loads  # noqa: E402
    import beerepro.physics.dynamics.kernel_rk45 as _kernel_rk45  # noqa: E402
    import beerepro.physics.dynamics.kernel_rosw as _kernel_rosw  # noqa: E402

_KERNEL_MODULES = (_kernel_core, _kernel_loads, _kernel_rk45, _kernel_rosw, _kernel_integrate)


# ----------------------------------------------------------------------------- compile once


_WARM = False


def _needs_compile() -> bool:
    """True unless numba's on-disk cache for these kernel sources holds the compiled integrator."""
    return not _numba.cached(_CACHE, "kernel_integrate.integrate-")


def warm() -> None:
    """Compile (or load from numba's cache) every kernel once per process; one line on stderr when compiling.

    Call it in a parent process before forking workers: they then load the cache instead of compiling.
    """
    global _WARM
    if _WARM or not available():
        return
    _WARM = True
    with (_numba.compile_progress("Text S5 kernels", _KERNEL_MODULES) if _needs_compile()
          else contextlib.nullcontext()):
        _compile_all()


def _compile_all() -> None:
    """Call every kernel once on a small robot: numba compiles it, or loads it from its cache."""
    c, rs, chords, M6 = pack(RobotParams(strips=2))
    y0 = np.zeros(20)
    for name in ("RK45", "ROS34PW2"):  # one compiled driver: the second call finds it compiled
        T, Y, _, _ = integrate(y0, 1e-4, np.array([0.0, 1e-4]), 1e-4, np.full(20, 1e-6), np.inf, True, c, rs, chords,
                               M6, *method_tables(name))
    loads_along(T, np.ascontiguousarray(Y[:, :10]), np.ascontiguousarray(Y[:, 10:]), c, rs, chords)
    n = rs.size
    tau = np.zeros(10)
    wing_loads(y0[:10], y0[10:], c, rs, chords, np.empty((2, n, 3)), np.empty((2, n, 3)), np.empty((2, n)),
               np.empty((2, n)), tau)
    body_fluid(y0[:10], y0[10:], c, tau, np.empty((2, 3)))
    joint_torques(0.0, y0[:10], y0[10:], c, tau)

