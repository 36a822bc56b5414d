"""Rotations, frames, joint axes and point Jacobians of the 10-DOF model (Text S5.2, eqs. 14-26).

Everything is batched over a leading axis (states ``q`` of shape (B, 10)) and works on complex
input too, so that derivatives can be taken by the complex step (see inertia.py).

The Jacobians are derived, not transcribed: every coordinate of the model is either a translation
(columns e1, e2, e3 of eq. 14) or a rotation about a world axis a_j through a point o_j, so
  d x / d q_j = a_j x (x - o_j)        (velocity Jacobian column of any point x moved by q_j)
  d omega / d qdot_j = a_j             (angular-velocity Jacobian column)
with the axes
  phi:     R_psi R_theta e1  through the COM         theta: R_psi e2   through the COM
  psi:     e3                through the COM
  alpha_r: R_b e3            through the right pivot beta_r: R_b R_z(alpha_r) e2 through the right pivot
  alpha_l: R_b R_f e3        through the left pivot  beta_l: R_b R_f R_z(alpha_l) e2 through the left pivot.
Eqs. 22 and 25 print these columns as products such as R_psi R_theta S_e1 d_rb, which apply a
body-frame skew matrix to a world-frame vector (the correct column is S_(R_psi R_theta e1) d_rb =
R_psi R_theta S_e1 (R_psi R_theta)^T d_rb), and eqs. 25-26 call the left-wing flip R_cf where eqs. 17,
19 and 24 call it R_f.
"""
from __future__ import annotations

import numpy as np

from .params import RobotParams

NQ = 10
IX, IY, IZ, IPHI, ITHETA, IPSI, IAR, IBR, IAL, IBL = range(10)
# which coordinates move each rigid body (body, right wing, left wing)
MASK_BODY = np.array([1, 1, 1, 1, 1, 1, 0, 0, 0, 0], float)
MASK_RIGHT = np.array([1, 1, 1, 1, 1, 1, 1, 1, 0, 0], float)
MASK_LEFT = np.array([1, 1, 1, 1, 1, 1, 0, 0, 1, 1], float)
R_F = np.diag([-1.0, -1.0, 1.0])  # R_z(180 deg): left-wing frame flip (eq. 17)


def cross(a, b):
    """a x b over the last axis (broadcasting); cheaper than np.cross on small arrays."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


from ..rotations import body_rotation, euler_from_rotation, rot_x, rot_y, rot_z  # noqa: E402,F401


class Frames:
    """Rotations, pivots and joint axes at a batch of states (all world-frame)."""

    def __init__(self, q, P: RobotParams):
        q = np.atleast_2d(q)
        self.q = q
        phi, theta, psi = q[:, IPHI], q[:, ITHETA], q[:, IPSI]
        Rpsi = rot_z(psi)
        Rpt = Rpsi @ rot_y(theta)
        self.Rb = Rpt @ rot_x(phi)
        Raz_r = rot_z(q[:, IAR])
        Raz_l = rot_z(q[:, IAL])
        Rbr = self.Rb @ Raz_r                      # right wing after the stroke rotation
        Rbl = self.Rb @ R_F @ Raz_l                # left wing after the flip and stroke
        self.Rr = Rbr @ rot_y(q[:, IBR])           # eq. 21
        self.Rl = Rbl @ rot_y(q[:, IBL])           # eq. 24
        self.X = q[:, 0:3]
        pr_b = np.array([0.0, P.pivot_offset, P.pivot_height])
        pl_b = np.array([0.0, -P.pivot_offset, P.pivot_height])
        self.o_r = self.X + self.Rb @ pr_b
        self.o_l = self.X + self.Rb @ pl_b
        B = q.shape[0]
        A = np.zeros((B, NQ, 3), dtype=q.dtype)
        O = np.zeros((B, NQ, 3), dtype=q.dtype)
        A[:, IPHI] = Rpt[:, :, 0]
        A[:, ITHETA] = Rpsi[:, :, 1]
        A[:, IPSI, 2] = 1.0
        A[:, IAR] = self.Rb[:, :, 2]
        A[:, IBR] = Rbr[:, :, 1]
        A[:, IAL] = (self.Rb @ R_F)[:, :, 2]
        A[:, IBL] = Rbl[:, :, 1]
        for j in (IPHI, ITHETA, IPSI):
            O[:, j] = self.X
        O[:, IAR] = O[:, IBR] = self.o_r
        O[:, IAL] = O[:, IBL] = self.o_l
        self.A = A
        self.O = O

    def take(self, sl) -> "Frames":
        """The frames of a slice of the batch (no recomputation)."""
        out = object.__new__(Frames)
        for k in ("q", "Rb", "Rr", "Rl", "X", "o_r", "o_l", "A", "O"):
            setattr(out, k, getattr(self, k)[sl])
        return out

    def point_jacobian(self, x, mask):
        """Velocity Jacobians of points ``x`` (B, M, 3) attached to the body with coordinate ``mask``.

        Returns (B, M, 3, 10): translation columns are the identity, rotation columns a_j x (x - o_j).
        """
        rel = x[:, :, None, :] - self.O[:, None, :, :]              # (B, M, 10, 3)
        a = self.A[:, None]
        J = np.empty(rel.shape[:2] + (3, NQ), dtype=np.result_type(rel.dtype, a.dtype))
        J[..., 0, :] = (a[..., 1] * rel[..., 2] - a[..., 2] * rel[..., 1]) * mask
        J[..., 1, :] = (a[..., 2] * rel[..., 0] - a[..., 0] * rel[..., 2]) * mask
        J[..., 2, :] = (a[..., 0] * rel[..., 1] - a[..., 1] * rel[..., 0]) * mask
        J[..., 0:3] = np.eye(3)
        return J

    def angular_jacobian(self, mask):
        """Angular-velocity Jacobian (B, 3, 10) of the body with coordinate ``mask``."""
        J = np.swapaxes(self.A * mask[None, :, None], -1, -2).copy()
        return J
