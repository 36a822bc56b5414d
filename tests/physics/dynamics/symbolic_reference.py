"""An independent route to D(q): Jacobians by symbolic differentiation (sympy), for the tests.

The numeric route (kinematics.py, inertia.py) builds Jacobian columns from joint axes (a_j x (x - o_j)).
Here the positions of the three centres of mass and the three rotation matrices are written as
sympy expressions of q and differentiated: J_v = d p / d q and the angular-velocity columns are
vee(dR/dq_j R^T).  The Jacobians are lambdified once per parameter set; D follows from eq. 11.
sympy is needed only for this module (a test dependency).  The elementary rotations are
``beerepro.physics.rotations.fill_rotation`` (the one definition) with sympy's cos and sin.
"""
from __future__ import annotations

import numpy as np

from beerepro.physics.dynamics.geometry import body_mass_tensor
from beerepro.physics.dynamics.params import RobotParams
from beerepro.physics.rotations import fill_rotation


def _rot(a, axis, sp):
    R = np.zeros((3, 3), dtype=object)
    fill_rotation(sp.cos(a), sp.sin(a), axis, R)
    return sp.Matrix(R)


def _rx(a, sp):
    return _rot(a, 0, sp)


def _ry(a, sp):
    return _rot(a, 1, sp)


def _rz(a, sp):
    return _rot(a, 2, sp)


def build_jacobians(P: RobotParams):
    """Return f(q) -> (Jv, Jw, R) for (body, right wing, left wing), each a list of three arrays."""
    import sympy as sp

    q = sp.symbols("q0:10", real=True)
    x, y, z, phi, th, psi, ar, br, al, bl = q
    Rb = _rz(psi, sp) * _ry(th, sp) * _rx(phi, sp)
    Rf = _rz(sp.pi, sp)
    Rr = Rb * _rz(ar, sp) * _ry(br, sp)
    Rl = Rb * Rf * _rz(al, sp) * _ry(bl, sp)
    X = sp.Matrix([x, y, z])
    wc = sp.Matrix([0, P.wing_cm_span, -P.wing_cm_chord])
    pr = X + Rb * sp.Matrix([0, P.pivot_offset, P.pivot_height]) + Rr * wc
    pl = X + Rb * sp.Matrix([0, -P.pivot_offset, P.pivot_height]) + Rl * wc
    qv = sp.Matrix(q)
    Jvs, Jws = [], []
    for p, R in ((X, Rb), (pr, Rr), (pl, Rl)):
        Jvs.append(p.jacobian(qv))
        cols = []
        for j in range(10):
            W = R.diff(q[j]) * R.T
            cols.append(sp.Matrix([W[2, 1], W[0, 2], W[1, 0]]))
        Jws.append(sp.Matrix.hstack(*cols))
    fn = sp.lambdify([q], [Jvs, Jws, [Rb, Rr, Rl]], modules="numpy", cse=True)

    def f(qn):
        Jv, Jw, Rs = fn(tuple(float(v) for v in qn))
        return [np.array(a, float) for a in Jv], [np.array(a, float) for a in Jw], [np.array(a, float) for a in Rs]

    return f


def mass_matrix_symbolic(jac, qn, P: RobotParams) -> np.ndarray:
    """D(q) of eq. 11 from the symbolic Jacobians (wing added mass not included)."""
    Jv, Jw, Rs = jac(qn)
    masses = [Rs[0] @ body_mass_tensor(P) @ Rs[0].T, P.wing_mass * np.eye(3), P.wing_mass * np.eye(3)]
    inertias = [np.diag(P.body_inertia), np.diag(P.wing_cm_inertia()), np.diag(P.wing_cm_inertia())]
    D = np.zeros((10, 10))
    for k in range(3):
        D += Jv[k].T @ masses[k] @ Jv[k] + Jw[k].T @ Rs[k] @ inertias[k] @ Rs[k].T @ Jw[k]
    D[6, 6] += P.actuator_inertia
    D[8, 8] += P.actuator_inertia
    return D
