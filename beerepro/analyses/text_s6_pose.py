"""Text S6, eqs. 49-51, Fig. S11 E/F: roll, pitch and yaw per frame from labelled video points.

Input files (see docs/tracking.md):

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

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.data import header_lines
from ..engine.errors import SpecError
from ..engine.registry import Choice, Input, Int, Q, Text, analysis
from ..engine.result import Result
from ..physics import tracking

LABEL_COLUMNS = ("frame", "point", "u_px", "v_px")
GEOMETRY_COLUMNS = ("point", "x_m", "y_m", "z_m")
CENTROID = "centroid"


def _first_line(ctx, name: str) -> int:
    return len(header_lines(ctx.input_path(name))) + 2


def read_geometry(ctx) -> pd.DataFrame:
    """The checked geometry: unique names, the centroid (if listed) at the origin, ≥ 3 reference points."""
    g = ctx.data["geometry"].copy()
    g["point"] = g["point"].astype(str).str.strip()
    line0 = _first_line(ctx, "geometry")
    where = str(ctx.input_path("geometry"))
    dup = g["point"].duplicated(keep="first")
    if dup.any():
        i = int(np.flatnonzero(dup.to_numpy())[0])
        raise ctx.data_error("geometry", f"point {g['point'].iloc[i]!r} is listed twice (line {line0 + i}); "
                             "each name must be unique", key="point")
    c = g["point"] == CENTROID
    if c.any():
        i = int(np.flatnonzero(c.to_numpy())[0])
        if not np.allclose(g.loc[c, ["x_m", "y_m", "z_m"]].to_numpy(), 0.0):
            raise tracking_error(where, line0 + i, "the centroid is the origin of the body frame; its x_m, y_m, z_m "
                                 "must be 0 (give the other points relative to it)")
        g = g[~c]
    if len(g) < 3:
        raise ctx.data_error("geometry", f"{len(g)} reference point(s) besides the centroid; at least 3 are needed "
                             "to fix roll, pitch and yaw", key="point")
    if "connect_to" not in g.columns:
        g["connect_to"] = ""
    g["connect_to"] = g["connect_to"].fillna("").astype(str)
    return g.reset_index(drop=True)


def tracking_error(where: str, line: int, msg: str, key: str | None = None):
    return SpecError(msg, where=f"{where}:{line}", key=key)


def load_frame_images(ctx, pattern: str, frame_numbers: list[int]) -> dict:
    """The PNG frames named by ``pattern`` ({frame} = frame number), relative to the labels file; {} for 'none'."""
    if pattern.strip().lower() in ("none", ""):
        return {}
    from matplotlib import image as mpimg

    base = ctx.input_path("labels").parent
    out = {}
    for fr in frame_numbers:
        try:
            name = pattern.format(frame=fr)
        except (KeyError, IndexError, ValueError) as exc:
            raise SpecError(f"cannot fill in {pattern!r} ({exc}); use {{frame}} for the frame number",
                            key="frame_image") from None
        path = base / name
        if not path.is_file():
            raise SpecError(f"frame image not found: {path}", key="frame_image")
        try:
            out[fr] = mpimg.imread(ctx.depends_on_file(path))
        except Exception as exc:  # a non-image file
            raise SpecError(f"cannot read {path} as an image ({exc})", key="frame_image") from None
    return out


def read_labels(ctx, names: list[str]):
    """Labels as arrays: frames (F,), centroid px (F, 2), reference px (F, n, 2) with NaN where unlabelled."""
    lab = ctx.data["labels"].copy()
    lab["point"] = lab["point"].astype(str).str.strip()
    line0 = _first_line(ctx, "labels")
    where = str(ctx.input_path("labels"))
    fr = lab["frame"].to_numpy(float)
    bad = fr != np.round(fr)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise tracking_error(where, line0 + i, f"frame must be a whole number, got {fr[i]:g}", key="frame")
    lab["frame"] = fr.astype(np.int64)
    known = set(names) | {CENTROID}
    unknown = ~lab["point"].isin(known)
    if unknown.any():
        i = int(np.flatnonzero(unknown.to_numpy())[0])
        raise tracking_error(where, line0 + i, f"unknown point {lab['point'].iloc[i]!r}: not in the geometry file "
                             f"(known: {', '.join(sorted(known))})", key="point")
    dup = lab.duplicated(["frame", "point"], keep="first")
    if dup.any():
        i = int(np.flatnonzero(dup.to_numpy())[0])
        raise tracking_error(where, line0 + i, f"point {lab['point'].iloc[i]!r} is labelled twice in frame "
                             f"{lab['frame'].iloc[i]}", key="point")
    frames = np.unique(lab["frame"].to_numpy())
    fidx = np.searchsorted(frames, lab["frame"].to_numpy())
    cen = np.full((len(frames), 2), np.nan)
    isc = (lab["point"] == CENTROID).to_numpy()
    cen[fidx[isc]] = lab.loc[isc, ["u_px", "v_px"]].to_numpy()
    missing = np.isnan(cen[:, 0])
    if missing.any():
        raise ctx.data_error("labels", f"frame {frames[np.flatnonzero(missing)[0]]} has no point named "
                             f"{CENTROID!r} (x_c of eq. 51); label it in every frame", key="point")
    col = {n: k for k, n in enumerate(names)}
    px = np.full((len(frames), len(names), 2), np.nan)
    ref = ~isc
    pk = lab.loc[ref, "point"].map(col).to_numpy()
    px[fidx[ref], pk] = lab.loc[ref, ["u_px", "v_px"]].to_numpy()
    nlab = np.isfinite(px[..., 0]).sum(1)
    few = nlab < 3
    if few.any():
        f = int(np.flatnonzero(few)[0])
        raise ctx.data_error("labels", f"frame {frames[f]} has {nlab[f]} labelled reference point(s) besides the "
                             f"centroid; at least 3 are needed ({int(few.sum())} frame(s) affected: label more "
                             "points or drop them)", key="point")
    return frames, cen, px


@analysis("pose", params={
    "scale": Q("mm", "s of eq. 51: length per pixel (e.g. '0.05 mm'); see `beerepro fit scale`", positive=True),
    "view": Choice("paper", "side", doc="paper: image u, v = rows 1-2 of R (eq. 49); side: u = x, v = -z"),
    "loss": Choice("squares", "paper", doc="squares: sum of squared distances; paper: eq. 49 as printed (unsquared)"),
    "centroid": Choice("fitted", "labelled",
                       doc="fitted: the labelled centroid is one more noisy observation and its image position is "
                           "fitted too; labelled: x_c taken as exact (eq. 51 literally)"),
    "pixel_noise": Q("1", "labelling noise per coordinate in pixels; 0 = estimate it from the residuals", min=0),
    "frame_rate": Q("Hz", "video frames per second (frame number / frame rate = time)", positive=True),
    "flapping_frequency": Q("Hz", "frequency of the periodic pitch fit (refined within ±15 %)", positive=True),
    "spread_starts": Int("spread starting rotations besides the closed-form one and its mirror", min=0, max=24),
    "ambiguity_chi2": Q("1", "a different minimum within this Δχ² of the best makes a frame 'ambiguous'",
                        positive=True),
    "min_periodic_frames": Int("fewest usable frames for the periodic pitch fit", min=5),
    "frame_image": Text("PNG of a frame to draw the fit over: a path pattern with {frame} (e.g. "
                        "'frames/f{frame:05d}.png', relative to the labels file), or 'none'"),
}, inputs={
    "labels": Input(LABEL_COLUMNS, "labelled pixels: frame, point, u_px, v_px", text=("point",)),
    "geometry": Input(GEOMETRY_COLUMNS, "body-frame points relative to the centroid [m]", text=("point",)),
})
def pose(ctx) -> Result:
    """Per-frame roll, pitch, yaw by eq. 49 (multi-start, bounded), errors, status, pitch amplitude."""
    p = ctx.p
    basis = ctx.basis("labels")
    geo = read_geometry(ctx)
    names = list(geo["point"])
    S = geo[["x_m", "y_m", "z_m"]].to_numpy(float)
    frames, cen, px = read_labels(ctx, names)
    scale = float(p["scale"])
    r = tracking.image_vectors(px, cen, scale)
    noise = None if p["pixel_noise"] == 0 else p["pixel_noise"] * scale
    fit = tracking.fit_orientations(S, r, view=p["view"], loss=p["loss"], noise=noise, centroid=p["centroid"],
                                    n_spread=int(p["spread_starts"]), ambiguity_chi2=float(p["ambiguity_chi2"]))
    deg = np.degrees
    t = frames / p["frame_rate"]
    table = pd.DataFrame({
        "frame": frames, "time_s": t, "centroid_u_px": cen[:, 0], "centroid_v_px": cen[:, 1],
        "centroid_fit_u_px": cen[:, 0] + fit.offset[:, 0] / scale,
        "centroid_fit_v_px": cen[:, 1] + fit.offset[:, 1] / scale,
        "roll_deg": deg(fit.angles[:, 0]), "pitch_deg": deg(fit.angles[:, 1]), "yaw_deg": deg(fit.angles[:, 2]),
        "rms_residual_m": fit.rms_residual, "rms_residual_px": fit.rms_residual / scale,
        "roll_stderr_deg": deg(fit.stderr[:, 0]), "pitch_stderr_deg": deg(fit.stderr[:, 1]),
        "yaw_stderr_deg": deg(fit.stderr[:, 2]), "status": fit.status, "n_points": fit.n_points,
        "alt_roll_deg": deg(fit.alt_angles[:, 0]), "alt_pitch_deg": deg(fit.alt_angles[:, 1]),
        "alt_yaw_deg": deg(fit.alt_angles[:, 2]), "alt_rms_residual_m": fit.alt_rms_residual,
        "delta_chi2": fit.delta_chi2,
    })
    res = Result()
    res.add_table("pose", table)

    # per-point residuals: a mislabelled point stands out here
    pred = tracking.project(np.nan_to_num(fit.angles), S, p["view"]) + fit.offset[:, None, :]
    e2 = np.sum((pred - r) ** 2, -1)
    okf = fit.status != "degenerate"
    lab = np.isfinite(px[..., 0]) & okf[:, None]
    e2 = np.where(lab, e2, np.nan)
    pr = pd.DataFrame({
        "point": names, "n_frames": lab.sum(0),
        "rms_residual_px": np.sqrt(np.sum(np.where(lab, e2, 0.0), axis=0) / np.maximum(lab.sum(0), 1)) / scale,
    })
    res.add_table("point_residuals", pr[pr["n_frames"] > 0])

    ok = fit.status == "ok"
    counts = {s: int(np.sum(fit.status == s)) for s in tracking.STATUS}
    for s, n in counts.items():
        res.add_value(f"n_{s}", n, "1", basis=basis)
    res.add_value("median_rms_residual_px", float(np.median(fit.rms_residual[okf] / scale)) if okf.any() else np.nan,
                  "1", basis=basis)
    res.add_value("noise_estimate_px", fit.noise / scale, "1", basis=basis,
                  description="label noise per coordinate used for the ambiguity test (given or pooled from residuals)")

    rows = []
    amp_ext = amp_per = None
    if ok.sum() >= 2:
        ext = tracking.pitch_amplitude_extremes(fit.angles[ok, 1], fit.stderr[ok, 1])
        fo = frames[ok]
        amp_ext = ext
        rows.append({"method": "extreme frames (Text S6)", "amplitude_deg": deg(ext["amplitude"]),
                     "stderr_deg": deg(ext["stderr"]), "frame_a": int(fo[ext["i_max"]]),
                     "frame_b": int(fo[ext["i_min"]]), "pitch_a_deg": deg(ext["pitch_max"]),
                     "pitch_b_deg": deg(ext["pitch_min"]), "n_frames": int(ok.sum()), "frequency_hz": np.nan,
                     "mean_pitch_deg": np.nan, "fit_rms_residual_deg": np.nan})
    if ok.sum() >= int(p["min_periodic_frames"]):
        per = tracking.periodic_pitch_fit(t[ok], fit.angles[ok, 1], p["flapping_frequency"],
                                          stderr=fit.stderr[ok, 1])
        amp_per = per
        rows.append({"method": "periodic fit (half peak-to-peak)", "amplitude_deg": deg(per["amplitude"]),
                     "stderr_deg": deg(per["stderr"]), "frame_a": -1, "frame_b": -1, "pitch_a_deg": np.nan,
                     "pitch_b_deg": np.nan, "n_frames": per["n"], "frequency_hz": per["frequency"],
                     "mean_pitch_deg": deg(per["mean"]), "fit_rms_residual_deg": deg(per["rms_residual"])})
    res.add_table("pitch_amplitude", pd.DataFrame(rows, columns=[
        "method", "amplitude_deg", "stderr_deg", "frame_a", "frame_b", "pitch_a_deg", "pitch_b_deg", "n_frames",
        "frequency_hz", "mean_pitch_deg", "fit_rms_residual_deg"]))
    nan = float("nan")
    res.add_value("pitch_amplitude_extreme", amp_ext["amplitude"] if amp_ext else nan, "rad", basis=basis)
    res.add_value("pitch_amplitude_extreme_stderr", amp_ext["stderr"] if amp_ext else nan, "rad", basis=basis)
    res.add_value("pitch_amplitude_periodic", amp_per["amplitude"] if amp_per else nan, "rad", basis=basis)
    res.add_value("pitch_amplitude_periodic_stderr", amp_per["stderr"] if amp_per else nan, "rad", basis=basis)
    best_amp = amp_per["amplitude"] if amp_per else (amp_ext["amplitude"] if amp_ext else nan)
    res.add_value("pitch_amplitude", best_amp, "rad", basis=basis,
                  description="periodic fit when there are enough frames, else the extreme-frame method")

    res.notes.append(
        f"{len(frames)} frames (centroid {p['centroid']}): {counts['ok']} ok, {counts['ambiguous']} ambiguous "
        "(a mirror/Necker solution fits "
        f"as well), {counts['degenerate']} degenerate (angles not determined). View {p['view']}, loss {p['loss']}, "
        f"scale {scale * 1e3:g} mm/px; median rms residual "
        f"{np.median(fit.rms_residual[okf] / scale) if okf.any() else nan:.2f} px.")
    if amp_ext:
        txt = (f"Pitch amplitude, the paper's extreme-frame method: {deg(amp_ext['amplitude']):.2f} ± "
               f"{deg(amp_ext['stderr']):.2f}° (frames {rows[0]['frame_a']} and {rows[0]['frame_b']}).")
        if amp_per:
            txt += (f" Periodic fit at {amp_per['frequency']:.2f} Hz: {deg(amp_per['amplitude']):.2f} ± "
                    f"{deg(amp_per['stderr']):.2f}° about a mean of {deg(amp_per['mean']):.2f}°. The extreme frames "
                    "are the two most noise-inflated of the sequence, so they overestimate the amplitude.")
        res.notes.append(txt)
    if basis == "synthetic" and amp_per:
        res.note_claim("s6-synthetic-pitch-amplitude",
                       f"periodic fit {deg(amp_per['amplitude']):.3f} ± {deg(amp_per['stderr']):.3f}°; extreme "
                       f"frames {deg(amp_ext['amplitude']):.3f} ± {deg(amp_ext['stderr']):.3f}°.")

    # ------------------------------------------------------------------ figures
    if amp_ext is None:
        pick = [0]
    else:
        fo = np.flatnonzero(ok)
        pick = [int(fo[amp_ext["i_max"]]), int(fo[amp_ext["i_min"]])]
    images = load_frame_images(ctx, str(p["frame_image"]), [int(frames[f]) for f in pick])
    links = []
    idx = {n: k for k, n in enumerate(names)}
    for a, targets in zip(names, geo["connect_to"]):
        for b in filter(None, (x.strip() for x in targets.split(";"))):
            if b in idx:
                links.append((idx[a], idx[b]))
            elif b == CENTROID:
                links.append((idx[a], -1))
    view = p["view"]

    def fig_projection(result: Result):
        fig, axes = figs.new(1, len(pick), width=figs.DOUBLE * (0.45 if len(pick) == 1 else 0.8), height=3.3)
        axes = np.atleast_1d(axes)
        for ax, f, letter in zip(axes, pick, "EF"):
            a = fit.angles[f]
            c = cen[f]
            im = images.get(int(frames[f]))
            if im is not None:
                h, w = im.shape[:2]
                ax.imshow(im, extent=(-0.5, w - 0.5, h - 0.5, -0.5), cmap="gray" if im.ndim == 2 else None,
                          zorder=0)
            if np.all(np.isfinite(a)):
                model = tracking.project(a[None], S, view)[0]
                mp = (model + fit.offset[f]) / scale + c
                for i, j in links:
                    q = mp[j] if j >= 0 else c
                    ax.plot([mp[i, 0], q[0]], [mp[i, 1], q[1]], color="C0", lw=1.0, zorder=1)
                ax.plot(mp[:, 0], mp[:, 1], "o", ms=2.5, color="C0", zorder=2, label="fitted model, projected")
            lab_f = np.isfinite(px[f, :, 0])
            ax.plot(px[f, lab_f, 0], px[f, lab_f, 1], "x", ms=5, mew=1.0, color="C3", zorder=3,
                    label="labelled points")
            ax.plot(*c, "+", ms=8, mew=1.0, color="k", zorder=3, label="labelled centroid")
            if p["centroid"] == "fitted" and np.all(np.isfinite(a)):
                cf = c + fit.offset[f] / scale
                ax.plot(*cf, "o", mfc="none", mec="k", ms=5, mew=0.8, zorder=3, label="fitted centroid")
            ax.set_aspect("equal")
            if im is None:
                ax.invert_yaxis()
            else:  # zoom on the robot, keep the image's pixel frame (v down)
                span = np.vstack([px[f][np.isfinite(px[f, :, 0])], c[None]])
                lo, hi = span.min(0), span.max(0)
                pad = 0.15 * max(hi - lo) + 10
                ax.set_xlim(lo[0] - pad, hi[0] + pad)
                ax.set_ylim(hi[1] + pad, lo[1] - pad)
            ax.set_xlabel("u (px)")
            ax.set_ylabel("v (px, increasing downwards)")
            st = fit.status[f]
            ax.set_title(f"frame {frames[f]}: pitch {table['pitch_deg'].iloc[f]:.2f}° ± "
                         f"{table['pitch_stderr_deg'].iloc[f]:.2f}°" + ("" if st == "ok" else f" [{st}]"))
            figs.panel_label(ax, letter)
            if im is None:
                ax.margins(0.08)
        handles, labels_ = axes[0].get_legend_handles_labels()
        src = "SYNTHETIC labels" if basis == "synthetic" else "labels: " + ctx.input_path("labels").name
        note = f"view {view}; {src}"
        fig.legend(handles, labels_, loc="outside lower center", ncol=4, fontsize=6, title=note, title_fontsize=6)
        return fig

    def fig_series(result: Result):
        fig, axes = figs.new(2, 1, width=figs.DOUBLE * 0.8, height=3.9, sharex=True)
        ax = axes[0]
        y, e = table["pitch_deg"].to_numpy(), table["pitch_stderr_deg"].to_numpy()
        ax.errorbar(t[ok], y[ok], yerr=e[ok], fmt="o", ms=1.8, lw=0.5, color="C0", ecolor="0.6",
                    label="pitch per frame ± standard error")
        if (~ok).any():
            ax.plot(t[~ok], np.where(np.isfinite(y[~ok]), y[~ok], np.nan), "s", mfc="none", ms=4, color="C3",
                    label="ambiguous / degenerate")
        if amp_per:
            tt = np.linspace(t.min(), t.max(), 3000)
            om = 2 * np.pi * amp_per["frequency"]
            yy = amp_per["mean"] + amp_per["amplitude"] * np.cos(om * tt + amp_per["phase"])
            ax.plot(tt, deg(yy), color="C1", lw=0.8, zorder=1,
                    label=f"periodic fit ({amp_per['frequency']:.2f} Hz): {deg(amp_per['amplitude']):.2f} ± "
                          f"{deg(amp_per['stderr']):.2f}°")
        if amp_ext:
            fo = np.flatnonzero(ok)
            ax.plot(t[fo[[amp_ext["i_max"], amp_ext["i_min"]]]], y[fo[[amp_ext["i_max"], amp_ext["i_min"]]]],
                    "D", mfc="none", mec="k", ms=6, mew=0.9,
                    label=f"extreme frames: {deg(amp_ext['amplitude']):.2f} ± {deg(amp_ext['stderr']):.2f}°")
        ax.set_ylabel("pitch (°)")
        ttl = "SYNTHETIC labels" if basis == "synthetic" else None
        ax.legend(fontsize=6, ncol=2, loc="lower left", bbox_to_anchor=(0.0, 1.0), title=ttl, title_fontsize=6,
                  alignment="left")
        ax2 = axes[1]
        ax2.plot(t, table["roll_deg"], ".", ms=2.5, color="C2", label="roll")
        ax2b = ax2.twinx()
        ax2b.spines["right"].set_visible(True)
        ax2b.plot(t, table["yaw_deg"], ".", ms=2.5, color="C4", label="yaw")
        ax2.set_ylabel("roll (°)", color="C2")
        ax2b.set_ylabel("yaw (°)", color="C4")
        ax2.set_xlabel("time (s)")
        return fig

    res.add_figure("fig_s11f_model_projection", fig_projection)
    res.add_figure("pose_time_series", fig_series)
    return res
