"""The straightforward reference for the batched pose solver (test-only): scipy's bounded L-BFGS-B per frame
and per start, the fmincon analogue of Text S6."""
from __future__ import annotations

import numpy as np

from beerepro.physics.rotations import canonical_euler, euler_from_matrix, rotation_derivatives, rotation_matrix
from beerepro.physics.tracking import closed_form_rotation, necker_partner, spread_starts, view_matrix
from beerepro.physics.tracking.pose import check_inputs


def fit_orientations_loop(body_points, image, mask=None, *, view: str = "paper", loss: str = "squares",
                          centroid: str = "labelled", n_spread: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """The straightforward reference: scipy's bounded L-BFGS-B per frame and per start (fmincon's part).

    Same starts as :func:`fit_orientations` (offsets of a fitted centroid
    start at 0, unbounded); returns (canonical angles (F, 3), best cost (F,)).
    """
    from scipy.optimize import minimize

    P = view_matrix(view)
    S, r, m = check_inputs(body_points, image, mask)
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
