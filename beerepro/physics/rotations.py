"""Rotations, defined once: the elementary rotation, the Z-Y-X Euler convention of eqs. 20 and 50, and its inverse.

R = R_z(ψ) R_y(θ) R_x(φ): yaw ψ about z, pitch θ about y, roll φ about x
(Text S5 eq. 20 for the body, Text S6 eq. 50 for the tracked pose).  The one formula is
:func:`fill_rotation`, the entries of an elementary rotation from its cosine and sine; every other
rotation here is a product of elementary ones (:func:`mul3`), and its derivative is the same
formula at (−sin, cos).  :func:`fill_rotation` is plain indexing and arithmetic, so the same source
serves numpy arrays (here, broadcasting over leading axes and keeping a complex dtype, so the
dynamics can differentiate through it by complex step; scipy's ``Rotation``, the tests' reference,
cannot), the scalar 3x3 arrays of the compiled Text S5 kernels (numba compiles this very function,
``kernel_core``) and sympy expressions in an object array (the tests' symbolic derivation of D).
"""
from __future__ import annotations

import numpy as np


def fill_rotation(c, s, axis, R):
    """Write the rotation by an angle of cosine ``c`` and sine ``s`` about ``axis`` (0 x, 1 y, 2 z) into ``R``
    (..., 3, 3), whose other entries must be zero: R[k, k] = 1 on the axis, and with (i, j) the next two
    axes in cyclic order, R[i, i] = R[j, j] = c, R[i, j] = -s, R[j, i] = s."""
    i = (axis + 1) % 3
    j = (axis + 2) % 3
    R[..., axis, axis] = 1
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s


def _rot(a, axis, derivative=False):
    a = np.asarray(a)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3), dtype=np.result_type(a.dtype, float))
    if derivative:  # d/da of the entries: c -> -s, s -> c, and the axis entry constant
        fill_rotation(-s, c, axis, R)
        R[..., axis, axis] = 0
    else:
        fill_rotation(c, s, axis, R)
    return R


def rot_x(a):
    """Rotation by a about x, shape a.shape + (3, 3)."""
    return _rot(a, 0)


def rot_y(a):
    return _rot(a, 1)


def rot_z(a):
    return _rot(a, 2)


def mul3(A, B):
    """A B for stacks of 3x3 matrices, entry by entry in numpy's elementwise arithmetic (no BLAS kernel, so
    the rounding is the same on every machine and equals writing the product's entries out)."""
    A, B = np.broadcast_arrays(A, B)
    out = np.empty(A.shape, dtype=np.result_type(A.dtype, B.dtype))
    for i in range(3):
        for j in range(3):
            out[..., i, j] = A[..., i, 0] * B[..., 0, j] + A[..., i, 1] * B[..., 1, j] + A[..., i, 2] * B[..., 2, j]
    return out


def body_rotation(phi, theta, psi):
    """R_b = R_psi R_theta R_phi (eq. 20); broadcasts, keeps a complex dtype."""
    return mul3(mul3(rot_z(psi), rot_y(theta)), rot_x(phi))


def euler_from_rotation(R):
    """(phi, theta, psi) of R = R_z(psi) R_y(theta) R_x(phi), theta in [-pi/2, pi/2], as three arrays
    (the unpacked form of :func:`euler_from_matrix`)."""
    e = euler_from_matrix(R)
    return e[..., 0], e[..., 1], e[..., 2]


def rotation_matrix(roll, pitch, yaw) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (eq. 50) of real angles; broadcasts, returns shape (..., 3, 3)."""
    roll, pitch, yaw = np.broadcast_arrays(*(np.asarray(a, float) for a in (roll, pitch, yaw)))
    return body_rotation(roll, pitch, yaw)


def rotation_derivatives(roll, pitch, yaw) -> np.ndarray:
    """dR/d(roll, pitch, yaw), shape (..., 3, 3, 3) with the angle index third from last."""
    roll, pitch, yaw = np.broadcast_arrays(*(np.asarray(a, float) for a in (roll, pitch, yaw)))
    Z, Y, X = rot_z(yaw), rot_y(pitch), rot_x(roll)
    return np.stack([mul3(mul3(Z, Y), _rot(roll, 0, True)), mul3(mul3(Z, _rot(pitch, 1, True)), X),
                     mul3(mul3(_rot(yaw, 2, True), Y), X)], axis=-3)


def wrap_angle(a):
    """Angle(s) wrapped into [-π, π)."""
    return (np.asarray(a, float) + np.pi) % (2 * np.pi) - np.pi


def euler_from_matrix(R) -> np.ndarray:
    """(roll, pitch, yaw) of rotation matrices R (..., 3, 3), with |pitch| ≤ π/2.

    Returns shape (..., 3).  At gimbal lock (|pitch| = π/2) only ψ - φ (or
    ψ + φ) is defined; roll is then set to 0.
    """
    R = np.asarray(R, float)
    pitch = -np.arcsin(np.clip(R[..., 2, 0], -1.0, 1.0))
    ct = np.sqrt(R[..., 2, 1] ** 2 + R[..., 2, 2] ** 2)
    lock = ct < 1e-9
    roll = np.where(lock, 0.0, np.arctan2(R[..., 2, 1], R[..., 2, 2]))
    yaw = np.where(lock, np.arctan2(-R[..., 0, 1], R[..., 1, 1]), np.arctan2(R[..., 1, 0], R[..., 0, 0]))
    return np.stack([roll, pitch, yaw], axis=-1)


def alternate_euler(roll, pitch, yaw) -> np.ndarray:
    """The other Euler triple of the same rotation: (φ + π, π - θ, ψ + π), wrapped into [-π, π)."""
    return np.stack([wrap_angle(np.asarray(roll) + np.pi), wrap_angle(np.pi - np.asarray(pitch)),
                     wrap_angle(np.asarray(yaw) + np.pi)], axis=-1)


def canonical_euler(roll, pitch, yaw) -> np.ndarray:
    """The Euler triple of the same rotation with |θ| ≤ π/2 and φ, ψ in [-π, π); shape (..., 3)."""
    roll, pitch, yaw = (wrap_angle(a) for a in (roll, pitch, yaw))
    alt = alternate_euler(roll, pitch, yaw)
    flip = np.abs(pitch) > np.pi / 2
    out = np.stack([roll, pitch, yaw], axis=-1)
    return np.where(flip[..., None], alt, out)


def rotation_angle_between(R1, R2) -> np.ndarray:
    """Angle (rad) of the rotation R1ᵀ R2, for stacks of matrices."""
    tr = np.einsum("...ji,...ji->...", R1, R2)
    return np.arccos(np.clip((tr - 1.0) / 2.0, -1.0, 1.0))
