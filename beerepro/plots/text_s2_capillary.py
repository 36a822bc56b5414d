"""Fig. S4 B (Text S2): the capillary limit h(r), drawn from ``results/fig-s4/``."""
from __future__ import annotations

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import fmt_q, in_unit, symbol


@figure("fig-s4")
def fig_s4b_capillary_limit(s):
    t, p = s.tables["capillary_limit"], s.params
    y_unit, x_unit = s.unit("capillary_limit", "max_height_mm"), s.unit("capillary_limit", "radius_um")
    h_mm = in_unit(p.chamber_height, y_unit)
    theta = fmt_q(p.contact_angle, "deg")
    theta_back = fmt_q(s.values["backsolved_contact_angle_soapy"], "deg", ".1f",
                       si=s.units["backsolved_contact_angle_soapy"])
    fig, ax = figs.new(width=figs.SINGLE, height=2.7)
    ax.loglog(t["radius_um"], t["max_height_mm"], color="C0", label=f"soapy, θc = {theta}")
    ax.loglog(t["radius_um"], t["max_height_backsolved_mm"], color="C0", ls="--",
              label=f"soapy, θc = {theta_back} (back-solved)")
    ax.loglog(t["radius_um"], t["max_height_clean_mm"], color="C2", ls=":", label=f"clean, θc = {theta}")
    # The two reference lines are named outside the frame, where the curves, the legend and the tick labels
    # cannot be, whatever the radii and heights: "chamber h" beyond the right end of its horizontal line,
    # "chosen r" above the top end of its vertical line, written along the top edge from the line rightwards
    # (so that it keeps clear of the panel letter at the top-left corner).
    ax.axhline(h_mm, color="0.4", lw=0.8)
    ax.annotate(f"chamber h\n= {fmt_q(p.chamber_height, y_unit)}", (1.0, h_mm),
                xycoords=("axes fraction", "data"), xytext=(3, 0), textcoords="offset points",
                fontsize=6, color="0.3", ha="left", va="center", annotation_clip=False)
    r_open = in_unit(p.opening_radius, x_unit)
    ax.axvline(r_open, color="C3", lw=0.8)
    ax.annotate(f"chosen r = {fmt_q(p.opening_radius, x_unit)}", (r_open, 1.0),
                xycoords=("data", "axes fraction"), xytext=(-1, 2), textcoords="offset points",
                fontsize=6, color="C3", ha="left", va="bottom", annotation_clip=False)
    ax.plot([in_unit(p.stated_max_radius, x_unit)], [h_mm], "o", mfc="none", color="k", ms=5,
            label=f"paper: r < {fmt_q(p.stated_max_radius, x_unit)}")
    ax.set_xlabel(f"micro-opening radius r ({symbol(x_unit)})")
    ax.set_ylabel(f"maximum chamber height h ({symbol(y_unit)})")
    # "best": the legend keeps off the curves and the two reference lines wherever they fall
    ax.legend(loc="best", fontsize=6, handlelength=1.8)
    figs.panel_label(ax, "B")
    return fig
