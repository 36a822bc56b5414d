"""The tests' oracle: the printed formulas and the energy that the Text S5 model is checked against.

Only the tests use these.  Eqs. 34-35 and 41 as the supplement prints them (the model evaluates them
without trigonometry, ``kernels.force_coefficients`` and ``kernels.cop_fraction``), and the total
energy, kinetic from ``inertia.mass_matrix`` and potential from the heights of the masses and the
centre of buoyancy, which is conserved without damping, drive and fluid loads.
"""
from __future__ import annotations

import numpy as np

from beerepro.physics.dynamics.geometry import wing_com_local
from beerepro.physics.dynamics.inertia import mass_matrix
from beerepro.physics.dynamics.kinematics import IAL, IAR, IBL, IBR, Frames
from beerepro.physics.dynamics.params import RobotParams


def cop_fraction(aoa, gamma):
    """Centre of pressure behind the leading edge, as a fraction of the chord (eq. 41), as printed."""
    return 0.25 + 0.25 / (1.0 + np.exp(gamma * (1.0 - 4.0 / np.pi * aoa)))


def coefficients(aoa, P: RobotParams):
    """(C_L, C_D) at angles of attack ``aoa`` (eqs. 34-35), as printed."""
    cl = P.lift_coefficient * np.sin(2 * aoa)
    cd = 0.5 * (P.drag_coefficient_min + P.drag_coefficient_max) - \
        0.5 * (P.drag_coefficient_max - P.drag_coefficient_min) * np.cos(2 * aoa)
    return cl, cd


def gravity_points(q, P: RobotParams):
    """World positions of the body COM, both wing COMs and the centre of buoyancy (B, 4, 3)."""
    fr = Frames(np.atleast_2d(q), P)
    wc = wing_com_local(P)
    cb = fr.X + fr.Rb @ np.array([0.0, 0.0, P.buoyancy_height])
    return fr, np.stack([fr.X, fr.o_r + fr.Rr @ wc, fr.o_l + fr.Rl @ wc, cb], axis=1)


def potential_energy(q, P: RobotParams):
    """Gravity + buoyancy + flexure + transmission springs (J), per state."""
    q = np.atleast_2d(np.asarray(q, float))
    _, pts = gravity_points(q, P)
    w = P.gravity * np.array([P.body_mass, P.wing_mass, P.wing_mass, -P.fluid_density * P.displaced_volume])
    Ug = pts[:, :, 2] @ w
    Us = 0.5 * P.hinge_stiffness * (q[:, IBR] ** 2 + q[:, IBL] ** 2) + \
        0.5 * P.transmission_stiffness * (q[:, IAR] ** 2 + q[:, IAL] ** 2)
    return Ug + Us


def total_energy(q, qd, P: RobotParams):
    """Kinetic (1/2 qdot^T D qdot) + potential energy for states (B, 10)."""
    q = np.atleast_2d(np.asarray(q, float))
    qd = np.atleast_2d(np.asarray(qd, float))
    D = mass_matrix(q, P)
    T = 0.5 * np.einsum("bi,bij,bj->b", qd, D, qd)
    return T + potential_energy(q, P)
