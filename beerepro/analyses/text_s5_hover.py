"""Text S5: the 10-DOF model in air at the flight frequency (experiment ``hover``)."""
from __future__ import annotations

import math

from dataclasses import dataclass

import pandas as pd

from beerepro.errors import SpecError
from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..params import flag
from ..physics.dynamics import scenarios
from ..plots import text_s5_hover as _figures  # noqa: F401  (registers the figure)
from . import resolution as rz
from .text_s5_swim import PLANFORM_INPUT, SwimParams, planform, robot


@dataclass(frozen=True, kw_only=True)
class HoverParams(SwimParams):
    clamp_body: bool = flag("hold the body fixed (tethered) so only the wings move")


LIFT_UNITS = {"stroke_amplitude_deg": "deg", "hinge_pitch_amplitude_deg": "deg", "mean_lift_mn": "mN",
              "weight_mn": "mN"}


@analysis("hover", params=HoverParams, inputs=PLANFORM_INPUT, check=robot)
def hover(ctx) -> Result:
    """The same model in air at the flight frequency: wing kinematics and cycle-mean lift against the weight."""
    p: HoverParams = ctx.params
    P = robot(p, planform(ctx))
    h = scenarios.hover(P, p, clamp_body=p.clamp_body)
    K = p.steady_periods
    if not h.complete:
        raise SpecError(f"the hover run did not reach {K} full periods ({h.sim.status}: {h.sim.message})",
                        key="duration", param="duration")
    res = Result()
    res.add_table("kinematics", pd.DataFrame({"phase": h.phase, **{f"{k}_deg": v for k, v in h.wing_angles.items()}}),
                  units={f"{k}_deg": "deg" for k in h.wing_angles})
    res.add_table("lift", pd.DataFrame([{
        "frequency_hz": p.frequency, "stroke_amplitude_deg": h.stroke_amplitude,
        "hinge_pitch_amplitude_deg": h.hinge_pitch_amplitude, "mean_lift_mn": h.mean_lift,
        "weight_mn": h.weight, "lift_to_weight": h.lift_to_weight}]), units=LIFT_UNITS)
    # numerical resolution: the same run at rtol/10 with twice the output samples (not in nudged reruns)
    f = near = None
    if not getattr(ctx, "nudged", False):
        with rz.timed(ctx):
            f = scenarios.hover(P, rz.fine_settings(p), clamp_body=p.clamp_body)
            # and with the drive a hair larger: where the hinge beats on its stop the lift is known no better
            near = scenarios.hover(rz.perturbed(P), p, clamp_body=p.clamp_body)
    rtol_f = p.rtol / rz.RTOL_FACTOR

    def err(name):
        if f is None or not f.complete:
            return None
        other = getattr(near, name) if near.complete else math.nan
        return rz.worse(rz.error(getattr(h, name), getattr(f, name), rtol_f), rz.spread(getattr(h, name), other))

    how = f"resolution: {rz.HOW}"
    res.add_value("stroke_amplitude", h.stroke_amplitude, "rad", basis="calibrated", resolution=err("stroke_amplitude"),
                  description=how)
    res.add_value("hinge_pitch_amplitude", h.hinge_pitch_amplitude, "rad", basis="calibrated",
                  resolution=err("hinge_pitch_amplitude"))
    r_lift = err("mean_lift")
    res.add_value("mean_lift", h.mean_lift, "N", basis="calibrated", resolution=r_lift)
    res.add_value("lift_to_weight", h.lift_to_weight, "1", basis="calibrated", resolution=err("lift_to_weight"))
    side = rz.margin(h.mean_lift, h.weight, 0.0 if r_lift is None else r_lift)
    res.add_value("lift_supports_weight", float(side == "above"), "1", basis="calibrated",
                  derived_from=("mean_lift",), description="cycle-mean lift above the weight beyond resolution")
    if r_lift is not None:
        res.explain("lift_supports_weight",
                    (f"Flat: lift − weight = {fmt_q(h.mean_lift - h.weight, 'mN', '+.3g')} is within the "
                     f"numerical resolution ({fmt_q(r_lift, 'mN', '.2g')}), so the model says neither that it "
                     "hovers nor that it does not. " if side == "flat" else "")
                    + f"Cycle-mean lift {fmt_q(h.mean_lift, 'mN', '.4g', bare=True)} ± {fmt_q(r_lift, 'mN', '.2g')} "
                      f"against the {fmt_q(h.weight, 'mN', '.4g')} weight.")
    res.notes.append(
        f"In a fluid of {p.fluid_density:g} kg/m³ at {p.frequency:g} Hz "
        f"({'body clamped' if p.clamp_body else 'free body'}), over the last {K} periods: stroke "
        f"±{fmt_q(h.stroke_amplitude, 'deg', '.1f')}, hinge pitch ±{fmt_q(h.hinge_pitch_amplitude, 'deg', '.1f')}, "
        f"cycle-mean lift {fmt_q(h.mean_lift, 'mN', '.3f')} = {h.lift_to_weight:.2f}× the "
        f"{fmt_q(P.total_mass, 'mg', '.0f')} weight ({fmt_q(h.weight, 'mN', '.3f')}).")
    return res
