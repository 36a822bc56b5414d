"""Text S2 / Fig. S4 B: the capillary limit on the chamber height (experiment ``fig-s4``)."""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from beerepro.errors import SpecError
from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..params import integer, quantity
from ..physics import capillary as cap
from ..plots import text_s2_capillary as _figures  # noqa: F401  (registers the figure)


@dataclass(frozen=True)
class Fig4Params(cap.CapillaryParams):
    radius_min: float = quantity("um", "smallest radius plotted", positive=True)
    radius_max: float = quantity("um", "largest radius plotted", positive=True)
    n_points: int = integer("points on the h(r) curve", min=2, max=100000)


FLUID_COLUMNS = {  # FluidLimit field -> (column, unit written)
    "surface_tension": ("surface_tension_mn_per_m", "mN/m"),
    "max_radius": ("max_radius_at_contact_angle_um", "um"),
    "max_radius_wetting": ("max_radius_wetting_um", "um"),
    "backsolved_contact_angle": ("backsolved_contact_angle_deg", "deg"),
    "max_height_at_opening": ("max_height_at_opening_mm", "mm"),
    "largest_contact_angle_for_opening": ("largest_contact_angle_for_opening_deg", "deg"),
}


@analysis("fig-s4", params=Fig4Params)
def fig_s4(ctx) -> Result:
    """h(r) = 2γ cos θc/(ρ g r) over the opening radius; θc back-solved from the paper's 500 µm bound."""
    p: Fig4Params = ctx.params
    if p.radius_min >= p.radius_max:
        raise SpecError("radius_min must be smaller than radius_max", key="radius_min", param="radius_min")
    sol = cap.solve(p)
    soapy, clean = sol.soapy, sol.clean
    r = np.geomspace(p.radius_min, p.radius_max, p.n_points)
    rho, g = p.water_density, p.gravity
    res = Result()
    res.add_table("capillary_limit", pd.DataFrame({
        "radius_um": r,
        "max_height_mm": cap.max_chamber_height(r, soapy.surface_tension, p.contact_angle, rho, g),
        "max_height_clean_mm": cap.max_chamber_height(r, clean.surface_tension, p.contact_angle, rho, g),
        "max_height_backsolved_mm": cap.max_chamber_height(r, soapy.surface_tension, soapy.backsolved_contact_angle,
                                                           rho, g),
    }), units={"radius_um": "um", "max_height_mm": "mm", "max_height_clean_mm": "mm",
               "max_height_backsolved_mm": "mm"})
    rows = []
    for fl in sol.fluids:
        d = asdict(fl)
        rows.append({"fluid": fl.fluid, **{col: d[k] for k, (col, _) in FLUID_COLUMNS.items()}})
    res.add_table("fluids", pd.DataFrame(rows), units=dict(FLUID_COLUMNS.values()))
    res.add_value("backsolved_contact_angle_soapy", soapy.backsolved_contact_angle, "rad")
    res.add_value("backsolved_contact_angle_clean", clean.backsolved_contact_angle, "rad")
    res.add_value("max_radius_backsolved", cap.max_opening_radius(p.chamber_height, soapy.surface_tension,
                                                                  soapy.backsolved_contact_angle, rho, g), "m",
                  description="round trip of the back-solve")
    res.add_value("max_radius", soapy.max_radius, "m")
    res.add_value("max_radius_wetting", soapy.max_radius_wetting, "m")
    res.add_value("stated_bound_physically_possible", float(sol.stated_bound_possible), "1",
                  derived_from=("max_radius_wetting",))
    res.add_value("max_height_at_opening", soapy.max_height_at_opening, "m")
    res.add_value("opening_satisfies_constraint", float(sol.opening_holds), "1", derived_from=("max_height_at_opening",))
    res.add_value("largest_contact_angle_for_opening", soapy.largest_contact_angle_for_opening, "rad")
    res.notes.append(
        f"With θc = {fmt_q(p.contact_angle, 'deg')} the soapy-water bound for h = {fmt_q(p.chamber_height, 'mm')} is "
        f"r < {fmt_q(soapy.max_radius, 'um', '.0f')}; the paper's {fmt_q(p.stated_max_radius, 'um')} "
        f"needs θc = {fmt_q(soapy.backsolved_contact_angle, 'deg', '.1f')} (soapy) or "
        f"{fmt_q(clean.backsolved_contact_angle, 'deg', '.1f')} (clean).")
    res.notes.append(
        f"The chosen {fmt_q(p.opening_radius, 'um')} opening holds up to "
        f"{fmt_q(soapy.max_height_at_opening, 'mm', '.0f')}, "
        f"and stays safe for any θc below {fmt_q(soapy.largest_contact_angle_for_opening, 'deg', '.1f')} in soapy water.")
    return res
