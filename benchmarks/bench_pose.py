"""Text S6 tracking: the batched solver against the straightforward per-frame scipy loop.

Both solve eq. 49 from the same starts (closed form, its mirror, 8 spread
rotations) on the same noisy frames of the shipped robot model; the ratio is
(per-frame time of the loop) / (per-frame time of the batched solver), both
measured here.  The loop is timed on a subset of frames (it is slow); the
batched solver on a 10,000-frame video.
"""
from __future__ import annotations

import time

import numpy as np


def _frames(n, seed=0):
    from beerepro.physics import tracking
    from beerepro.synthetic import pose as sp

    geo = sp.robot_geometry().set_index("point")
    S = geo.loc[list(sp.LABELLED), ["x_m", "y_m", "z_m"]].to_numpy()
    t = np.arange(n) / sp.FRAME_RATE
    ang = sp.true_motion(t)
    rng = np.random.default_rng(seed)
    img = tracking.project(ang, S) + rng.normal(0, 1.5 * sp.SCALE_M_PER_PX, (n, len(S), 2))
    return S, img, ang


def main():
    from beerepro.physics import tracking

    rows = []
    S, img, _ = _frames(10_000)
    for centroid in ("labelled", "fitted"):
        n_loop = 30
        t0 = time.perf_counter()
        ref, _ = tracking.fit_orientations_loop(S, img[:n_loop], centroid=centroid)
        loop = (time.perf_counter() - t0) / n_loop
        t0 = time.perf_counter()
        fit = tracking.fit_orientations(S, img, centroid=centroid)
        batch_total = time.perf_counter() - t0
        batch = batch_total / len(img)
        agree = np.abs(tracking.wrap_angle(fit.angles[:n_loop] - ref)).max()
        rows.append((f"pose ({centroid} centroid): loop / batched", loop / batch,
                     f"loop {loop * 1e3:.1f} ms/frame ({n_loop} frames); batched {batch * 1e6:.0f} us/frame, "
                     f"10,000 frames in {batch_total:.1f} s; max angle difference {np.degrees(agree):.1e} deg"))
    return rows


if __name__ == "__main__":
    for name, ratio, text in main():
        print(f"{name:<45} {ratio:8.1f}x  {text}")
