"""The length per pixel of eq. 51 frame by frame (Text S6), drawn from ``results/scale/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import fmt_q, symbol


@figure("scale")
def scale_per_frame(s):
    t, p = s.tables["scale"], s.params
    unit = s.unit("scale", "scale_mm_per_px")  # a length per pixel
    mm, se = s.value_in("scale", unit), s.value_in("scale_stderr", unit)
    fig, ax = figs.new(width=figs.SINGLE, height=2.4)
    ax.plot(t["frame"], t["scale_mm_per_px"], "o", ms=3, color="C0", label="one frame: known length / distance")
    ax.axhline(mm, color="C1", lw=0.8, label=f"s = {mm:.5f}" + (f" ± {se:.5f}" if np.isfinite(se) else "") + f" {symbol(unit)}/px")
    if np.isfinite(se):
        ax.axhspan(mm - se, mm + se, color="C1", alpha=0.2, lw=0)
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("frame")
    ax.set_ylabel(f"length per pixel ({symbol(unit)}/px)")
    basis = (s.manifest.get("inputs") or {}).get("labels", {}).get("basis")
    ax.legend(fontsize=6, title=f"{p.point_a} to {p.point_b}, {fmt_q(p.known_length, 'cm')}"
              + ("; SYNTHETIC labels" if basis == "synthetic" else ""), title_fontsize=6,
              loc="lower left", bbox_to_anchor=(0.0, 1.0), alignment="left")
    return fig


def _nice_length(length_m: float) -> float:
    """A round length near a quarter of ``length_m`` (1, 2 or 5 times a power of ten), for a scale bar."""
    target = length_m / 4
    power = 10 ** np.floor(np.log10(target))
    return float(min((1, 2, 5, 10), key=lambda k: abs(k * power - target)) * power)


@figure("scale")
def scale_labelled_image(s):
    """The two labelled points in the image plane, frame by frame, with a scale bar drawn at s."""
    if "labelled_points" not in s.tables:
        return None
    t, p = s.tables["labelled_points"], s.params
    scale = s.value("scale")
    fig, ax = figs.new(width=figs.SINGLE, height=2.8)
    for _, r in t.iterrows():
        ax.plot([r["u_a_px"], r["u_b_px"]], [r["v_a_px"], r["v_b_px"]], "-", color="0.7", lw=0.6, zorder=1)
    ax.plot(t["u_a_px"], t["v_a_px"], "o", ms=3, color="C0", label=f"{p.point_a} ({len(t)} frames)", zorder=2)
    ax.plot(t["u_b_px"], t["v_b_px"], "s", ms=3, color="C1", label=f"{p.point_b}", zorder=2)
    mean_px = float(np.hypot(t["u_b_px"] - t["u_a_px"], t["v_b_px"] - t["v_a_px"]).mean())
    ua, va = t["u_a_px"].mean(), t["v_a_px"].mean()
    ub, vb = t["u_b_px"].mean(), t["v_b_px"].mean()
    # the distance is written below the line: the frame may end at row 0 just above it
    ax.annotate(f"{mean_px:.1f} px = {fmt_q(p.known_length, 'cm')}", ((ua + ub) / 2, (va + vb) / 2),
                textcoords="offset points", xytext=(0, -4), ha="center", va="top", fontsize=7)
    bar_m = _nice_length(p.known_length)
    bar_px = bar_m / scale
    span_v = max(abs(vb - va), 0.05 * mean_px)
    y_bar = max(va, vb) + 0.6 * span_v + 0.08 * mean_px
    x0 = min(ua, ub)
    ax.plot([x0, x0 + bar_px], [y_bar, y_bar], "-", color="k", lw=2, solid_capstyle="butt")
    ax.annotate(f"{fmt_q(bar_m, 'cm')} = {bar_px:.0f} px at s = {fmt_q(scale, 'mm', '.4g')}/px", (x0, y_bar),
                textcoords="offset points", xytext=(0, -10), fontsize=6, va="top")
    # Equal scales on u and v (an image plane), the frame fitted to what is drawn (points, bar, its label) and
    # not past the image's edge at pixel 0 (unless a label lies there): "datalim" stretched the short v range
    # to the long u range's length, to v = -500 px, rows no image has.
    u_all = np.concatenate([t["u_a_px"], t["u_b_px"], [x0, x0 + bar_px]])
    v_all = np.concatenate([t["v_a_px"], t["v_b_px"], [y_bar]])
    longest = max(np.ptp(u_all), np.ptp(v_all), 1.0)
    pad = 0.06 * longest
    below = 0.12 * longest  # room for the bar's label, which hangs below the bar
    ax.set_xlim(max(u_all.min() - pad, min(u_all.min(), 0.0)), u_all.max() + pad)
    ax.set_ylim(v_all.max() + below, max(v_all.min() - pad, min(v_all.min(), 0.0)))  # image rows grow down
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("u (px)")
    ax.set_ylabel("v (px)")
    basis = (s.manifest.get("inputs") or {}).get("labels", {}).get("basis")
    ax.legend(fontsize=6, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=2, frameon=False,
              title="labelled image plane" + ("; SYNTHETIC labels" if basis == "synthetic" else ""),
              title_fontsize=6, alignment="left")
    return fig
