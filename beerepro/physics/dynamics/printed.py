"""The Jacobians and Christoffel terms exactly as the supplement prints them (eqs. 12, 22-26).

Kept only to record, by computation, which printed formulas agree with the derived model
(kinematics.py, inertia.py) and which are misprints.  Nothing in the simulator uses them.
"""
from __future__ import annotations

import numpy as np

from .geometry import wing_com_local
from .inertia import christoffel_matrix, christoffel_matrix_as_printed, mass_matrix_and_derivatives
from .kinematics import MASK_LEFT, MASK_RIGHT, R_F, Frames, rot_y, rot_z
from .params import RobotParams


def skew(v):
    """S_v with S_v a = v x a."""
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


E1, E2, E3 = np.eye(3)


def printed_wing_jacobians(q, P: RobotParams):
    """(J_v,r, J_w,r, J_v,l, J_w,l) as eqs. 22, 23, 25, 26 print them, with R_cf read as R_f."""
    fr = Frames(np.asarray(q, float)[None], P)
    Rpsi = rot_z(q[5])
    Rpt = Rpsi @ rot_y(q[4])
    Rb = fr.Rb[0]
    X = fr.X[0]
    wc = wing_com_local(P)
    xr = fr.o_r[0] + fr.Rr[0] @ wc
    xl = fr.o_l[0] + fr.Rl[0] @ wc
    d_rb, d_rw = xr - X, xr - fr.o_r[0]
    d_lb, d_lw = xl - X, xl - fr.o_l[0]
    Rar, Ral = rot_z(q[6]), rot_z(q[8])
    z = np.zeros(3)
    Jvr = np.column_stack([E1, E2, E3, Rpt @ skew(E1) @ d_rb, Rpsi @ skew(E2) @ d_rb, skew(E3) @ d_rb,
                           Rb @ skew(E3) @ d_rw, Rb @ Rar @ skew(E2) @ d_rw, z, z])
    Jwr = np.column_stack([z, z, z, Rpt @ E1, Rpsi @ E2, E3, Rb @ E3, Rb @ Rar @ E2, z, z])
    Jvl = np.column_stack([E1, E2, E3, Rpt @ skew(E1) @ d_lb, Rpsi @ skew(E2) @ d_lb, skew(E3) @ d_lb, z, z,
                           Rb @ R_F @ skew(E3) @ d_lw, Rb @ R_F @ Ral @ skew(E2) @ d_lw])
    Jwl = np.column_stack([z, z, z, Rpt @ E1, Rpsi @ E2, E3, z, z, Rb @ R_F @ E3, Rb @ R_F @ Ral @ E2])
    return Jvr, Jwr, Jvl, Jwl, fr, xr, xl


def _rel_err(a, b):
    """Largest column-wise error |a_j - b_j| / |b_j| over the columns where b_j is not zero."""
    nb = np.linalg.norm(b, axis=0)
    cols = nb > 0
    return float((np.linalg.norm(a - b, axis=0)[cols] / nb[cols]).max())


def check_printed_equations(q, qd, P: RobotParams) -> dict:
    """Compare eqs. 12, 22, 23, 25, 26 as printed with the derived quantities at one state."""
    q = np.asarray(q, float)
    Jvr, Jwr, Jvl, Jwl, fr, xr, xl = printed_wing_jacobians(q, P)
    Jvr_true = fr.point_jacobian(xr[None, None], MASK_RIGHT)[0, 0]
    Jvl_true = fr.point_jacobian(xl[None, None], MASK_LEFT)[0, 0]
    Jwr_true = fr.angular_jacobian(MASK_RIGHT)[0]
    Jwl_true = fr.angular_jacobian(MASK_LEFT)[0]
    _, dD = mass_matrix_and_derivatives(q, P)
    Ddot = np.einsum("i,ikj->kj", qd, dD)
    out = {}
    for name, C in (("eq12_printed_skew", christoffel_matrix_as_printed(dD, qd)),
                    ("eq12_corrected_skew", christoffel_matrix(dD, qd))):
        N = Ddot - 2 * C
        out[name] = bool(np.abs(N + N.T).max() < 1e-9 * np.abs(Ddot).max())
    for name, a, b in (("eq22", Jvr, Jvr_true), ("eq23", Jwr, Jwr_true), ("eq25", Jvl, Jvl_true),
                       ("eq26", Jwl, Jwl_true)):
        err = _rel_err(a, b)
        out[f"{name}_error"] = err
        out[f"{name}_matches"] = bool(err < 1e-9)
    return out
