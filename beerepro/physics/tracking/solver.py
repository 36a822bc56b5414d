"""Eq. 49 solved for many frames at once: a batched Levenberg-Marquardt (IRLS for the unsquared loss)
from several starting rotations per frame: the closed form, its Necker partner and spread rotations."""
from __future__ import annotations

import itertools

import numpy as np

from ..rotations import euler_from_matrix, rotation_derivatives, rotation_matrix, wrap_angle
from .projection import closed_form_rotation, necker_partner, view_matrix

LOSSES = ("squares", "paper")


def spread_starts(n: int) -> np.ndarray:
    """``n`` (≤ 24) Euler triples spread over rotation space: the cube's rotation group, tilted off gimbal lock."""
    mats = []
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


def model(x, S, P):
    """Image of body points for parameters x (B, 3) angles or (B, 5) angles + image offset of the centroid."""
    R = rotation_matrix(x[:, 0], x[:, 1], x[:, 2])
    pred = np.swapaxes((P @ R) @ S.T, 1, 2)  # (B, n, 2)
    if x.shape[1] == 5:
        pred = pred + x[:, None, 3:5]
    return R, pred


def cost(e2, m, loss):
    """Eq. 49's objective per row from squared distances e2 (B, n) and mask m."""
    if loss == "squares":
        return np.sum(m * e2, axis=1)
    return np.sum(m * np.sqrt(e2), axis=1)


def jacobian(x, S, P):
    """d(image)/d(parameters), shape (B, n, 2, npar): the analytic derivative of eq. 49's model."""
    dR = rotation_derivatives(x[:, 0], x[:, 1], x[:, 2])  # (B,3,3,3)
    J = np.transpose((P @ dR) @ S.T, (0, 3, 2, 1))  # (B, n, 2, 3)
    if x.shape[1] == 5:
        Jt = np.broadcast_to(np.eye(2), J.shape[:2] + (2, 2))
        J = np.concatenate([J, Jt], axis=-1)
    return J


def levenberg_marquardt(angles, S, r, m, P, loss, max_iter=60, tol=1e-12):
    """Batched Levenberg-Marquardt (IRLS for the unsquared loss) from starting parameters (B, npar).

    Every row is its own problem; returns (parameters (B, npar), cost (B,)).
    """
    a = np.array(angles, float)
    B = len(a)
    lam = np.full(B, 1e-3)
    _, pred = model(a, S, P)
    e = pred - r
    e2 = np.sum(e * e, axis=-1)
    c = cost(e2, m, loss)
    scale2 = np.maximum(np.sum(m * np.sum(r * r, -1), 1) / np.maximum(m.sum(1), 1), 1e-300)
    active = np.ones(B, bool)
    npar = a.shape[1]
    eye = np.eye(npar)
    for _ in range(max_iter):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        aa, ee, mm = a[idx], e[idx], m[idx]
        J = jacobian(aa, S, P)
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
        _, pt = model(trial, S, P)
        et = pt - r[idx]
        e2t = np.sum(et * et, -1)
        ct = cost(e2t, mm, loss)
        better = ct < c[idx]
        gain = c[idx] - ct
        bi = idx[better]
        a[bi], e[bi], c[bi] = trial[better], et[better], ct[better]
        lam[bi] = np.maximum(lam[bi] / 3.0, 1e-12)
        lam[idx[~better]] *= 4.0
        small_step = np.max(np.abs(step), axis=1) < 1e-11
        converged = (better & (gain <= tol * np.maximum(c[idx], 1e-300))) | small_step | (lam[idx] > 1e10)
        active[idx[converged]] = False
    return a, c


def closed_form_starts(S, r, m, view: str, free: bool) -> list[np.ndarray]:
    """The closed-form Procrustes rotation and its Necker partner as Euler starts, each (F, 3)."""
    if free:  # centred on the labelled points' means: the centroid's offset is unknown
        rbar, sbar = _means(S, r, m)
        R0 = closed_form_rotation(S, r, m, view, centre=(rbar, sbar))
    else:
        R0 = closed_form_rotation(S, r, m, view)
    R1 = necker_partner(R0, S, m, view)
    return [euler_from_matrix(R0), euler_from_matrix(R1)]


def _means(S, r, m):
    w = m.astype(float)
    rbar = np.einsum("fn,fni->fi", w, r) / w.sum(1)[:, None]
    sbar = np.einsum("fn,ni->fi", w, S) / w.sum(1)[:, None]
    return rbar, sbar


def solve_from_starts(S, r, m, view: str, loss: str, free: bool, starts: list[np.ndarray]):
    """Run the solver from every start of every frame.

    ``starts`` is a list of k Euler arrays, each (F, 3) or (3,) (the same for
    every frame).  With ``free`` the centroid's image offset is fitted too and
    starts at the labelled points' mean residual.  Returns parameters
    (k, F, npar), the loss (k, F) and the sum of squared distances (k, F).
    """
    P = view_matrix(view)
    nf = len(r)
    k = len(starts)
    A0 = np.concatenate([np.broadcast_to(s, (nf, 3)) for s in starts], axis=0)
    if free:
        rbar, sbar = _means(S, r, m)
        A0 = np.concatenate([A0, np.zeros((len(A0), 2))], axis=1)
        # offset start: rbar - P R sbar for each start
        Rs = rotation_matrix(A0[:, 0], A0[:, 1], A0[:, 2])
        A0[:, 3:5] = np.tile(rbar, (k, 1)) - np.einsum("ij,bjk,bk->bi", P, Rs, np.tile(sbar, (k, 1)))
    rb = np.tile(r, (k, 1, 1))
    mb = np.tile(m, (k, 1))
    a, c = levenberg_marquardt(A0, S, rb, mb, P, loss)
    _, pred = model(a, S, P)
    sq = cost(np.sum((pred - rb) ** 2, -1), mb, "squares").reshape(k, nf)
    return a.reshape(k, nf, a.shape[1]), c.reshape(k, nf), sq
