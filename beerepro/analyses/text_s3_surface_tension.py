"""Text S3 / Movie S7 / eq. 6: surface-tension force on the balance beams vs weight and lift
(experiment ``surface-tension``)."""
from __future__ import annotations

import pandas as pd

from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..physics import surface as st
from ..plots import text_s3_surface_tension as _figures  # noqa: F401  (registers the figure)


def _row(r: st.SurfaceReading) -> dict:
    return {"surface_tension_mn_per_m": r.surface_tension, "beam_count": r.beam_count,
            "contact_lines_per_beam": r.contact_lines_per_beam, "surface_force_mn": r.surface_force,
            "implied_max_lift_mn": r.implied_max_lift, "weight_mn": r.weight,
            "lift_to_weight": r.lift_to_weight, "can_hover": r.can_hover}


UNITS = {"surface_tension_mn_per_m": "mN/m", "surface_force_mn": "mN", "implied_max_lift_mn": "mN", "weight_mn": "mN"}


@analysis("surface-tension", params=st.SurfaceParams, sweeps=True)
def surface_budget(ctx) -> Result:
    """Surface force n_b · n_l · γ L, the maximum lift it implies (÷ 2.1), and whether that lift can carry the robot."""
    sol = st.solve(ctx.params)
    eq6, four = sol.eq6, sol.four_beams
    readings = ctx.map(st.reading, ctx.points())
    res = Result()
    res.add_table("surface_budget", pd.DataFrame([_row(r) for r in readings]), units=UNITS)
    res.add_value("eq6_surface_force", eq6.surface_force, "N", description="2γL, one beam")
    res.add_value("eq6_implied_max_lift", eq6.implied_max_lift, "N")
    res.add_value("eq6_lift_to_weight", eq6.lift_to_weight, "1")
    res.add_value("eq6_can_hover", float(eq6.can_hover), "1", derived_from=("eq6_lift_to_weight",))
    res.add_value("four_beam_surface_force", four.surface_force, "N")
    res.add_value("four_beam_implied_max_lift", four.implied_max_lift, "N")
    res.add_value("four_beam_lift_to_weight", four.lift_to_weight, "1")
    res.add_value("four_beam_can_hover", float(four.can_hover), "1", derived_from=("four_beam_lift_to_weight",))
    res.add_value("nominal_lift_to_weight", sol.nominal.lift_to_weight, "1")
    res.add_value("weight", sol.nominal.weight, "N")
    res.add_value("contact_lengths_needed", sol.contact_lengths_needed, "1",
                  description="beam-lengths of contact line needed for the implied lift to equal the weight")
    ok = [r for r in readings if r.can_hover]
    res.notes.append(
        f"Eq. 6 as printed (2γL, one beam) gives {fmt_q(eq6.surface_force, 'mN', '.3f')} and a maximum lift of "
        f"{fmt_q(eq6.implied_max_lift, 'mN', '.3f')} = {eq6.lift_to_weight:.2f}× the weight: the robot could not fly.")
    res.notes.append(
        f"For the implied lift to reach the weight, the contact line must total {sol.contact_lengths_needed:.1f} "
        f"beam lengths; {len(ok)} of {len(readings)} swept readings manage it: " + "; ".join(
            f"γ={fmt_q(r.surface_tension, 'mN/m')}, {r.beam_count} beams × {r.contact_lines_per_beam} lines "
            f"({r.lift_to_weight:.2f}×)" for r in ok) + ".")
    return res
