"""Table S1: components' masses summed against the robot's stated masses."""
from __future__ import annotations

import pandas as pd

from ..engine.registry import Input, Q, analysis
from ..engine.result import Result
from ..physics.mass import Component, total_mass


@analysis("table-s1", params={
    "hover_robot_mass": Q("mg", "robot mass in Movie S1 / the main text", positive=True),
    "model_robot_mass": Q("mg", "robot mass m in Table S2", positive=True),
}, inputs={"data": Input(("component", "quantity", "mass_mg_low", "mass_mg_high"), text=("component",))})
def mass_budget(ctx) -> Result:
    """Sum quantity × mass over the components (low and high ends of stated ranges)."""
    df = ctx.data["data"]
    basis = ctx.basis("data")
    comps = [Component(r.component, int(r.quantity), r.mass_mg_low * 1e-6, r.mass_mg_high * 1e-6)
             for r in df.itertuples()]
    lo, hi = total_mass(comps)
    table = pd.DataFrame({
        "component": [c.name for c in comps],
        "quantity": [c.quantity for c in comps],
        "total_mg_low": [c.total_low * 1e6 for c in comps],
        "total_mg_high": [c.total_high * 1e6 for c in comps],
    })
    table.loc[len(table)] = ["TOTAL", int(table["quantity"].sum()), lo * 1e6, hi * 1e6]
    res = Result()
    res.add_table("mass_budget", table)
    b = "paper" if basis == "paper" else basis
    res.add_value("total_mass_low", lo, "kg", basis=b)
    res.add_value("total_mass_high", hi, "kg", basis=b)
    res.add_value("total_mass_mid", 0.5 * (lo + hi), "kg", basis=b)
    for label, m in (("hover", ctx.p["hover_robot_mass"]), ("model", ctx.p["model_robot_mass"])):
        res.add_value(f"shortfall_{label}", m - hi, "kg", basis=b,
                      description=f"{label} mass minus the largest component sum")
    res.notes.append(f"Components sum to {lo * 1e6:.1f}–{hi * 1e6:.1f} mg; the hovering robot is "
                     f"{ctx.p['hover_robot_mass'] * 1e6:g} mg ({(ctx.p['hover_robot_mass'] - hi) * 1e6:+.1f} mg "
                     f"beyond the largest sum); Table S2 uses {ctx.p['model_robot_mass'] * 1e6:g} mg.")
    return res
