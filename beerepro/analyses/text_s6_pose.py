"""Text S6, eqs. 49-51, Fig. S11 E/F: roll, pitch and yaw per frame from labelled video points (``pose``).

Input files (see docs/tracking.md), read and checked by :mod:`.text_s6_labels`:

* ``labels``: ``frame, point, u_px, v_px``, one row per labelled point and
  frame; the point named ``centroid`` is x_c of eq. 51 and must be in every frame.
* ``geometry``: ``point, x_m, y_m, z_m``: each reference point's displacement
  s_i from the centre of mass in the body frame; an optional ``connect_to``
  column (``;``-separated names) only says which segments to draw.

Conventions are the paper's (eq. 50, R = R_ψ R_θ R_φ; eq. 51, no axis
flipped; ``view=paper`` takes the image axes as rows 1-2 of R), see
:mod:`beerepro.physics.tracking`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..params import text
from ..physics import tracking
from ..plots import text_s6_pose as _figures  # noqa: F401  (registers the figures)
from .text_s6_labels import GEOMETRY, LABELS, check_frame_images, check_image_pattern, read_pose_data, segments


@dataclass(frozen=True)
class PoseExperimentParams(tracking.PoseParams):
    frame_image: str = text("PNG of a frame to draw the fit over: a path pattern with {frame} (e.g. "
                            "'frames/f{frame:05d}.png', relative to the labels file), or 'none'")


#: where the spread starts run: "flagged" frames only (quicker; the angles move by < 1e-7° from running them
#: everywhere), or "all" frames
SPREAD = "flagged"

POSE_ANGLES = ("roll_deg", "pitch_deg", "yaw_deg", "roll_stderr_deg", "pitch_stderr_deg", "yaw_stderr_deg",
               "alt_roll_deg", "alt_pitch_deg", "alt_yaw_deg")
AMPLITUDE_COLUMNS = ["method", "amplitude_deg", "stderr_deg", "frame_a", "frame_b", "pitch_a_deg", "pitch_b_deg",
                     "n_frames", "frequency_hz", "mean_pitch_deg", "fit_rms_residual_deg"]


#: singular values below this share of the geometry's size count as zero: points in a line or on one spot
RANK_TOLERANCE = 1e-9


def _why_degenerate(data) -> str:
    """What makes every frame of ``data`` unsolvable, as far as the files show it."""
    geo = np.asarray(data.body_points, float)
    size = max(float(np.abs(geo).max(initial=0.0)), np.finfo(float).tiny)
    rank = np.linalg.matrix_rank(geo - geo.mean(axis=0), tol=RANK_TOLERANCE * size)
    if rank < 2:
        return ("the geometry's reference points coincide" if rank == 0 else
                "the geometry's reference points lie on one line") + ", which fixes no rotation about that line"
    px = np.asarray(data.pixels, float)
    spread = np.nanmax(np.nanmax(px, axis=1) - np.nanmin(px, axis=1), axis=-1)
    if np.all(~(spread > 0)):
        return "every frame labels all its points at one pixel"
    return "the labelled points do not constrain the rotation (too few, or in a line in the image)"


@analysis("pose", params=PoseExperimentParams, inputs={
    "labels": LABELS,
    "geometry": GEOMETRY,
})
def pose(ctx) -> Result:
    """Per-frame roll, pitch, yaw by eq. 49 (multi-start, bounded), errors, status, pitch amplitude."""
    p: PoseExperimentParams = ctx.params
    basis = ctx.basis("labels")
    check_image_pattern(p.frame_image)  # before the fit: a bad pattern costs nothing
    data, geo = read_pose_data(ctx)
    sol = tracking.solve(p, data, spread=SPREAD)
    if sol.counts["degenerate"] == len(data.frames):
        raise ctx.data_error("labels", f"no frame can be solved: all {len(data.frames)} are degenerate (a small "
                             f"rotation leaves the image unchanged), because {_why_degenerate(data)}", key="point")
    fit, frames, cen, scale = sol.fit, data.frames, data.centroid_px, p.scale
    res = Result()
    res.add_table("pose", pd.DataFrame({
        "frame": frames, "time_s": sol.time, "centroid_u_px": cen[:, 0], "centroid_v_px": cen[:, 1],
        "centroid_fit_u_px": sol.centroid_fit_px[:, 0], "centroid_fit_v_px": sol.centroid_fit_px[:, 1],
        "roll_deg": fit.angles[:, 0], "pitch_deg": fit.angles[:, 1], "yaw_deg": fit.angles[:, 2],
        "rms_residual_m": fit.rms_residual, "rms_residual_px": fit.rms_residual / scale,
        "roll_stderr_deg": fit.stderr[:, 0], "pitch_stderr_deg": fit.stderr[:, 1],
        "yaw_stderr_deg": fit.stderr[:, 2], "status": fit.status, "n_points": fit.n_points,
        "alt_roll_deg": fit.alt_angles[:, 0], "alt_pitch_deg": fit.alt_angles[:, 1],
        "alt_yaw_deg": fit.alt_angles[:, 2], "alt_rms_residual_m": fit.alt_rms_residual,
        "delta_chi2": fit.delta_chi2,
    }), units={c: "deg" for c in POSE_ANGLES})
    pr = pd.DataFrame({"point": list(data.names), "n_frames": sol.point_frames, "rms_residual_px": sol.point_rms_px})
    res.add_table("point_residuals", pr[pr["n_frames"] > 0])
    for s, n in sol.counts.items():
        res.add_value(f"n_{s}", n, "1", basis=basis)
    res.add_value("median_rms_residual_px", sol.median_rms_px, "1", basis=basis)
    res.add_value("noise_estimate_px", sol.noise_px, "1", basis=basis,
                  description="label noise per coordinate used for the ambiguity test (given or pooled from residuals)")

    ext, per, rows, fo = sol.extremes, sol.periodic, [], frames[sol.ok]
    if ext:
        rows.append({"method": "extreme frames (Text S6)", "amplitude_deg": ext["amplitude"],
                     "stderr_deg": ext["stderr"], "frame_a": int(fo[ext["i_max"]]),
                     "frame_b": int(fo[ext["i_min"]]), "pitch_a_deg": ext["pitch_max"],
                     "pitch_b_deg": ext["pitch_min"], "n_frames": int(sol.ok.sum()), "frequency_hz": np.nan,
                     "mean_pitch_deg": np.nan, "fit_rms_residual_deg": np.nan})
    if per:
        rows.append({"method": "periodic fit (half peak-to-peak)", "amplitude_deg": per["amplitude"],
                     "stderr_deg": per["stderr"], "frame_a": -1, "frame_b": -1, "pitch_a_deg": np.nan,
                     "pitch_b_deg": np.nan, "n_frames": per["n"], "frequency_hz": per["frequency"],
                     "mean_pitch_deg": per["mean"], "fit_rms_residual_deg": per["rms_residual"]})
        res.add_table("pitch_periodic_fit", pd.DataFrame([{  # the fitted curve, for the figure
            "frequency_hz": per["frequency"], "mean_rad": per["mean"], "amplitude_rad": per["amplitude"],
            "phase_rad": per["phase"], "stderr_rad": per["stderr"]}]))
    res.add_table("pitch_amplitude", pd.DataFrame(rows, columns=AMPLITUDE_COLUMNS),
                  units={c: "deg" for c in AMPLITUDE_COLUMNS if c.endswith("_deg")})
    nan = float("nan")
    res.add_value("pitch_amplitude_extreme", ext["amplitude"] if ext else nan, "rad", basis=basis)
    res.add_value("pitch_amplitude_extreme_stderr", ext["stderr"] if ext else nan, "rad", basis=basis)
    res.add_value("pitch_amplitude_periodic", per["amplitude"] if per else nan, "rad", basis=basis)
    res.add_value("pitch_amplitude_periodic_stderr", per["stderr"] if per else nan, "rad", basis=basis)
    res.add_value("pitch_amplitude", sol.pitch_amplitude, "rad", basis=basis,
                  description="periodic fit when there are enough frames, else the extreme-frame method")

    # what the projection figure draws: the labelled and fitted points of the shown frames, the model's segments
    pick = list(sol.extreme_frames)
    check_frame_images(ctx, p.frame_image, [int(frames[f]) for f in pick])
    n = len(data.names)
    res.add_table("projection", pd.DataFrame({
        "panel": np.repeat(list("EF")[:len(pick)], n), "frame": np.repeat(frames[pick], n),
        "point": list(data.names) * len(pick),
        "u_px": data.pixels[pick, :, 0].ravel(), "v_px": data.pixels[pick, :, 1].ravel(),
        "model_u_px": sol.model_px[pick, :, 0].ravel(), "model_v_px": sol.model_px[pick, :, 1].ravel()}))
    res.add_table("segments", segments(geo))

    c = sol.counts
    res.notes.append(
        f"{len(frames)} frames (centroid {p.centroid}): {c['ok']} ok, {c['ambiguous']} ambiguous "
        "(a mirror/Necker solution fits "
        f"as well), {c['degenerate']} degenerate (angles not determined). View {p.view}, loss {p.loss}, "
        f"scale {fmt_q(scale, 'mm')}/px; median rms residual {sol.median_rms_px:.2f} px.")
    if ext:
        txt = (f"Pitch amplitude, the paper's extreme-frame method: {fmt_q(ext['amplitude'], 'deg', '.2f', bare=True)} ± "
               f"{fmt_q(ext['stderr'], 'deg', '.2f')} (frames {rows[0]['frame_a']} and {rows[0]['frame_b']}).")
        if per:
            txt += (f" Periodic fit at {per['frequency']:.2f} Hz: {fmt_q(per['amplitude'], 'deg', '.2f', bare=True)} ± "
                    f"{fmt_q(per['stderr'], 'deg', '.2f')} about a mean of {fmt_q(per['mean'], 'deg', '.2f')}. "
                    "The extreme frames "
                    "are the two most noise-inflated of the sequence, so they overestimate the amplitude.")
        res.notes.append(txt)
    if basis == "synthetic" and per:
        res.explain("pitch_amplitude_periodic",
                    f"periodic fit {fmt_q(per['amplitude'], 'deg', '.3f', bare=True)} ± "
                    f"{fmt_q(per['stderr'], 'deg', '.3f')}; extreme frames "
                    f"{fmt_q(ext['amplitude'], 'deg', '.3f', bare=True)} ± {fmt_q(ext['stderr'], 'deg', '.3f')}.")
    return res
