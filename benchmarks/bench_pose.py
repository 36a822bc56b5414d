"""Text S6 tracking: the batched pose solver against a sound per-frame scipy baseline.

What is compared, and why it is fair:

* Baseline: ``scipy.optimize.least_squares`` (MINPACK Levenberg-Marquardt,
  ``method="lm"``) on one frame at a time, with the same analytic Jacobian of
  eq. 49 the batched solver uses, the same starts (closed form, its Necker
  partner, 8 spread rotations), the same stopping tolerance on the relative
  decrease of the cost (1e-12) and the best of the starts kept.  It solves
  exactly the batched solver's problem, the way one would without batching.
* Both sides run with BLAS pinned to one thread (``threadpoolctl``), so the
  ratio measures the algorithm and the batching, not how many cores OpenBLAS
  grabbed for 3x3 products.
* Rows 1-2: the same work on both sides (every start on every frame,
  ``spread="all"``).  Row 3: the batched solver's default, which runs the
  spread starts only on the frames the status test flags, against itself with
  every start; it prints how many frames got the spread starts and how far
  the angles moved.

The ratio is (time per frame of the baseline) / (time per frame of the batched solver), both measured here;
the baseline is timed on a subset of frames (it is slow).
"""
from __future__ import annotations

import time

import numpy as np

N_FRAMES = 2000
N_BASELINE = 40
TOL = 1e-12


def _frames(n, seed=0):
    from beerepro.physics import tracking
    from beerepro.synthetic import pose as sp

    geo = sp.robot_geometry().set_index("point")
    S = geo.loc[list(sp.LABELLED), ["x_m", "y_m", "z_m"]].to_numpy()
    t = np.arange(n) / sp.FRAME_RATE
    rng = np.random.default_rng(seed)
    img = tracking.project(sp.true_motion(t), S) + rng.normal(0, 1.5 * sp.SCALE_M_PER_PX, (n, len(S), 2))
    img -= rng.normal(0, 1.5 * sp.SCALE_M_PER_PX, (n, 1, 2))  # the labelled centroid is noisy too
    return S, img


def least_squares_per_frame(S, img, centroid="labelled", n_spread=8, view="paper"):
    """Eq. 49 frame by frame with scipy's least_squares and the analytic Jacobian; canonical angles (F, 3)."""
    from scipy.optimize import least_squares

    from beerepro.physics import rotations as rot
    from beerepro.physics import tracking

    P = tracking.view_matrix(view)
    free = centroid == "fitted"
    spread = tracking.spread_starts(n_spread)
    out = np.empty((len(img), 3))
    for f in range(len(img)):
        r = img[f]
        m = np.isfinite(r).all(1)
        Sf, rf = S[m], r[m]
        if free:
            Sf, rf = np.vstack([Sf, np.zeros(3)]), np.vstack([rf, np.zeros(2)])
            rbar, sbar = rf.mean(0)[None], Sf.mean(0)[None]
            R0 = tracking.closed_form_rotation(Sf, rf[None], np.ones((1, len(Sf)), bool), view, centre=(rbar, sbar))
        else:
            R0 = tracking.closed_form_rotation(Sf, rf[None], np.ones((1, len(Sf)), bool), view)
        R1 = tracking.necker_partner(R0, Sf, np.ones((1, len(Sf)), bool), view)
        starts = [rot.euler_from_matrix(R0)[0], rot.euler_from_matrix(R1)[0], *spread]

        def resid(x):
            e = Sf @ (P @ rot.rotation_matrix(x[0], x[1], x[2])).T - rf
            return (e + x[3:5] if free else e).ravel()

        def jac(x):
            J = np.einsum("ij,kjl,nl->nik", P, rot.rotation_derivatives(x[0], x[1], x[2]), Sf)
            if free:
                J = np.concatenate([J, np.broadcast_to(np.eye(2), (len(Sf), 2, 2))], axis=-1)
            return J.reshape(2 * len(Sf), -1)

        best = None
        for a0 in starts:
            x0 = np.concatenate([a0, rbar[0] - P @ rot.rotation_matrix(*a0) @ sbar[0]]) if free else np.array(a0)
            res = least_squares(resid, x0, jac=jac, method="lm", ftol=TOL, xtol=1e-11, gtol=TOL)
            if best is None or res.cost < best.cost:
                best = res
        out[f] = rot.canonical_euler(*best.x[:3])
    return out


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def main():
    import scipy.optimize  # noqa: F401  (imported before any timing)
    from threadpoolctl import threadpool_limits

    from beerepro.physics import tracking

    rows = []
    S, img = _frames(N_FRAMES)
    with threadpool_limits(1):
        for centroid in ("labelled", "fitted"):
            ref, t_ref = _timed(lambda: least_squares_per_frame(S, img[:N_BASELINE], centroid))
            fit, t_all = _timed(lambda: tracking.fit_orientations(S, img, centroid=centroid, spread="all"))
            per_ref, per_all = t_ref / N_BASELINE, t_all / N_FRAMES
            agree = np.abs(tracking.wrap_angle(fit.angles[:N_BASELINE] - ref)).max()
            rows.append((f"pose ({centroid}): least_squares / batched", per_ref / per_all,
                         f"per-frame scipy least_squares(lm, analytic J, ftol {TOL:g}) {per_ref * 1e3:.1f} ms/frame "
                         f"({N_BASELINE} frames) vs batched LM {per_all * 1e6:.0f} us/frame ({N_FRAMES} frames), "
                         f"both 10 starts per frame, 1 BLAS thread; max angle difference "
                         f"{np.degrees(agree):.1e} deg"))
        lazy, t_lazy = _timed(lambda: tracking.fit_orientations(S, img, centroid="fitted"))
        moved = np.abs(tracking.wrap_angle(lazy.angles - fit.angles)).max()
        same = int(np.all(lazy.status == fit.status))
        rows.append(("pose (fitted): all starts / flagged", t_all / t_lazy,
                     f"batched, every start on every frame {t_all:.2f} s vs spread starts on the "
                     f"{int(lazy.spread.sum())} of {N_FRAMES} flagged frames only {t_lazy:.2f} s; statuses "
                     f"{'identical' if same else 'DIFFER'}, max angle change {np.degrees(moved):.1e} deg"))
    return rows


if __name__ == "__main__":
    print(__doc__.split("\n\n")[0])
    for name, ratio, text in main():
        print(f"{name:<40} {ratio:8.1f}x  {text}")
