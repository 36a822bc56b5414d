"""Eq. 49 for every frame of a sequence: starts, the batched solve, and what to trust (:class:`PoseFit`)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..rotations import canonical_euler
from .projection import view_matrix
from .solver import LOSSES, closed_form_starts, solve_from_starts, spread_starts
from .uncertainty import assess, misfit, select_minima

CENTROID_MODES = ("labelled", "fitted")
SPREAD_MODES = ("flagged", "all")


@dataclass
class PoseFit:
    """Per-frame orientations and how far to trust them (arrays over frames, SI units).

    angles (F,3) roll, pitch, yaw [rad], canonical (|pitch| ≤ π/2), NaN when degenerate;
    stderr (F,3) [rad] Gauss-Newton standard errors; covariance (F,3,3);
    rms_residual (F,) [m] root mean square image distance at the optimum;
    status (F,) ``ok`` / ``ambiguous`` / ``degenerate``; alt_angles, alt_rms_residual:
    the best clearly different local minimum (usually the Necker mirror), NaN if none;
    delta_chi2: its extra χ² over the best; n_points: labelled reference points per frame;
    spread (F,) bool: the frames that were also solved from the spread starts.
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
    spread: np.ndarray | None = None


def check_inputs(body_points, image, mask):
    """Body points (n, 3), image vectors (F, n, 2) zeroed where unlabelled, and the mask (F, n)."""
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


def _solve_chunks(S, r, m, view, loss, free, spread, chunk, with_closed_form=True):
    """Every start of every frame, chunk by chunk: (k, F, npar), (k, F), (k, F)."""
    parts = []
    for lo in range(0, len(r), chunk):
        sl = slice(lo, min(len(r), lo + chunk))
        st = closed_form_starts(S, r[sl], m[sl], view, free) if with_closed_form else []
        parts.append(solve_from_starts(S, r[sl], m[sl], view, loss, free, st + list(spread)))
    return tuple(np.concatenate(p, axis=1) for p in zip(*parts))


def fit_orientations(body_points, image, mask=None, *, view: str = "paper", loss: str = "squares",
                     centroid: str = "labelled", noise: float | None = None, n_spread: int = 8,
                     ambiguity_chi2: float = 9.0, distinct_angle: float = np.radians(5.0),
                     degenerate_tol: float = 1e-3, chunk: int = 4096, spread: str = "flagged",
                     misfit_p: float = 1e-3) -> PoseFit:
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
    ``n_spread`` spread rotations; the best minimum is kept.  With
    ``spread="flagged"`` (for the squares loss; the unsquared one's IRLS stops
    too loosely for that and always runs every start) every frame is first solved from the closed form and
    its partner only, and the spread starts are run only for the frames that
    need them: those the status test calls ambiguous or degenerate, and those
    whose χ² is improbably large for an optimum (upper tail < ``misfit_p``),
    i.e. where a better minimum may have been missed.  ``spread="all"`` runs
    every start on every frame.  The two agree on the angles (to the solver's
    tolerance) and the status; with ``flagged`` a frame's ``alt_*`` comes from
    the closed-form pair unless it was flagged.

    ``noise`` [m] is the image noise per coordinate; None estimates it from
    the residuals (pooled over frames for the ambiguity test, per frame for
    the standard errors).  A frame is ``ambiguous`` when a minimum more than
    ``distinct_angle`` away fits within Δχ² < ``ambiguity_chi2``,
    ``degenerate`` when some small rotation leaves the image unchanged (the
    labelled points are collinear with the centroid) or the labelled image
    points are collinear.
    """
    if loss not in LOSSES:
        raise ValueError(f"unknown loss {loss!r}; known: {', '.join(LOSSES)}")
    if centroid not in CENTROID_MODES:
        raise ValueError(f"unknown centroid mode {centroid!r}; known: {', '.join(CENTROID_MODES)}")
    if spread not in SPREAD_MODES:
        raise ValueError(f"unknown spread mode {spread!r}; known: {', '.join(SPREAD_MODES)}")
    P = view_matrix(view)
    S, r, m = check_inputs(body_points, image, mask)
    F, n = len(r), len(S)
    free = centroid == "fitted"
    if free:  # the centroid as an observed point at s = 0, image 0 (eq. 51), with a fitted offset
        S = np.vstack([S, np.zeros(3)])
        r = np.concatenate([r, np.zeros((F, 1, 2))], axis=1)
        m = np.concatenate([m, np.ones((F, 1), bool)], axis=1)
    starts = spread_starts(n_spread)
    # the unsquared loss's IRLS stops too loosely for the starts to be interchangeable: it always runs them all
    lazy = spread == "flagged" and loss == "squares" and len(starts) > 0
    todo = np.zeros(F, bool) if lazy else np.ones(F, bool)
    a, c, sq = _solve_chunks(S, r, m, view, loss, free, [] if lazy else starts, chunk)

    best = select_minima(a, c, sq, distinct_angle)
    ev = assess(best[0], best[2], best[4], S, r, m, P, n, noise, ambiguity_chi2, degenerate_tol)
    if lazy:
        todo = ev.degenerate | ev.ambiguous | misfit(ev.chi2, ev.dof, misfit_p)
        if todo.any():  # the flagged frames again, from the spread starts; keep their best and alternative
            ix = np.flatnonzero(todo)
            a2, c2, sq2 = _solve_chunks(S, r[ix], m[ix], view, loss, free, starts, chunk, with_closed_form=False)
            again = select_minima(np.concatenate([a[:, ix], a2]), np.concatenate([c[:, ix], c2]),
                                  np.concatenate([sq[:, ix], sq2]), distinct_angle)
            for whole, part in zip(best, again):
                whole[ix] = part
            ev = assess(best[0], best[2], best[4], S, r, m, P, n, noise, ambiguity_chi2, degenerate_tol)
    best_x, best_c, best_sq, alt_a, alt_sq = best
    x = ev.x
    angles = x[:, :3].copy()
    offset = x[:, 3:5].copy() if free else np.zeros((F, 2))
    alt = canonical_euler(alt_a[:, 0], alt_a[:, 1], alt_a[:, 2])
    se, cov = ev.stderr.copy(), ev.covariance.copy()
    angles[ev.degenerate] = np.nan
    se[ev.degenerate] = np.nan
    cov[ev.degenerate] = np.nan
    nobs = m.sum(1)
    rms = np.sqrt(best_sq / nobs)
    alt_rms = np.sqrt(alt_sq / nobs)
    return PoseFit(angles, se, cov, rms, best_c, ev.status, alt, alt_rms, ev.delta_chi2, m[:, :n].sum(1),
                   ev.noise, loss, view, centroid, offset, todo.copy())
