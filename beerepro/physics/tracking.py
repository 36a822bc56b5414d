"""Body orientation from labelled video points (Text S6, eqs. 49-51; Fig. S11 E/F).

Conventions (the paper's, unless a caller asks otherwise):

* Euler angles roll φ, pitch θ, yaw ψ (radians) with ``R = R_ψ R_θ R_φ``
  (eq. 50): roll about x, then pitch about y, then yaw about z, each about the
  fixed axes, so ``R = Rz(ψ) Ry(θ) Rx(φ)``.  R maps body-frame vectors to the
  world (camera-aligned) frame.
* A body point's image is ``P R s`` where ``s`` is its displacement from the
  centre of mass in the body frame and ``P`` is a 2x3 matrix with orthonormal
  rows that says which world directions the image's u and v axes show
  (orthographic camera):

  ``view="paper"``  P = rows 1-2 of the identity: u along world x, v along
                    world y (eq. 49 literally, ``R_(1:2,:)``; a view along z).
  ``view="side"``   u along x, v along -z (a camera looking along y at the
                    aquarium's side wall with image v pointing down): the image
                    plane holds the pitch rotation.
* Image vectors ``r = s_px (p - x_c)`` (eq. 51): pixel coordinates minus the
  labelled centroid, times the length per pixel.  No axis is flipped.
* Eq. 49 as printed minimises the sum of *unsquared* distances
  (``loss="paper"``); ``loss="squares"`` minimises the sum of squared
  distances, which is the model behind the Gauss-Newton standard errors.
* Every rotation has two Euler triples inside -π..π; the one with |θ| ≤ π/2
  is returned (:func:`canonical_euler`).

Everything here is pure numerics on SI arrays (metres, radians), vectorised
over frames: ``fit_orientations`` solves thousands of frames at once with a
batched Levenberg-Marquardt; ``fit_orientations_loop`` is the straightforward
per-frame scipy loop (the fmincon analogue) kept as the reference.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

VIEWS = {
    "paper": np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
    "side": np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]),
}
LOSSES = ("squares", "paper")
STATUS = ("ok", "ambiguous", "degenerate")
CENTROID_MODES = ("labelled", "fitted")


def view_matrix(view: str) -> np.ndarray:
    """The 2x3 projection P of a named view (see the module docstring)."""
    try:
        return VIEWS[view]
    except KeyError:
        raise ValueError(f"unknown view {view!r}; known: {', '.join(VIEWS)}") from None


def _view_rotation(P: np.ndarray) -> np.ndarray:
    """P completed to a proper rotation Q (rows: u, v, u x v = towards the camera)."""
    return np.vstack([P, np.cross(P[0], P[1])])


# rotations (eq. 50) live in physics/rotations.py
from .rotations import (alternate_euler, canonical_euler, euler_from_matrix, rotation_angle_between,  # noqa: E402,F401
                        rotation_derivatives, rotation_matrix, wrap_angle)


# --------------------------------------------------------------------------- projection (eqs. 49, 51)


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


# --------------------------------------------------------------------------- closed-form start


def closed_form_rotation(body_points, image, mask, view: str = "paper") -> np.ndarray:
    """Orthographic Procrustes estimate of R for each frame, shape (F, 3, 3).

    The least-squares 2x3 map M0 from body points to image vectors is
    replaced by the nearest matrix with orthonormal rows (polar factor from the
    SVD); its rows are completed by their cross product and rotated back
    from the view.  ``image`` is (F, n, 2), ``mask`` (F, n) marks labelled points.
    """
    S = np.asarray(body_points, float)
    r = np.where(mask[..., None], image, 0.0)
    A = np.einsum("fni,nj->fij", r, S)  # sum r s^T, (F, 2, 3)
    C = np.einsum("fn,ni,nj->fij", mask.astype(float), S, S)  # sum s s^T, (F, 3, 3)
    M0 = A @ np.linalg.pinv(C, hermitian=True)
    U, _, Vt = np.linalg.svd(M0, full_matrices=False)  # (F,2,2), (F,2,3)
    M = U @ Vt
    m3 = np.cross(M[:, 0], M[:, 1])
    QR = np.concatenate([M, m3[:, None, :]], axis=1)
    Q = _view_rotation(view_matrix(view))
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
    Q = _view_rotation(view_matrix(view))
    QtDQ = Q.T @ np.diag([1.0, 1.0, -1.0]) @ Q
    return QtDQ @ R @ H


def spread_starts(n: int) -> np.ndarray:
    """``n`` (≤ 24) Euler triples spread over rotation space: the cube's rotation group, tilted off gimbal lock."""
    mats = []
    import itertools

    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1.0, -1.0), repeat=3):
            M = np.zeros((3, 3))
            for i, j in enumerate(perm):
                M[i, j] = signs[i]
            if np.linalg.det(M) > 0:
                mats.append(M)
    tilt = rotation_matrix(0.21, 0.17, 0.13)
    mats = np.array(mats) @ tilt
    e = euler_from_matrix(mats)
    # a fixed order that spreads the first few: sort by a golden-ratio hash of the index
    order = np.argsort((np.arange(len(e)) * 0.618034) % 1.0)
    return e[order][: max(0, min(int(n), len(e)))]


# --------------------------------------------------------------------------- batched solver


def _model(x, S, P):
    """Image of body points for parameters x (B, 3) angles or (B, 5) angles + image offset of the centroid."""
    R = rotation_matrix(x[:, 0], x[:, 1], x[:, 2])
    pred = np.swapaxes((P @ R) @ S.T, 1, 2)  # (B, n, 2)
    if x.shape[1] == 5:
        pred = pred + x[:, None, 3:5]
    return R, pred


def _cost(e2, m, loss):
    if loss == "squares":
        return np.sum(m * e2, axis=1)
    return np.sum(m * np.sqrt(e2), axis=1)


def _jacobian(x, S, P):
    dR = rotation_derivatives(x[:, 0], x[:, 1], x[:, 2])  # (B,3,3,3)
    J = np.transpose((P @ dR) @ S.T, (0, 3, 2, 1))  # (B, n, 2, 3)
    if x.shape[1] == 5:
        Jt = np.broadcast_to(np.eye(2), J.shape[:2] + (2, 2))
        J = np.concatenate([J, Jt], axis=-1)
    return J


def _lm(angles, S, r, m, P, loss, max_iter=60, tol=1e-12):
    """Batched Levenberg-Marquardt (IRLS for the unsquared loss) from starting angles (B, 3)."""
    a = np.array(angles, float)
    B = len(a)
    lam = np.full(B, 1e-3)
    _, pred = _model(a, S, P)
    e = pred - r
    e2 = np.sum(e * e, axis=-1)
    cost = _cost(e2, m, loss)
    scale2 = np.maximum(np.sum(m * np.sum(r * r, -1), 1) / np.maximum(m.sum(1), 1), 1e-300)
    active = np.ones(B, bool)
    npar = a.shape[1]
    eye = np.eye(npar)
    for _ in range(max_iter):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        aa, ee, mm = a[idx], e[idx], m[idx]
        J = _jacobian(aa, S, P)
        if loss == "squares":
            w = mm
        else:
            w = mm / np.sqrt(np.maximum(np.sum(ee * ee, -1), 1e-24 * scale2[idx, None]))
        Jf = J.reshape(len(idx), -1, npar)  # (b, 2n, p)
        Jw = Jf * np.repeat(w, 2, axis=1)[:, :, None]
        JwT = np.swapaxes(Jw, 1, 2)
        A = JwT @ Jf
        g = (JwT @ ee.reshape(len(idx), -1, 1))[..., 0]
        diag = np.einsum("bkk->bk", A)
        damp = lam[idx, None, None] * (diag[:, :, None] * eye + 1e-9 * scale2[idx, None, None] * eye)
        try:
            step = -np.linalg.solve(A + damp, g[..., None])[..., 0]
        except np.linalg.LinAlgError:
            step = -np.linalg.lstsq(A[0] + damp[0], g[0], rcond=None)[0][None]
        trial = aa + step
        trial[:, :3] = wrap_angle(trial[:, :3])
        _, pt = _model(trial, S, P)
        et = pt - r[idx]
        e2t = np.sum(et * et, -1)
        ct = _cost(e2t, mm, loss)
        better = ct < cost[idx]
        gain = cost[idx] - ct
        bi = idx[better]
        a[bi], e[bi], cost[bi] = trial[better], et[better], ct[better]
        lam[bi] = np.maximum(lam[bi] / 3.0, 1e-12)
        lam[idx[~better]] *= 4.0
        small_step = np.max(np.abs(step), axis=1) < 1e-11
        converged = (better & (gain <= tol * np.maximum(cost[idx], 1e-300))) | small_step | (lam[idx] > 1e10)
        active[idx[converged]] = False
    return a, cost


@dataclass
class PoseFit:
    """Per-frame orientations and how far to trust them (arrays over frames, SI units).

    angles (F,3) roll, pitch, yaw [rad], canonical (|pitch| ≤ π/2), NaN when degenerate;
    stderr (F,3) [rad] Gauss-Newton standard errors; covariance (F,3,3);
    rms_residual (F,) [m] root mean square image distance at the optimum;
    status (F,) ``ok`` / ``ambiguous`` / ``degenerate``; alt_angles, alt_rms_residual:
    the best clearly different local minimum (usually the Necker mirror), NaN if none;
    delta_chi2: its extra χ² over the best; n_points: labelled reference points per frame.
    """

    angles: np.ndarray
    stderr: np.ndarray
    covariance: np.ndarray
    rms_residual: np.ndarray
    cost: np.ndarray
    status: np.ndarray
    alt_angles: np.ndarray
    alt_rms_residual: np.ndarray
    delta_chi2: np.ndarray
    n_points: np.ndarray
    noise: float
    loss: str = "squares"
    view: str = "paper"
    centroid: str = "labelled"
    offset: np.ndarray | None = None  # (F, 2) [m] fitted image offset of the centroid (zeros when labelled)


def _check_inputs(body_points, image, mask):
    S = np.asarray(body_points, float)
    r = np.asarray(image, float)
    if S.ndim != 2 or S.shape[1] != 3:
        raise ValueError("body points must be an (n, 3) array")
    if r.ndim == 2:
        r = r[None]
    if r.shape[1:] != (S.shape[0], 2):
        raise ValueError(f"image points must be (frames, {S.shape[0]}, 2), got {r.shape}")
    m = np.isfinite(r).all(-1) if mask is None else np.asarray(mask, bool).copy()
    if m.ndim == 1:
        m = m[None]
    m &= np.isfinite(r).all(-1)
    if not np.isfinite(S).all():
        raise ValueError("body points contain NaN or infinite values")
    few = m.sum(1) < 3
    if few.any():
        f = int(np.flatnonzero(few)[0])
        raise ValueError(f"frame index {f} has {int(m[f].sum())} usable reference point(s); at least 3 are needed "
                         "to fix three angles")
    return S, np.where(m[..., None], r, 0.0), m


def _gn_covariance(angles, S, r, m, P, sigma2):
    J = _jacobian(angles, S, P)
    A = np.einsum("bn,bnik,bnil->bkl", m.astype(float), J, J)
    cov = np.full(A.shape, np.nan)
    ok = np.linalg.cond(A) < 1e12
    if ok.any():
        cov[ok] = np.linalg.inv(A[ok]) * sigma2[ok, None, None]
    return cov


def _rotation_rank(R, S, m, P):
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


def fit_orientations(body_points, image, mask=None, *, view: str = "paper", loss: str = "squares",
                     centroid: str = "labelled", noise: float | None = None, n_spread: int = 8,
                     ambiguity_chi2: float = 9.0, distinct_angle: float = np.radians(5.0),
                     degenerate_tol: float = 1e-3, chunk: int = 4096) -> PoseFit:
    """Solve eq. 49 for every frame at once.

    body_points (n, 3) [m]: s_i; image (F, n, 2) [m]: r_i of eq. 51 (NaN where
    a point is not labelled); mask (F, n) optional.

    ``centroid="labelled"`` is the paper's method: x_c is taken as exact and
    only the three angles are fitted.  ``centroid="fitted"`` treats the
    labelled centroid as one more noisy observation (a point with s = 0) and
    fits the centroid's image position as well (two more parameters, same
    degrees of freedom 2n - 3): labelling noise on x_c then no longer tilts the
    solution, and the standard errors account for it.

    Starts: the closed-form Procrustes estimate, its Necker partner and
    ``n_spread`` spread rotations; the best minimum is kept.  ``noise`` [m] is
    the image noise per coordinate; None estimates it from the residuals
    (pooled over frames for the ambiguity test, per frame for the standard
    errors).  A frame is ``ambiguous`` when a minimum more than
    ``distinct_angle`` away fits within Δχ² < ``ambiguity_chi2``,
    ``degenerate`` when some small rotation leaves the image unchanged (the
    labelled points are collinear with the centroid) or the labelled image
    points are collinear.
    """
    if loss not in LOSSES:
        raise ValueError(f"unknown loss {loss!r}; known: {', '.join(LOSSES)}")
    if centroid not in CENTROID_MODES:
        raise ValueError(f"unknown centroid mode {centroid!r}; known: {', '.join(CENTROID_MODES)}")
    P = view_matrix(view)
    S, r, m = _check_inputs(body_points, image, mask)
    F, n = len(r), len(S)
    free = centroid == "fitted"
    if free:  # the centroid as an observed point at s = 0, image 0 (eq. 51), with a fitted offset
        S = np.vstack([S, np.zeros(3)])
        r = np.concatenate([r, np.zeros((F, 1, 2))], axis=1)
        m = np.concatenate([m, np.ones((F, 1), bool)], axis=1)
    npar = 5 if free else 3
    starts_fixed = spread_starts(n_spread)
    best_x = np.empty((F, npar))
    best_c = np.empty(F)
    alt_a = np.full((F, 3), np.nan)
    alt_sq = np.full(F, np.nan)
    best_sq = np.empty(F)
    for lo in range(0, F, chunk):
        sl = slice(lo, min(F, lo + chunk))
        rr, mm = r[sl], m[sl]
        nf = len(rr)
        if free:  # start the offset at the mean residual of the closed form on centred data
            w = mm.astype(float)
            rbar = np.einsum("fn,fni->fi", w, rr) / w.sum(1)[:, None]
            sbar = np.einsum("fn,ni->fi", w, S) / w.sum(1)[:, None]
            R0 = _closed_form_centred(S, rr, mm, view, rbar, sbar)
        else:
            R0 = closed_form_rotation(S, rr, mm, view)
        R1 = necker_partner(R0, S, mm, view)
        st = [euler_from_matrix(R0), euler_from_matrix(R1)]
        st += [np.broadcast_to(s, (nf, 3)) for s in starts_fixed]
        k = len(st)
        A0 = np.concatenate(st, axis=0)
        if free:
            A0 = np.concatenate([A0, np.zeros((len(A0), 2))], axis=1)
            # offset start: rbar - P R sbar for each start
            Rs = rotation_matrix(A0[:, 0], A0[:, 1], A0[:, 2])
            A0[:, 3:5] = np.tile(rbar, (k, 1)) - np.einsum("ij,bjk,bk->bi", P, Rs, np.tile(sbar, (k, 1)))
        rb = np.tile(rr, (k, 1, 1))
        mb = np.tile(mm, (k, 1))
        a, c = _lm(A0, S, rb, mb, P, loss)
        _, pred = _model(a, S, P)
        sq = _cost(np.sum((pred - rb) ** 2, -1), mb, "squares").reshape(k, nf)
        a = a.reshape(k, nf, npar)
        c = c.reshape(k, nf)
        ib = np.argmin(c, axis=0)
        cols = np.arange(nf)
        bx = a[ib, cols]
        best_x[sl], best_c[sl], best_sq[sl] = bx, c[ib, cols], sq[ib, cols]
        Rb = rotation_matrix(bx[:, 0], bx[:, 1], bx[:, 2])
        Ra = rotation_matrix(a[..., 0], a[..., 1], a[..., 2])
        far = rotation_angle_between(Ra, Rb[None]) > distinct_angle
        csq = np.where(far, sq, np.inf)
        ia = np.argmin(csq, axis=0)
        has = np.isfinite(csq[ia, cols])
        alt_a[lo + np.flatnonzero(has)] = a[ia[has], cols[has], :3]
        alt_sq[lo + np.flatnonzero(has)] = csq[ia[has], cols[has]]
    npts = m[:, :n].sum(1)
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
    best_x[:, :3] = canonical_euler(best_x[:, 0], best_x[:, 1], best_x[:, 2])
    cov_full = _gn_covariance(best_x, S, r, m, P, sigma2_se)
    cov = cov_full[:, :3, :3].copy()
    se = np.sqrt(np.einsum("bkk->bk", cov))
    dchi2 = (alt_sq - best_sq) / sigma2_amb
    Rb = rotation_matrix(best_x[:, 0], best_x[:, 1], best_x[:, 2])
    rank = _rotation_rank(Rb, S[:n], m[:, :n], P)
    rc = r[:, :n] * m[:, :n, None]
    sv_img = np.linalg.svd(rc, compute_uv=False)  # (F, 2)
    collinear_img = sv_img[:, 1] < degenerate_tol * np.maximum(sv_img[:, 0], 1e-300)
    degenerate = (rank < degenerate_tol) | collinear_img
    ambiguous = ~degenerate & np.isfinite(dchi2) & (dchi2 < ambiguity_chi2)
    status = np.where(degenerate, "degenerate", np.where(ambiguous, "ambiguous", "ok"))
    angles = best_x[:, :3].copy()
    offset = best_x[:, 3:5].copy() if free else np.zeros((F, 2))
    alt = canonical_euler(alt_a[:, 0], alt_a[:, 1], alt_a[:, 2])
    angles[degenerate] = np.nan
    se[degenerate] = np.nan
    cov[degenerate] = np.nan
    rms = np.sqrt(best_sq / nobs)
    alt_rms = np.sqrt(alt_sq / nobs)
    return PoseFit(angles, se, cov, rms, best_c, status, alt, alt_rms, dchi2, npts,
                   float(np.sqrt(sigma2_amb[0])) if F else float("nan"), loss, view, centroid, offset)


def _closed_form_centred(S, r, m, view, rbar, sbar):
    """Procrustes on data centred on the labelled points' means (for a fitted centroid)."""
    Sc = S[None] - sbar[:, None, :]
    rc = r - rbar[:, None, :]
    w = m.astype(float)
    A = np.einsum("fn,fni,fnj->fij", w, rc, Sc)
    C = np.einsum("fn,fni,fnj->fij", w, Sc, Sc)
    M0 = A @ np.linalg.pinv(C, hermitian=True)
    U, _, Vt = np.linalg.svd(M0, full_matrices=False)
    M = U @ Vt
    QR = np.concatenate([M, np.cross(M[:, 0], M[:, 1])[:, None, :]], axis=1)
    Q = _view_rotation(view_matrix(view))
    return np.einsum("ji,fjk->fik", Q, QR)


def fit_orientations_loop(body_points, image, mask=None, *, view: str = "paper", loss: str = "squares",
                          centroid: str = "labelled", n_spread: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """The straightforward reference: scipy's bounded L-BFGS-B per frame and per start (fmincon's part).

    Same starts as :func:`fit_orientations` (offsets of a fitted centroid
    start at 0, unbounded); returns (canonical angles (F, 3), best cost (F,)).
    """
    from scipy.optimize import minimize

    P = view_matrix(view)
    S, r, m = _check_inputs(body_points, image, mask)
    free = centroid == "fitted"
    out = np.empty((len(r), 3))
    costs = np.empty(len(r))
    fixed = spread_starts(n_spread)
    bounds = [(-np.pi, np.pi)] * 3 + ([(None, None)] * 2 if free else [])
    for f in range(len(r)):
        rf, mf = r[f], m[f]
        Ss, rs = S[mf], rf[mf]
        if free:
            Ss, rs = np.vstack([Ss, np.zeros(3)]), np.vstack([rs, np.zeros(2)])
        R0 = closed_form_rotation(S, rf[None], mf[None], view)
        R1 = necker_partner(R0, S, mf[None], view)
        starts = [euler_from_matrix(R0)[0], euler_from_matrix(R1)[0], *fixed]
        if free:
            starts = [np.concatenate([s, [0.0, 0.0]]) for s in starts]

        def fun(x):
            R = rotation_matrix(x[0], x[1], x[2])
            e = Ss @ (P @ R).T - rs
            if free:
                e = e + x[3:5]
            d2 = np.sum(e * e, 1)
            if loss == "squares":
                dR = rotation_derivatives(x[0], x[1], x[2])
                J = np.einsum("ij,kjl,nl->nik", P, dR, Ss)
                g = 2.0 * np.einsum("nik,ni->k", J, e)
                if free:
                    g = np.concatenate([g, 2.0 * e.sum(0)])
                return float(d2.sum()), g
            return float(np.sqrt(d2).sum()), None

        best = None
        for x0 in starts:
            if loss == "squares":
                res = minimize(fun, x0, jac=True, method="L-BFGS-B", bounds=bounds,
                               options={"ftol": 1e-15, "gtol": 1e-14, "maxiter": 500})
            else:
                res = minimize(lambda x: fun(x)[0], x0, method="L-BFGS-B", bounds=bounds,
                               options={"ftol": 1e-15, "gtol": 1e-12, "maxiter": 500})
            if best is None or res.fun < best.fun:
                best = res
        out[f] = canonical_euler(*best.x[:3])
        costs[f] = best.fun
    return out, costs


# --------------------------------------------------------------------------- pitch amplitude and scale


def pitch_amplitude_extremes(pitch, stderr) -> dict:
    """The paper's method (Text S6): the two frames of extreme pitch; amplitude = half their difference.

    pitch, stderr [rad] over usable frames.  Returns indices, amplitude and its
    standard error (the two frames' errors added in quadrature, halved).
    """
    pitch = np.asarray(pitch, float)
    stderr = np.asarray(stderr, float)
    ok = np.isfinite(pitch)
    if ok.sum() < 2:
        raise ValueError("need at least two frames with a pitch to take an amplitude")
    idx = np.flatnonzero(ok)
    i_max = int(idx[np.argmax(pitch[ok])])
    i_min = int(idx[np.argmin(pitch[ok])])
    amp = 0.5 * (pitch[i_max] - pitch[i_min])
    se = 0.5 * float(np.hypot(stderr[i_max], stderr[i_min]))
    return {"i_max": i_max, "i_min": i_min, "amplitude": float(amp), "stderr": se,
            "pitch_max": float(pitch[i_max]), "pitch_min": float(pitch[i_min])}


def periodic_pitch_fit(t, pitch, frequency: float, stderr=None, refine: bool = True) -> dict:
    """Fit θ(t) = θ0 + a cos ωt + b sin ωt by weighted least squares; amplitude √(a² + b²).

    Half the peak-to-peak of the fitted sinusoid: less biased by labelling
    noise than the two extreme frames.  With ``refine`` the frequency is
    refined by a grid scan within ±15 % of ``frequency`` [Hz] (best weighted
    residual).  Standard error of the amplitude by the delta method from the
    least-squares covariance scaled by the residual.
    """
    t = np.asarray(t, float)
    y = np.asarray(pitch, float)
    ok = np.isfinite(t) & np.isfinite(y)
    w = np.ones_like(y) if stderr is None else 1.0 / np.maximum(np.asarray(stderr, float), 1e-12) ** 2
    ok &= np.isfinite(w)
    t, y, w = t[ok], y[ok], w[ok]
    if len(t) < 5:
        raise ValueError("need at least 5 frames for a periodic fit")

    def solve(freq):
        om = 2 * np.pi * freq
        X = np.column_stack([np.ones_like(t), np.cos(om * t), np.sin(om * t)])
        sw = np.sqrt(w)
        beta, *_ = np.linalg.lstsq(X * sw[:, None], y * sw, rcond=None)
        res = y - X @ beta
        return float(np.sum(w * res ** 2)), beta, X, res

    f = float(frequency)
    if refine:
        grid = np.linspace(0.85 * f, 1.15 * f, 301)
        f = float(grid[int(np.argmin([solve(g)[0] for g in grid]))])
    chi2, beta, X, res = solve(f)
    dof = len(t) - 3
    cov = np.linalg.inv((X * w[:, None]).T @ X) * (chi2 / dof if dof > 0 else np.nan)
    a, b = beta[1], beta[2]
    amp = float(np.hypot(a, b))
    gvec = np.array([0.0, a / amp, b / amp]) if amp > 0 else np.array([0.0, 1.0, 0.0])
    se = float(np.sqrt(gvec @ cov @ gvec))
    return {"amplitude": amp, "stderr": se, "mean": float(beta[0]), "mean_stderr": float(np.sqrt(cov[0, 0])),
            "frequency": f, "phase": float(np.arctan2(-b, a)), "rms_residual": float(np.sqrt(np.mean(res ** 2))),
            "n": int(len(t))}


def scale_from_points(p_a, p_b, known_length: float) -> dict:
    """Length per pixel from two points a known distance apart, one pair per frame (eq. 51's s).

    p_a, p_b (F, 2) pixels; known_length [m].  The scale is known_length over
    the mean pixel distance; its standard error from the spread over frames.
    """
    if not (np.isfinite(known_length) and known_length > 0):
        raise ValueError("the known length must be positive")
    d = np.hypot(*(np.asarray(p_b, float) - np.asarray(p_a, float)).T)
    d = np.atleast_1d(d)
    if np.any(d <= 0):
        raise ValueError("the two points coincide in a frame; they must be apart to give a scale")
    mean = float(d.mean())
    sd_mean = float(d.std(ddof=1) / np.sqrt(len(d))) if len(d) > 1 else float("nan")
    s = known_length / mean
    return {"scale": s, "stderr": s * sd_mean / mean, "distance_px": d, "mean_distance_px": mean}
