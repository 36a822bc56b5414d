"""Rotations, defined once: elementary rotations, the Z-Y-X Euler convention of eqs. 20 and 50, and its inverse.

R = R_z(ψ) R_y(θ) R_x(φ): yaw ψ about z, pitch θ about y, roll φ about x
(Text S5 eq. 20 for the body, Text S6 eq. 50 for the tracked pose).  Every
function broadcasts over leading axes and keeps a complex dtype, so the
dynamics can differentiate through it by complex step; scipy's ``Rotation``
(used in the tests as the reference) cannot.  The compiled kernels of the
Text S5 simulator carry their own scalar copy of the elementary rotation
(numba cannot call these array functions); a test checks the two agree.
"""
from __future__ import annotations

import numpy as np


def _rot(a, axis):
    a = np.asarray(a)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3), dtype=np.result_type(a.dtype, float))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., j, j] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    return R


def rot_x(a):
    """Rotation by a about x, shape a.shape + (3, 3)."""
    return _rot(a, 0)


def rot_y(a):
    return _rot(a, 1)


def rot_z(a):
    return _rot(a, 2)


def body_rotation(phi, theta, psi):
    """R_b = R_psi R_theta R_phi (eq. 20)."""
    return rot_z(psi) @ rot_y(theta) @ rot_x(phi)


def euler_from_rotation(R):
    """(phi, theta, psi) of R = R_z(psi) R_y(theta) R_x(phi), theta in [-pi/2, pi/2], as three arrays
    (the unpacked form of :func:`euler_from_matrix`)."""
    e = euler_from_matrix(R)
    return e[..., 0], e[..., 1], e[..., 2]


def rotation_matrix(roll, pitch, yaw) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (eq. 50); broadcasts, returns shape (..., 3, 3)."""
    roll, pitch, yaw = np.broadcast_arrays(*(np.asarray(a, float) for a in (roll, pitch, yaw)))
    cf, sf = np.cos(roll), np.sin(roll)
    ct, st = np.cos(pitch), np.sin(pitch)
    cp, sp = np.cos(yaw), np.sin(yaw)
    R = np.empty(roll.shape + (3, 3))
    R[..., 0, 0] = cp * ct
    R[..., 0, 1] = cp * st * sf - sp * cf
    R[..., 0, 2] = cp * st * cf + sp * sf
    R[..., 1, 0] = sp * ct
    R[..., 1, 1] = sp * st * sf + cp * cf
    R[..., 1, 2] = sp * st * cf - cp * sf
    R[..., 2, 0] = -st
    R[..., 2, 1] = ct * sf
    R[..., 2, 2] = ct * cf
    return R


def rotation_derivatives(roll, pitch, yaw) -> np.ndarray:
    """dR/d(roll, pitch, yaw), shape (..., 3, 3, 3) with the angle index third from last."""
    roll, pitch, yaw = np.broadcast_arrays(*(np.asarray(a, float) for a in (roll, pitch, yaw)))
    cf, sf = np.cos(roll), np.sin(roll)
    ct, st = np.cos(pitch), np.sin(pitch)
    cp, sp = np.cos(yaw), np.sin(yaw)
    z = np.zeros_like(roll)
    d = np.empty(roll.shape + (3, 3, 3))
    # d/droll
    d[..., 0, 0, 0] = z
    d[..., 0, 0, 1] = cp * st * cf + sp * sf
    d[..., 0, 0, 2] = -cp * st * sf + sp * cf
    d[..., 0, 1, 0] = z
    d[..., 0, 1, 1] = sp * st * cf - cp * sf
    d[..., 0, 1, 2] = -sp * st * sf - cp * cf
    d[..., 0, 2, 0] = z
    d[..., 0, 2, 1] = ct * cf
    d[..., 0, 2, 2] = -ct * sf
    # d/dpitch
    d[..., 1, 0, 0] = -cp * st
    d[..., 1, 0, 1] = cp * ct * sf
    d[..., 1, 0, 2] = cp * ct * cf
    d[..., 1, 1, 0] = -sp * st
    d[..., 1, 1, 1] = sp * ct * sf
    d[..., 1, 1, 2] = sp * ct * cf
    d[..., 1, 2, 0] = -ct
    d[..., 1, 2, 1] = -st * sf
    d[..., 1, 2, 2] = -st * cf
    # d/dyaw
    d[..., 2, 0, 0] = -sp * ct
    d[..., 2, 0, 1] = -sp * st * sf - cp * cf
    d[..., 2, 0, 2] = -sp * st * cf + cp * sf
    d[..., 2, 1, 0] = cp * ct
    d[..., 2, 1, 1] = cp * st * sf - sp * cf
    d[..., 2, 1, 2] = cp * st * cf + sp * sf
    d[..., 2, 2, :] = 0.0
    return d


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
