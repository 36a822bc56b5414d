"""Fig. S4 B (Text S2): the capillary limit h(r), drawn from ``results/fig-s4/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure


@figure("fig-s4")
def fig_s4b_capillary_limit(s):
    t, p = s.tables["capillary_limit"], s.params
    h_mm, theta = p.chamber_height * 1e3, np.degrees(p.contact_angle)
    theta_back = np.degrees(s.value("backsolved_contact_angle_soapy"))
    fig, ax = figs.new(width=figs.SINGLE, height=2.7)
    ax.loglog(t["radius_um"], t["max_height_mm"], color="C0", label=f"soapy, θc = {theta:g}°")
    ax.loglog(t["radius_um"], t["max_height_backsolved_mm"], color="C0", ls="--",
              label=f"soapy, θc = {theta_back:.1f}° (back-solved)")
    ax.loglog(t["radius_um"], t["max_height_clean_mm"], color="C2", ls=":", label=f"clean, θc = {theta:g}°")
    ax.axhline(h_mm, color="0.4", lw=0.8)
    ax.text(t["radius_um"].iloc[0] * 1.05, h_mm * 1.15, f"chamber h = {h_mm:g} mm", fontsize=6,
            color="0.3", ha="left", va="bottom")
    r_open = p.opening_radius * 1e6
    ax.axvline(r_open, color="C3", lw=0.8)
    ax.text(r_open * 1.1, h_mm * 0.85, f"chosen r = {r_open:g} µm", color="C3", fontsize=6, rotation=90,
            ha="left", va="top")
    ax.plot([p.stated_max_radius * 1e6], [h_mm], "o", mfc="none", color="k", ms=5,
            label=f"paper: r < {p.stated_max_radius * 1e6:g} µm")
    ax.set_xlabel("micro-opening radius r (µm)")
    ax.set_ylabel("maximum chamber height h (mm)")
    ax.legend(loc="upper right")
    figs.panel_label(ax, "B")
    return fig
