"""Text S2 / Fig. S4 B: the capillary limit on the chamber height."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.registry import Int, Q, analysis
from ..engine.result import Result
from ..physics import capillary as cap


@analysis("capillary-limit", params={
    "surface_tension": Q("mN/m", "γ of the working (soapy) water, Table S2", positive=True),
    "clean_surface_tension": Q("mN/m", "γ of clean water, for comparison", positive=True),
    "contact_angle": Q("deg", "θc of water on the top plate", min=0, max=np.pi / 2),
    "water_density": Q("kg/m^3", "ρw", positive=True),
    "gravity": Q("m/s^2", "g (Table S2)", positive=True),
    "chamber_height": Q("mm", "gas chamber height h (Text S2)", positive=True),
    "stated_max_radius": Q("um", "the paper's bound on the opening radius for that height", positive=True),
    "opening_radius": Q("um", "the chosen micro-opening radius", positive=True),
    "radius_min": Q("um", "smallest radius plotted", positive=True),
    "radius_max": Q("um", "largest radius plotted", positive=True),
    "n_points": Int("points on the h(r) curve", min=2, max=100000),
})
def capillary_limit(ctx) -> Result:
    """h(r) = 2γ cos θc/(ρ g r) over the opening radius; θc back-solved from the paper's 500 µm bound."""
    p = ctx.p
    rho, g, h = p["water_density"], p["gravity"], p["chamber_height"]
    res = Result()
    if p["radius_min"] >= p["radius_max"]:
        from ..engine.errors import SpecError

        raise SpecError("radius_min must be smaller than radius_max", key="radius_min")
    r = np.geomspace(p["radius_min"], p["radius_max"], p["n_points"])
    fluids = {"soapy": p["surface_tension"], "clean": p["clean_surface_tension"]}
    theta_back = {}
    for name, gamma in fluids.items():
        try:
            theta_back[name] = cap.contact_angle_for(h, p["stated_max_radius"], gamma, rho, g)
        except ValueError:
            theta_back[name] = float("nan")
    table = pd.DataFrame({
        "radius_um": r * 1e6,
        "max_height_mm": cap.max_chamber_height(r, fluids["soapy"], p["contact_angle"], rho, g) * 1e3,
        "max_height_clean_mm": cap.max_chamber_height(r, fluids["clean"], p["contact_angle"], rho, g) * 1e3,
        "max_height_backsolved_mm": cap.max_chamber_height(r, fluids["soapy"], theta_back["soapy"], rho, g) * 1e3,
    })
    res.add_table("capillary_limit", table)
    rows = []
    for name, gamma in fluids.items():
        cos_needed = rho * g * h * p["opening_radius"] / (2 * gamma)
        rows.append({
            "fluid": name,
            "surface_tension_mn_per_m": gamma * 1e3,
            "max_radius_at_contact_angle_um": cap.max_opening_radius(h, gamma, p["contact_angle"], rho, g) * 1e6,
            "max_radius_wetting_um": cap.max_opening_radius(h, gamma, 0.0, rho, g) * 1e6,
            "backsolved_contact_angle_deg": np.degrees(theta_back[name]),
            "max_height_at_opening_mm": float(cap.max_chamber_height(p["opening_radius"], gamma,
                                                                     p["contact_angle"], rho, g)) * 1e3,
            "largest_contact_angle_for_opening_deg": np.degrees(np.arccos(cos_needed)) if cos_needed <= 1 else float("nan"),
        })
    fl = pd.DataFrame(rows)
    res.add_table("fluids", fl)
    soapy = fl.iloc[0]
    res.add_value("backsolved_contact_angle_soapy", theta_back["soapy"], "rad")
    res.add_value("backsolved_contact_angle_clean", theta_back["clean"], "rad")
    res.add_value("max_radius_backsolved",
                  cap.max_opening_radius(h, fluids["soapy"], theta_back["soapy"], rho, g), "m",
                  description="round trip of the back-solve")
    res.add_value("max_radius", cap.max_opening_radius(h, fluids["soapy"], p["contact_angle"], rho, g), "m")
    res.add_value("max_radius_wetting", cap.max_opening_radius(h, fluids["soapy"], 0.0, rho, g), "m")
    res.add_value("stated_bound_physically_possible",
                  float(cap.max_opening_radius(h, fluids["soapy"], 0.0, rho, g) >= p["stated_max_radius"]), "1")
    hmax_open = float(cap.max_chamber_height(p["opening_radius"], fluids["soapy"], p["contact_angle"], rho, g))
    res.add_value("max_height_at_opening", hmax_open, "m")
    res.add_value("opening_satisfies_constraint", float(hmax_open >= h), "1")
    res.add_value("largest_contact_angle_for_opening", np.radians(soapy["largest_contact_angle_for_opening_deg"]), "rad")
    res.notes.append(
        f"With θc = {np.degrees(p['contact_angle']):g}° the soapy-water bound for h = {h * 1e3:g} mm is "
        f"r < {soapy['max_radius_at_contact_angle_um']:.0f} µm; the paper's {p['stated_max_radius'] * 1e6:g} µm "
        f"needs θc = {np.degrees(theta_back['soapy']):.1f}° (soapy) or {np.degrees(theta_back['clean']):.1f}° (clean).")
    res.notes.append(
        f"The chosen {p['opening_radius'] * 1e6:g} µm opening holds up to {hmax_open * 1e3:.0f} mm, and stays "
        f"safe for any θc below {soapy['largest_contact_angle_for_opening_deg']:.1f}° in soapy water.")

    def fig_s4b(result: Result):
        t = result.tables["capillary_limit"]
        fig, ax = figs.new(width=figs.SINGLE, height=2.7)
        ax.loglog(t["radius_um"], t["max_height_mm"], color="C0",
                  label=f"soapy, θc = {np.degrees(p['contact_angle']):g}°")
        ax.loglog(t["radius_um"], t["max_height_backsolved_mm"], color="C0", ls="--",
                  label=f"soapy, θc = {np.degrees(theta_back['soapy']):.1f}° (back-solved)")
        ax.loglog(t["radius_um"], t["max_height_clean_mm"], color="C2", ls=":",
                  label=f"clean, θc = {np.degrees(p['contact_angle']):g}°")
        ax.axhline(h * 1e3, color="0.4", lw=0.8)
        ax.text(t["radius_um"].iloc[0] * 1.05, h * 1e3 * 1.15, f"chamber h = {h * 1e3:g} mm", fontsize=6,
                color="0.3", ha="left", va="bottom")
        ax.axvline(p["opening_radius"] * 1e6, color="C3", lw=0.8)
        ax.text(p["opening_radius"] * 1e6 * 1.1, h * 1e3 * 0.85, f"chosen r = {p['opening_radius'] * 1e6:g} µm",
                color="C3", fontsize=6, rotation=90, ha="left", va="top")
        ax.plot([p["stated_max_radius"] * 1e6], [h * 1e3], "o", mfc="none", color="k", ms=5,
                label=f"paper: r < {p['stated_max_radius'] * 1e6:g} µm")
        ax.set_xlabel("micro-opening radius r (µm)")
        ax.set_ylabel("maximum chamber height h (mm)")
        ax.legend(loc="upper right")
        figs.panel_label(ax, "B")
        return fig

    res.add_figure("fig_s4b_capillary_limit", fig_s4b)
    return res
