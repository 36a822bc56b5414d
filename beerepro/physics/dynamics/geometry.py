"""The robot's geometry and mass properties as the model uses them: blade-element strips, body mass tensor,
the wings' 6x6 inertia about their pivots (with the optional strip-theory added mass), actuator amplitudes.

The first link of the chain geometry → packing → compiled kernels → numpy wrappers: it reads only
:class:`~.params.RobotParams`.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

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


def wing_com_local(P: RobotParams) -> np.ndarray:
    return np.array([0.0, P.wing_cm_span, -P.wing_cm_chord])


def body_mass_tensor(P: RobotParams) -> np.ndarray:
    """Body mass tensor in body axes: m 1 + rho l diag(S_x, S_y, S_z) (eq. 31)."""
    return P.body_mass * np.eye(3) + P.fluid_density * P.added_mass_length * np.diag(P.body_areas)


def actuator_amplitudes(P: RobotParams) -> tuple[float, float]:
    """(A_r, A_l): a mirror-symmetric drive has A_l = -A_r (see params.py on R_f)."""
    return P.actuator_amplitude, -P.actuator_amplitude * (1.0 + P.actuator_asymmetry)


@lru_cache(maxsize=64)
def wing_added_mass_6x6(P: RobotParams) -> np.ndarray:
    """Constant 6x6 added-mass matrix of one wing in wing axes, for V = [v_pivot; omega] (wing frame).

    NOT in the paper's model (off unless wing_added_mass > 0).  Each strip is a flat plate of chord c:
    fluid mass m = rho pi c^2/4 dr moving with the mid-chord point p along the wing normal n, plus
    rho pi c^4/128 dr about the span axis s (so that about the leading edge the plate's added inertia
    is the classical 9 pi rho c^4/128 dr), all scaled by wing_added_mass.  With n.v_p = n.v_o + omega.(p x n)
    the fluid's kinetic energy is 1/2 V^T M6 V.
    """
    st = strips(P)
    k = P.wing_added_mass * P.fluid_density * np.pi * st.dr
    m_n = k * st.chord ** 2 / 4.0
    i_s = k * st.chord ** 4 / 128.0
    n = np.array([1.0, 0.0, 0.0])
    p = np.zeros((st.r.size, 3))
    p[:, 1] = st.r
    p[:, 2] = -0.5 * st.chord
    rows = np.concatenate([np.broadcast_to(n, p.shape), np.cross(p, n)], axis=1)   # (N, 6)
    M6 = np.einsum("n,ni,nj->ij", m_n, rows, rows)
    M6[4, 4] += i_s.sum()
    M6.setflags(write=False)
    return M6


def wing_inertia_6x6(P: RobotParams) -> np.ndarray:
    """Constant 6x6 inertia of one wing about its pivot in wing axes, for V = [v_pivot; omega] (wing frame).

    Rigid wing: mass m at c = (0, wing_cm_span, -wing_cm_chord), principal inertia about its COM;
    plus the strip-theory added mass of :func:`wing_added_mass_6x6` when it is switched on.
    """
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
