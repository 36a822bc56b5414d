"""Text S7.2: upright stability of eq. 62 over frequency × stroke amplitude (experiment ``stability-map``)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..params import quantity
from ..plots import text_s7_eq62 as _figures  # noqa: F401  (registers the figures)
from .text_s7_sweep import SWEEP_UNITS, Eq62SweepParams, run_sweep


@dataclass(frozen=True)
class StabilityMapParams(Eq62SweepParams):
    max_pitch: float = quantity("deg", "Text S7.2 criterion: max |pitch| below this", positive=True)


@analysis("stability-map", params=StabilityMapParams, sweeps=True)
def stability_map(ctx) -> Result:
    """Upright stability (max |θ| < 90° on an attracting periodic orbit) over frequency × stroke amplitude."""
    p: StabilityMapParams = ctx.params
    res = Result()
    table = run_sweep(ctx, ctx.points(), p.batch_size)
    stable = (table["status"] == "periodic") & (table["max_abs_pitch_deg"] < p.max_pitch)
    table["upright_stable"] = stable
    res.add_table("stability_map", table, units=SWEEP_UNITS)
    # resolution: points whose max |θ| lies within the shooting's own step-doubled accuracy (plus its
    # tolerance) of the criterion could fall on either side of it
    margin = np.abs(table["max_abs_pitch_deg"].to_numpy(float) - p.max_pitch)
    slack = np.nan_to_num(table["accuracy_rad"].to_numpy(float), nan=0.0) + p.tolerance
    border = (table["status"] == "periodic").to_numpy() & (margin <= slack)
    res.add_value("stable_fraction", float(stable.mean()), "1", resolution=float(border.mean()),
                  description="resolution: the share of points whose max |θ| is within the shooting's step-doubled "
                              "accuracy (plus its tolerance) of the criterion")
    if border.any():
        res.notes.append(f"{int(border.sum())} of {len(table)} points are within the numerical accuracy of the "
                         f"{fmt_q(p.max_pitch, 'deg')} criterion: their side of it is not resolved.")
    un = table[~stable]
    res.add_value("smallest_unstable_stroke", float(un["stroke_amplitude_deg"].min()) if len(un) else math.nan, "rad")
    if len(un):
        over = un[un["status"] == "periodic"]
        reasons = ", ".join(f"{k}: {v}" for k, v in un["status"].value_counts().sort_index().items())
        res.notes.append(
            f"{len(un)} of {len(table)} points fail the criterion; the smallest failing stroke amplitude is "
            f"{fmt_q(un['stroke_amplitude_deg'].min(), 'deg')} (status of the failing points: {reasons}; "
            f"{len(over)} of them have an attracting orbit that swings past {fmt_q(p.max_pitch, 'deg')}).")
    fine = table[table["steps_per_period"] > p.steps_per_period]
    if len(fine):
        res.notes.append(f"{len(fine)} points needed more than {p.steps_per_period} RK4 steps per period "
                         "to pass the accuracy check (large strokes stiffen the wing-drag coupling).")
    res.notes.append("Because every dynamic term of eq. 62 scales with f² at a fixed α0, the boundary is nearly "
                     "independent of frequency above ω0 = √(F_b,b l / A0): it is set by the stroke amplitude.")
    return res
