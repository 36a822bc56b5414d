"""Fig. S11 E/F and the pose time series (Text S6), drawn from ``results/pose/``."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import fmt_q, in_unit
from ..errors import SpecError


def frame_image_paths(base: Path, pattern: str, frame_numbers) -> dict:
    """``{frame: path}`` of the PNG frames named by ``pattern`` ({frame} = frame number) under ``base``;
    {} for 'none'."""
    if pattern.strip().lower() in ("none", ""):
        return {}
    out = {}
    for fr in frame_numbers:
        try:
            name = pattern.format(frame=int(fr))
        except (KeyError, IndexError, ValueError) as exc:
            raise SpecError(f"cannot fill in {pattern!r} ({exc}); use {{frame}} for the frame number",
                            key="frame_image", param="frame_image") from None
        out[int(fr)] = Path(base) / name
    return out


def _labels_source(s) -> str:
    if (s.manifest.get("inputs") or {}).get("labels", {}).get("basis") == "synthetic":
        return "SYNTHETIC labels"
    return "labels: " + s.inputs["labels"].name


@figure("pose")
def fig_s11f_model_projection(s):
    from matplotlib import image as mpimg

    proj, pose, seg, p = s.tables["projection"], s.tables["pose"].set_index("frame"), s.tables["segments"], s.params
    panels = list(dict.fromkeys(proj["panel"]))
    frames = [int(proj.loc[proj["panel"] == k, "frame"].iloc[0]) for k in panels]
    paths = frame_image_paths(s.inputs["labels"].parent, str(p.frame_image), frames)
    fig, axes = figs.new(1, len(panels), width=figs.DOUBLE * (0.45 if len(panels) == 1 else 0.8), height=3.3)
    axes = np.atleast_1d(axes)
    for ax, letter, fr in zip(axes, panels, frames):
        q = proj[proj["panel"] == letter].set_index("point")
        row = pose.loc[fr]
        c = np.array([row["centroid_u_px"], row["centroid_v_px"]])
        im = mpimg.imread(paths[fr]) if fr in paths else None
        if im is not None:
            h, w = im.shape[:2]
            ax.imshow(im, extent=(-0.5, w - 0.5, h - 0.5, -0.5), cmap="gray" if im.ndim == 2 else None, zorder=0)
        mp = q[["model_u_px", "model_v_px"]].to_numpy()
        fitted = bool(np.isfinite(mp).all())
        if fitted:
            for a, b in zip(seg["point_a"], seg["point_b"]):
                end = c if b == "centroid" else q.loc[b, ["model_u_px", "model_v_px"]].to_numpy()
                start = q.loc[a, ["model_u_px", "model_v_px"]].to_numpy()
                ax.plot([start[0], end[0]], [start[1], end[1]], color="C0", lw=1.0, zorder=1)
            ax.plot(mp[:, 0], mp[:, 1], "o", ms=2.5, color="C0", zorder=2, label="fitted model, projected")
        lab = q[["u_px", "v_px"]].to_numpy()
        lab = lab[np.isfinite(lab[:, 0])]
        ax.plot(lab[:, 0], lab[:, 1], "x", ms=5, mew=1.0, color="C3", zorder=3, label="labelled points")
        ax.plot(*c, "+", ms=8, mew=1.0, color="k", zorder=3, label="labelled centroid")
        if p.centroid == "fitted" and fitted:
            ax.plot(row["centroid_fit_u_px"], row["centroid_fit_v_px"], "o", mfc="none", mec="k", ms=5, mew=0.8,
                    zorder=3, label="fitted centroid")
        ax.set_aspect("equal")
        if im is None:
            ax.invert_yaxis()
        else:  # zoom on the robot, keep the image's pixel frame (v down)
            span = np.vstack([lab, c[None]])
            lo, hi = span.min(0), span.max(0)
            pad = 0.15 * max(hi - lo) + 10
            ax.set_xlim(lo[0] - pad, hi[0] + pad)
            ax.set_ylim(hi[1] + pad, lo[1] - pad)
        ax.set_xlabel("u (px)")
        ax.set_ylabel("v (px, increasing downwards)")
        st = row["status"]
        ax.set_title(f"frame {fr}: pitch {row['pitch_deg']:.2f}° ± {row['pitch_stderr_deg']:.2f}°"
                     + ("" if st == "ok" else f" [{st}]"))
        figs.panel_label(ax, letter)
        if im is None:
            ax.margins(0.08)
    handles, labels_ = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels_, loc="outside lower center", ncol=4, fontsize=6,
               title=f"view {p.view}; {_labels_source(s)}", title_fontsize=6)
    return fig


@figure("pose")
def pose_time_series(s):
    t_pose, amp = s.tables["pose"], s.tables["pitch_amplitude"].set_index("method")
    per = s.tables["pitch_periodic_fit"].iloc[0] if "pitch_periodic_fit" in s.tables else None
    t = t_pose["time_s"].to_numpy()
    ok = (t_pose["status"] == "ok").to_numpy()
    fig, axes = figs.new(2, 1, width=figs.DOUBLE * 0.8, height=3.9, sharex=True)
    ax = axes[0]
    y, e = t_pose["pitch_deg"].to_numpy(), t_pose["pitch_stderr_deg"].to_numpy()
    angle = s.unit("pose", "pitch_deg")  # the unit panel A's angles are drawn in
    ax.errorbar(t[ok], y[ok], yerr=e[ok], fmt="o", ms=1.8, lw=0.5, color="C0", ecolor="0.6",
                label="pitch per frame ± standard error")
    if (~ok).any():
        ax.plot(t[~ok], np.where(np.isfinite(y[~ok]), y[~ok], np.nan), "s", mfc="none", ms=4, color="C3",
                label="ambiguous / degenerate")
    if per is not None:
        tt = np.linspace(t.min(), t.max(), 3000)
        om = 2 * np.pi * per["frequency_hz"]
        yy = per["mean_rad"] + per["amplitude_rad"] * np.cos(om * tt + per["phase_rad"])
        ax.plot(tt, in_unit(yy, angle, si="rad"), color="C1", lw=0.8, zorder=1,
                label=f"periodic fit ({per['frequency_hz']:.2f} Hz): "
                      f"{fmt_q(per['amplitude_rad'], angle, '.2f', si='rad', bare=True)} ± "
                      f"{fmt_q(per['stderr_rad'], angle, '.2f', si='rad')}")
    if "extreme frames (Text S6)" in amp.index:
        ext = amp.loc["extreme frames (Text S6)"]
        pick = t_pose["frame"].isin([ext["frame_a"], ext["frame_b"]]).to_numpy()
        ax.plot(t[pick], y[pick], "D", mfc="none", mec="k", ms=6, mew=0.9,
                label=f"extreme frames: {ext['amplitude_deg']:.2f} ± {ext['stderr_deg']:.2f}°")
    ax.set_ylabel(f"pitch ({s.symbol('pose', 'pitch_deg')})")
    ttl = "SYNTHETIC labels" if _labels_source(s) == "SYNTHETIC labels" else None
    ax.legend(fontsize=6, ncol=2, loc="lower left", bbox_to_anchor=(0.0, 1.0), title=ttl, title_fontsize=6,
              alignment="left")
    ax2 = axes[1]
    ax2.plot(t, t_pose["roll_deg"], ".", ms=2.5, color="C2", label="roll")
    ax2b = ax2.twinx()
    ax2b.spines["right"].set_visible(True)
    ax2b.plot(t, t_pose["yaw_deg"], ".", ms=2.5, color="C4", label="yaw")
    ax2.set_ylabel(f"roll ({s.symbol('pose', 'roll_deg')})", color="C2")
    ax2b.set_ylabel(f"yaw ({s.symbol('pose', 'yaw_deg')})", color="C4")
    ax2.set_xlabel("time (s)")
    return fig
