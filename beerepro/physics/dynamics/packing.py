"""The constant vector of the compiled kernels: where each model constant sits (``K_*``) and how a
:class:`~.params.RobotParams` fills it (:func:`pack`).

Second link of the chain geometry → packing → compiled kernels → numpy wrappers.  The kernels read
the indices as compile-time constants, so this file is one of the sources that key numba's cache
(``kernels._SOURCES``).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from .geometry import actuator_amplitudes, body_mass_tensor, strips, wing_inertia_6x6
from .params import RobotParams

(K_PY, K_PZ, K_WCS, K_WCC, K_MB, K_MW, K_IB0, K_IB1, K_IB2, K_IW0, K_IW1, K_IW2, K_MT0, K_MT1, K_MT2, K_JA, K_G,
 K_BUOY, K_BH, K_PH, K_S0, K_S1, K_S2, K_RHO, K_CD, K_KT, K_CL0, K_CD0, K_CDM, K_GAM, K_KH, K_DH, K_KTR, K_DTR,
 K_AR, K_AL, K_F, K_ADD, K_CLAMP, K_FLUID, K_DR, K_HSTOP, K_KSTOP) = range(43)
NK = 43
__all__ = [name for name in dir() if name.startswith("K_")] + ["NK", "pack", "packed"]


def pack(P: RobotParams, fluid: bool = True, clamp_body: bool = False):
    """(constants, strip radii, strip chords, 6x6 wing inertia about the pivot) for the kernels."""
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


@lru_cache(maxsize=64)
def packed(P: RobotParams, fluid: bool = True, clamp_body: bool = False):
    """:func:`pack` of ``P``, cached (``P`` is frozen); for the numpy wrappers, which must not modify it."""
    return pack(P, fluid, clamp_body)
