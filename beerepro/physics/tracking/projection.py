"""The camera of Text S6: views, eq. 51's image vectors, eq. 49's projection, the closed-form Procrustes
rotation and its Necker (mirror-tilt) partner.  SI arrays (metres, radians), vectorised over frames."""
from __future__ import annotations

import numpy as np

from ..rotations import rotation_matrix

VIEWS = {
    "paper": np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
    "side": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]),
}


def view_matrix(view: str) -> np.ndarray:
    """The 2x3 projection P of a named view (see :mod:`beerepro.physics.tracking`)."""
    try:
        return VIEWS[view]
    except KeyError:
        raise ValueError(f"unknown view {view!r}; known: {', '.join(VIEWS)}") from None


def view_rotation(P: np.ndarray) -> np.ndarray:
    """P completed to a proper rotation Q (rows: u, v, u x v = towards the camera)."""
    return np.vstack([P, np.cross(P[0], P[1])])


def image_vectors(pixels, centroid_px, scale: float) -> np.ndarray:
    """r = s (p - x_c) (eq. 51): pixels (..., n, 2), centroid (..., 2), scale in m/px -> metres."""
    if not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"the scale must be a positive length per pixel, got {scale!r}")
    return scale * (np.asarray(pixels, float) - np.asarray(centroid_px, float)[..., None, :])


def project(angles, body_points, view: str = "paper") -> np.ndarray:
    """Image vectors P R(φ, θ, ψ) s of body points (n, 3) for angles (..., 3); returns (..., n, 2)."""
    a = np.asarray(angles, float)
    R = rotation_matrix(a[..., 0], a[..., 1], a[..., 2])
    PR = view_matrix(view) @ R
    return np.einsum("...ij,nj->...ni", PR, np.asarray(body_points, float))


def closed_form_rotation(body_points, image, mask, view: str = "paper", centre=None) -> np.ndarray:
    """Orthographic Procrustes estimate of R for each frame, shape (F, 3, 3).

    The least-squares 2x3 map M0 from body points to image vectors is
    replaced by the nearest matrix with orthonormal rows (polar factor from the
    SVD); its rows are completed by their cross product and rotated back
    from the view.  ``image`` is (F, n, 2), ``mask`` (F, n) marks labelled points.
    ``centre=(rbar, sbar)`` ((F, 2) image and (F, 3) body means of the labelled
    points) fits the map to data centred on them, as for a fitted centroid.
    """
    S = np.asarray(body_points, float)
    if centre is None:
        r = np.where(mask[..., None], image, 0.0)
        A = np.einsum("fni,nj->fij", r, S)  # sum r s^T, (F, 2, 3)
        C = np.einsum("fn,ni,nj->fij", mask.astype(float), S, S)  # sum s s^T, (F, 3, 3)
    else:
        rbar, sbar = centre
        Sc = S[None] - sbar[:, None, :]
        rc = image - rbar[:, None, :]
        w = mask.astype(float)
        A = np.einsum("fn,fni,fnj->fij", w, rc, Sc)
        C = np.einsum("fn,fni,fnj->fij", w, Sc, Sc)
    M0 = A @ np.linalg.pinv(C, hermitian=True)
    U, _, Vt = np.linalg.svd(M0, full_matrices=False)  # (F,2,2), (F,2,3)
    M = U @ Vt
    QR = np.concatenate([M, np.cross(M[:, 0], M[:, 1])[:, None, :]], axis=1)
    Q = view_rotation(view_matrix(view))
    return np.einsum("ji,fjk->fik", Q, QR)


def necker_partner(R, body_points, mask, view: str = "paper") -> np.ndarray:
    """The mirror-tilt (Necker) partner of R for each frame: R' = Qᵀ D Q R H.

    H reflects the body across the best-fit plane (through the centroid) of
    the labelled points, D = diag(1, 1, -1) reflects depth along the view.  For
    exactly coplanar points R and R' give identical images, so an orthographic
    camera cannot tell them apart.
    """
    S = np.asarray(body_points, float)
    C = np.einsum("fn,ni,nj->fij", mask.astype(float), S, S)
    _, vec = np.linalg.eigh(C)
    nrm = vec[..., :, 0]  # smallest eigenvector: plane normal, (F, 3)
    H = np.eye(3) - 2.0 * nrm[:, :, None] * nrm[:, None, :]
    Q = view_rotation(view_matrix(view))
    QtDQ = Q.T @ np.diag([1.0, 1.0, -1.0]) @ Q
    return QtDQ @ R @ H
