"""How far to trust a frame's pose: best and alternative minima, label noise, Gauss-Newton standard errors,
and the per-frame status (``ok`` / ``ambiguous`` / ``degenerate``)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..rotations import canonical_euler, rotation_angle_between, rotation_matrix
from .solver import jacobian

STATUS = ("ok", "ambiguous", "degenerate")


def select_minima(a, c, sq, distinct_angle: float):
    """The best of k minima per frame and the best one more than ``distinct_angle`` away from it.

    a (k, F, npar), c (k, F) loss, sq (k, F) sum of squares.  Returns best
    parameters (F, npar), best loss and squares (F,), the alternative's angles
    (F, 3) and squares (F,), NaN where every minimum is the best one.
    """
    nf = a.shape[1]
    ib = np.argmin(c, axis=0)
    cols = np.arange(nf)
    bx = a[ib, cols]
    Rb = rotation_matrix(bx[:, 0], bx[:, 1], bx[:, 2])
    Ra = rotation_matrix(a[..., 0], a[..., 1], a[..., 2])
    far = rotation_angle_between(Ra, Rb[None]) > distinct_angle
    csq = np.where(far, sq, np.inf)
    ia = np.argmin(csq, axis=0)
    has = np.isfinite(csq[ia, cols])
    alt_a = np.full((nf, 3), np.nan)
    alt_sq = np.full(nf, np.nan)
    alt_a[has] = a[ia[has], cols[has], :3]
    alt_sq[has] = csq[ia[has], cols[has]]
    return bx, c[ib, cols], sq[ib, cols], alt_a, alt_sq


def gn_covariance(x, S, r, m, P, sigma2):
    """Gauss-Newton covariance σ² (JᵀJ)⁻¹ per frame; NaN where JᵀJ is singular."""
    J = jacobian(x, S, P)
    A = np.einsum("bn,bnik,bnil->bkl", m.astype(float), J, J)
    cov = np.full(A.shape, np.nan)
    ok = np.linalg.cond(A) < 1e12
    if ok.any():
        cov[ok] = np.linalg.inv(A[ok]) * sigma2[ok, None, None]
    return cov


def rotation_rank(R, S, m, P):
    """Relative smallest singular value of the image's response to small body rotations."""
    v = np.einsum("bij,nj->bni", R, S)  # rotated points, (B, n, 3)
    # d(P R s)/dω = -P [R s]x
    cx = np.zeros(v.shape + (3,))
    cx[..., 0, 1], cx[..., 0, 2] = v[..., 2], -v[..., 1]
    cx[..., 1, 0], cx[..., 1, 2] = -v[..., 2], v[..., 0]
    cx[..., 2, 0], cx[..., 2, 1] = v[..., 1], -v[..., 0]
    J = np.einsum("ij,bnjk->bnik", P, cx) * m[..., None, None]
    J = J.reshape(len(R), -1, 3)
    sv = np.linalg.svd(J, compute_uv=False)
    return sv[:, -1] / np.maximum(sv[:, 0], 1e-300)


@dataclass(frozen=True)
class Assessment:
    """Status and errors of every frame's best minimum (arrays over frames; angles canonical)."""

    x: np.ndarray              # (F, npar) best parameters, angles canonical
    stderr: np.ndarray         # (F, 3)
    covariance: np.ndarray     # (F, 3, 3)
    delta_chi2: np.ndarray     # (F,)
    chi2: np.ndarray           # (F,) best sum of squares over the noise used for the ambiguity test
    dof: np.ndarray            # (F,) 2 × observations - parameters
    degenerate: np.ndarray     # (F,) bool
    ambiguous: np.ndarray      # (F,) bool
    noise: float               # label noise per coordinate used for the ambiguity test [m]

    @property
    def status(self) -> np.ndarray:
        return np.where(self.degenerate, "degenerate", np.where(self.ambiguous, "ambiguous", "ok"))


def assess(best_x, best_sq, alt_sq, S, r, m, P, n: int, noise: float | None, ambiguity_chi2: float,
           degenerate_tol: float) -> Assessment:
    """Noise (given or pooled from the residuals), standard errors, Δχ² of the alternative and the status.

    ``S``, ``r``, ``m`` include the centroid row when it is fitted; the first
    ``n`` rows are the reference points.  ``best_x`` is not modified.
    """
    F, npar = best_x.shape
    nobs = m.sum(1)
    dof = 2 * nobs - npar
    ref2 = np.sum(m * np.sum(r * r, -1)) / max(m.sum(), 1)
    floor2 = (1e-4) ** 2 * ref2
    if noise is None:
        pooled = float(np.sum(best_sq) / max(np.sum(dof), 1))
        sigma2_amb = np.full(F, max(pooled, floor2))
        sigma2_se = np.where(dof > 0, best_sq / np.maximum(dof, 1), np.nan)
    else:
        sigma2_amb = np.full(F, max(float(noise) ** 2, floor2))
        sigma2_se = np.full(F, float(noise) ** 2)
    x = best_x.copy()
    x[:, :3] = canonical_euler(x[:, 0], x[:, 1], x[:, 2])
    cov = gn_covariance(x, S, r, m, P, sigma2_se)[:, :3, :3].copy()
    se = np.sqrt(np.einsum("bkk->bk", cov))
    dchi2 = (alt_sq - best_sq) / sigma2_amb
    Rb = rotation_matrix(x[:, 0], x[:, 1], x[:, 2])
    rank = rotation_rank(Rb, S[:n], m[:, :n], P)
    rc = r[:, :n] * m[:, :n, None]
    sv_img = np.linalg.svd(rc, compute_uv=False)  # (F, 2)
    collinear_img = sv_img[:, 1] < degenerate_tol * np.maximum(sv_img[:, 0], 1e-300)
    degenerate = (rank < degenerate_tol) | collinear_img
    ambiguous = ~degenerate & np.isfinite(dchi2) & (dchi2 < ambiguity_chi2)
    return Assessment(x, se, cov, dchi2, best_sq / sigma2_amb, dof, degenerate, ambiguous,
                      float(np.sqrt(sigma2_amb[0])) if F else float("nan"))


def misfit(chi2, dof, p: float) -> np.ndarray:
    """Frames whose χ² is beyond what the noise allows at an optimum (upper tail probability below ``p``).

    The χ²(dof) quantile by the Wilson-Hilferty cube-root normal approximation
    (within 2 % of the exact quantile at p = 1e-3 for dof ≥ 3, and closer for
    more; this is a screen, not a test statistic).
    """
    from statistics import NormalDist

    z = NormalDist().inv_cdf(1.0 - p)
    k = np.maximum(np.asarray(dof, float), 1.0)
    q = k * (1.0 - 2.0 / (9.0 * k) + z * np.sqrt(2.0 / (9.0 * k))) ** 3
    return np.asarray(chi2) > q
