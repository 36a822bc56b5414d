"""The length per pixel of eq. 51 frame by frame (Text S6), drawn from ``results/scale/``."""
from __future__ import annotations

import numpy as np

from ..engine import figures as figs
from ..engine.registry import figure


@figure("scale")
def scale_per_frame(s):
    t, p = s.tables["scale"], s.params
    mm, se = s.value("scale") * 1e3, s.value("scale_stderr") * 1e3
    fig, ax = figs.new(width=figs.SINGLE, height=2.4)
    ax.plot(t["frame"], t["scale_mm_per_px"], "o", ms=3, color="C0", label="one frame: known length / distance")
    ax.axhline(mm, color="C1", lw=0.8, label=f"s = {mm:.5f}" + (f" ± {se:.5f}" if np.isfinite(se) else "") + " mm/px")
    if np.isfinite(se):
        ax.axhspan(mm - se, mm + se, color="C1", alpha=0.2, lw=0)
    ax.xaxis.get_major_locator().set_params(integer=True)
    ax.set_xlabel("frame")
    ax.set_ylabel("length per pixel (mm/px)")
    basis = (s.manifest.get("inputs") or {}).get("labels", {}).get("basis")
    ax.legend(fontsize=6, title=f"{p.point_a} to {p.point_b}, {p.known_length * 100:g} cm"
              + ("; SYNTHETIC labels" if basis == "synthetic" else ""), title_fontsize=6,
              loc="lower left", bbox_to_anchor=(0.0, 1.0), alignment="left")
    return fig
