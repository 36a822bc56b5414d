"""The equations of the 10-DOF model, written once (compiled by numba when installed).

Everything the integrator and the reports use comes from here: the joint torques with the optional
hinge stop (eqs. 43-48), the blade-element strip loads (eqs. 32-41), the body drag and damping
torque (28-29), gravity and buoyancy (13, 30), D(q) (eq. 11 with eq. 31) and the Coriolis and
centrifugal vector C(q, q̇) q̇.  ``blade_element.wing_loads``, ``forces.joint_tau`` and
``forces.body_fluid_tau`` call these functions; ``inertia.py`` keeps an independent numpy
derivation of D (by explicit Jacobians) and of C q̇ (by the complex step), used only to check this one.

C q̇ is analytic: each rigid body has a constant 6x6 inertia M about a body-fixed point in body axes
(the body about its COM, with the eq. 31 added mass; a wing about its pivot, with the optional
strip-theory added mass), body-frame twist u = B(q) q̇, and
    D = Σ Bᵀ M B,    C q̇ = Σ Bᵀ [M (Ḃ q̇) + (Ω × P, Ω × L + V × P)],   (P, L) = M u
(Kirchhoff's equations projected on q), with Ḃ q̇ from the joint axes' rates ȧ_j = ω_parent × a_j.
The strip loops are scalar (no temporary arrays).  ``integrate`` is scipy's RK45 (the same
Dormand-Prince tableau, error norm and step control, read from scipy) as one compiled loop;
``integrate_rosw`` is the stiff Rosenbrock-W method ROS34PW2 (kernel_rosw.py) as one compiled loop.
numba is optional: ``available()`` says whether it is compiled.
"""
from __future__ import annotations

import os
import sys

import numpy as np

from .. import _numba
from .._numba import available  # noqa: F401  (for this module's users)
from .params import RobotParams

_SOURCES = ("kernel_core.py", "kernel_loads.py", "kernel_integrate.py", "kernel_rosw.py")
_CACHE = _numba.cache_dir(__file__, _SOURCES)
with _numba.caching_in(_CACHE):  # numba's cache keyed by all kernel sources (it tracks no cross-file dependency)
    from .kernel_core import *  # noqa: F401,F403,E402
    from .kernel_core import (K_ADD, K_AL, K_AR, K_BH, K_BUOY, K_CD, K_CD0, K_CDM, K_CL0, K_CLAMP, K_DH,  # noqa: E402
                              K_DR, K_DTR, K_F, K_FLUID, K_G, K_GAM, K_HSTOP, K_IB0, K_IB2, K_IW0, K_IW2, K_JA, K_KH,
                              K_KSTOP, K_KT, K_KTR, K_MB, K_MT0, K_MT2, K_MW, K_PH, K_PY, K_PZ, K_RHO, K_S0, K_S2,
                              K_WCC, K_WCS, NK, TIP_PITCH, TIP_ROLL, _rot, frames, gravity, mass_matrix_and_bias)
    from .kernel_loads import body_fluid, generalized_forces, joint_torques, loads_along, rhs, wing_loads  # noqa
    from .kernel_integrate import integrate, tableau  # noqa: E402
    from .kernel_rosw import integrate_rosw, ros34pw2  # noqa: E402


def wing_inertia_6x6(P: RobotParams) -> np.ndarray:
    """Constant 6x6 inertia of one wing about its pivot in wing axes, for V = [v_pivot; omega] (wing frame).

    Rigid wing: mass m at c = (0, wing_cm_span, -wing_cm_chord), principal inertia about its COM;
    plus the strip-theory added mass of ``inertia.wing_added_mass_6x6`` when it is switched on.
    """
    from .inertia import wing_added_mass_6x6

    m = P.wing_mass
    cx, cy, cz = 0.0, P.wing_cm_span, -P.wing_cm_chord
    S = np.array([[0.0, -cz, cy], [cz, 0.0, -cx], [-cy, cx, 0.0]])
    M = np.zeros((6, 6))
    M[:3, :3] = m * np.eye(3)
    M[:3, 3:] = -m * S
    M[3:, :3] = m * S
    M[3:, 3:] = np.diag(P.wing_cm_inertia()) - m * S @ S
    if P.wing_added_mass > 0 and P.fluid_density > 0:
        M = M + wing_added_mass_6x6(P)
    return M


def pack(P: RobotParams, fluid: bool = True, clamp_body: bool = False):
    """(constants, strip radii, strip chords, 6x6 wing inertia about the pivot) for the kernels."""
    from .blade_element import strips
    from .forces import actuator_amplitudes
    from .inertia import body_mass_tensor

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
    c[K_HSTOP] = P.hinge_stop
    c[K_KSTOP] = P.hinge_stop_stiffness
    return c, np.ascontiguousarray(st.r), np.ascontiguousarray(st.chord), wing_inertia_6x6(P)



# ----------------------------------------------------------------------------- compile once


_WARM = False


def _needs_compile() -> bool:
    """True unless numba's on-disk cache for these kernel sources holds the compiled integrator."""
    return not (_numba.cached(_CACHE, "kernel_integrate.integrate-")
                and _numba.cached(_CACHE, "kernel_rosw.integrate_rosw-"))


def warm() -> None:
    """Compile (or load from numba's cache) every kernel once per process; one line on stderr when compiling.

    Call it in a parent process before forking workers: they then load the cache instead of compiling.
    """
    global _WARM
    if _WARM or not available():
        return
    _WARM = True
    if _needs_compile():
        print("compiling Text S5 kernels (first use on this machine; cached for later runs)…", file=sys.stderr,
              flush=True)
    c, rs, chords, M6 = pack(RobotParams(strips=2))
    y0 = np.zeros(20)
    T, Y, _, _ = integrate(y0, 1e-4, np.array([0.0, 1e-4]), 1e-4, np.full(20, 1e-6), np.inf, True, c, rs, chords,
                           M6, *tableau())
    integrate_rosw(y0, 1e-4, np.array([0.0, 1e-4]), 1e-4, np.full(20, 1e-6), np.inf, True, c, rs, chords, M6,
                   *ros34pw2())
    loads_along(T, np.ascontiguousarray(Y[:, :10]), np.ascontiguousarray(Y[:, 10:]), c, rs, chords)
    n = rs.size
    tau = np.zeros(10)
    wing_loads(y0[:10], y0[10:], c, rs, chords, np.empty((2, n, 3)), np.empty((2, n, 3)), np.empty((2, n)),
               np.empty((2, n)), tau)
    body_fluid(y0[:10], y0[10:], c, tau, np.empty((2, 3)))
    joint_torques(0.0, y0[:10], y0[10:], c, tau)

