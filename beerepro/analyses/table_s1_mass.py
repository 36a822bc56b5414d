"""Table S1: components' masses summed against the robot's stated masses (experiment ``table-s1``)."""
from __future__ import annotations

import pandas as pd

from beerepro.engine.spec.data import header_lines
from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.quantities import fmt_q, si_of
from beerepro.engine.store.result import Result
from beerepro.errors import SpecError

from ..physics import mass
from ..plots import table_s1_mass as _figures  # noqa: F401  (registers the figure)

#: more of one component than any insect-scale robot could carry is a typo, not a mass budget
MAX_QUANTITY = 1000
#: a component heavier than a kilogram is no part of a 175 mg robot
MAX_MASS_MG = 1e6


def _check_rows(ctx, df) -> None:
    """Refuse a component row whose low end lies above its high end (file:line: column: what); a quantity
    that is no whole number of pieces, and a mass outside 0..MAX_MASS_MG, are refused on reading (the
    input's declared ranges)."""
    path = ctx.resolved.inputs.get("data")
    first = len(header_lines(path)) + 2 if path is not None else 2  # 1-based line of the first data row
    where = str(path) if path is not None else "data"
    for i, r in enumerate(df.itertuples()):
        if r.mass_mg_low > r.mass_mg_high:
            raise SpecError(f"low end {r.mass_mg_low:g} mg is above the high end {r.mass_mg_high:g} mg",
                            where=f"{where}:{first + i}", key="mass_mg_low")


def _against(what: str, robot: float, lo: float, hi: float) -> str:
    """How ``what``, a robot of mass ``robot``, stands against the components' sum lo..hi (kg), in words that
    hold for either sign."""
    if robot > hi:
        return (f"{what} is {fmt_q(robot, 'mg')}, {fmt_q(robot - hi, 'mg', '.1f')} more than the largest sum "
                "(wiring, tethers?)")
    if robot < lo:
        return (f"{what} is {fmt_q(robot, 'mg')}, {fmt_q(lo - robot, 'mg', '.1f')} less than the smallest sum: the "
                "table holds more than the robot")
    return f"{what} is {fmt_q(robot, 'mg')}, within the sum's range"


@analysis("table-s1", params=mass.MassParams,
          inputs={"data": Input(("component", "quantity", "mass_mg_low", "mass_mg_high"), text=("component",), key=("component",),
                                integer=("quantity",), ranges={"quantity": (0, MAX_QUANTITY, "(pieces)"),
                                                               "mass_mg_low": (0.0, MAX_MASS_MG, "mg"),
                                                               "mass_mg_high": (0.0, MAX_MASS_MG, "mg")})})
def mass_budget(ctx) -> Result:
    """Sum quantity × mass over the components (low and high ends of stated ranges)."""
    p: mass.MassParams = ctx.params
    _check_rows(ctx, ctx.data["data"])
    comps = [mass.Component(r.component, int(r.quantity), si_of(r.mass_mg_low, "mg"), si_of(r.mass_mg_high, "mg"))
             for r in ctx.data["data"].itertuples()]
    sol = mass.solve(p, comps)
    lo, hi = sol.total_low, sol.total_high
    table = pd.DataFrame({
        "component": [c.name for c in comps],
        "quantity": [c.quantity for c in comps],
        "total_mg_low": [c.total_low for c in comps],
        "total_mg_high": [c.total_high for c in comps],
    })
    table.loc[len(table)] = ["TOTAL", sol.total_quantity, lo, hi]
    res = Result()
    res.add_table("mass_budget", table, units={"total_mg_low": "mg", "total_mg_high": "mg"})
    b = ctx.basis("data")
    res.add_value("total_mass_low", lo, "kg", basis=b)
    res.add_value("total_mass_high", hi, "kg", basis=b)
    res.add_value("total_mass_mid", sol.total_mid, "kg", basis=b)
    for label, short in (("hover", sol.shortfall_hover), ("model", sol.shortfall_model)):
        res.add_value(f"shortfall_{label}", short, "kg", basis=b,
                      description=f"{label} mass minus the largest component sum")
    res.notes.append(f"Components sum to {fmt_q(lo, 'mg', '.1f', bare=True)}–{fmt_q(hi, 'mg', '.1f')}; "
                     + "; ".join(_against(what, mass_, lo, hi) for what, mass_ in
                                 (("the hovering robot", p.hover_robot_mass), ("Table S2's model", p.model_robot_mass)))
                     + ".")
    return res
