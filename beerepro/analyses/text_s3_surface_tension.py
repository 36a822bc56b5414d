"""Text S3 / Movie S7 / eq. 6: surface-tension force on the balance beams vs weight and lift."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.registry import Int, Q, analysis
from ..engine.result import Result
from ..physics import surface as st


def _point(p: dict) -> dict:
    f = st.beam_surface_force(p["surface_tension"], p["beam_length"], p["beam_count"], p["contact_lines_per_beam"])
    w = st.weight(p["robot_mass"], p["gravity"])
    lift = st.implied_max_lift(f, p["lift_ratio"])
    return {
        "surface_tension_mn_per_m": p["surface_tension"] * 1e3,
        "beam_count": p["beam_count"],
        "contact_lines_per_beam": p["contact_lines_per_beam"],
        "surface_force_mn": f * 1e3,
        "implied_max_lift_mn": lift * 1e3,
        "weight_mn": w * 1e3,
        "lift_to_weight": lift / w,
        "can_hover": bool(lift > w),
    }


@analysis("surface-tension", params={
    "surface_tension": Q("mN/m", "γ of the soapy water (Table S2)", positive=True),
    "beam_length": Q("mm", "balance beam length L (Table S2)", positive=True),
    "beam_count": Int("beams whose contact lines pull at once", min=1, max=8),
    "contact_lines_per_beam": Int("contact lines per beam (2 for both sides)", min=1, max=4),
    "robot_mass": Q("mg", "robot mass", positive=True),
    "gravity": Q("m/s^2", "g", positive=True),
    "lift_ratio": Q("1", "surface force / maximum lift (Movie S7: 2.1)", positive=True),
})
def surface_budget(ctx) -> Result:
    """Surface force n_b · n_l · γ L, the maximum lift it implies (÷ 2.1), and whether that lift can carry the robot."""
    p = ctx.p
    res = Result()
    table = pd.DataFrame(ctx.map(_point, ctx.points()))
    res.add_table("surface_budget", table)
    eq6 = _point(dict(p, beam_count=1, contact_lines_per_beam=2))
    four = _point(dict(p, beam_count=4, contact_lines_per_beam=2))
    nominal = _point(p)
    res.add_value("eq6_surface_force", eq6["surface_force_mn"] * 1e-3, "N", description="2γL, one beam")
    res.add_value("eq6_implied_max_lift", eq6["implied_max_lift_mn"] * 1e-3, "N")
    res.add_value("eq6_lift_to_weight", eq6["lift_to_weight"], "1")
    res.add_value("eq6_can_hover", float(eq6["can_hover"]), "1")
    res.add_value("four_beam_surface_force", four["surface_force_mn"] * 1e-3, "N")
    res.add_value("four_beam_implied_max_lift", four["implied_max_lift_mn"] * 1e-3, "N")
    res.add_value("four_beam_lift_to_weight", four["lift_to_weight"], "1")
    res.add_value("four_beam_can_hover", float(four["can_hover"]), "1")
    res.add_value("nominal_lift_to_weight", nominal["lift_to_weight"], "1")
    res.add_value("weight", nominal["weight_mn"] * 1e-3, "N")
    need = st.weight(p["robot_mass"], p["gravity"]) * p["lift_ratio"] / (p["surface_tension"] * p["beam_length"])
    res.add_value("contact_lengths_needed", need, "1",
                  description="beam-lengths of contact line needed for the implied lift to equal the weight")
    ok = table[table["can_hover"]]
    res.notes.append(
        f"Eq. 6 as printed (2γL, one beam) gives {eq6['surface_force_mn']:.3f} mN and a maximum lift of "
        f"{eq6['implied_max_lift_mn']:.3f} mN = {eq6['lift_to_weight']:.2f}× the weight: the robot could not fly.")
    res.notes.append(
        f"For the implied lift to reach the weight, the contact line must total {need:.1f} beam lengths; "
        f"{len(ok)} of {len(table)} swept readings manage it: " + "; ".join(
            f"γ={r.surface_tension_mn_per_m:g} mN/m, {r.beam_count} beams × {r.contact_lines_per_beam} lines "
            f"({r.lift_to_weight:.2f}×)" for r in ok.itertuples()) + ".")

    def fig(result: Result):
        t = result.tables["surface_budget"]
        fig, ax = figs.new(width=figs.SINGLE, height=2.5)
        labels, colors = [], []
        for r in t.itertuples():
            labels.append(f"{r.beam_count}×{r.contact_lines_per_beam}\n{r.surface_tension_mn_per_m:g}")
            colors.append("C0" if r.surface_tension_mn_per_m < 50 else "C2")
        x = np.arange(len(t))
        ax.bar(x, t["lift_to_weight"], color=colors)
        ax.axhline(1.0, color="k", lw=0.8, ls="--")
        ax.text(-0.5, 1.03, "lift = weight", ha="left", va="bottom", fontsize=6)
        ax.set_xticks(x, labels, fontsize=5.5)
        ax.set_xlabel("beams × contact lines per beam / γ (mN/m)")
        ax.set_ylabel("implied max lift / weight")
        ax.set_title(f"surface force / {p['lift_ratio']:g} vs weight of {p['robot_mass'] * 1e6:g} mg")
        return fig

    res.add_figure("surface_tension_budget", fig)
    return res
