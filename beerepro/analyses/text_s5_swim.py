"""Text S5: the 10-DOF swimming and flying model, one run from rest (experiment ``swim``).

The parameters shared by ``swim``, ``swim-sweep`` (:mod:`.text_s5_sweep`) and ``hover``
(:mod:`.text_s5_hover`) are declared once, by the physics: :class:`RobotSpec` (the robot as the
spec states it) and :class:`RunSettings` (how a run is made).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import pandas as pd

from beerepro.errors import SpecError
from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..params import declarations
from ..physics.dynamics import kernels, scenarios
from ..physics.dynamics.params import Planform, RobotParams, RobotSpec
from ..physics.dynamics.scenarios import RunSettings
from ..physics.dynamics.simulate import (SUMMARY_ANGLES, TRAJECTORY_ANGLES, cycle_mean_wing_force, summarize,
                                         trajectory_columns)
from ..plots import text_s5_swim as _figures  # noqa: F401  (registers the figures)
from . import resolution as rz

SUMMARY_KEYS = SUMMARY_ANGLES + ("mean_ascent_speed_mps", "stable")
PLANFORM_COLUMNS = ("span_fraction", "chord_fraction")
#: the units the Text S5 tables write their angles (rad in the physics) and speeds in
ANGLE_UNIT, SPEED_UNIT = "deg", "m/s"
WING_LOAD_UNITS = {f"force_{a}_mn": "mN" for a in "xyz"} | {f"torque_{a}_unm": "uN*m" for a in "xyz"}


def written(df: pd.DataFrame, angles) -> tuple[pd.DataFrame, dict[str, str]]:
    """``df`` (SI, as the physics returns it) with each of ``angles`` named as the tables write it
    (``pitch_amplitude`` -> ``pitch_amplitude_deg``), and the unit of every angle and ``*_mps`` column."""
    t = df.rename(columns={a: f"{a}_deg" for a in angles})
    units = {f"{a}_deg": ANGLE_UNIT for a in angles if a in df.columns}
    return t, units | {c: SPEED_UNIT for c in t.columns if str(c).endswith("_mps")}
PLANFORM_INPUT = {"planform": Input(PLANFORM_COLUMNS, doc="wing outline: chord / mean chord against span fraction",
                                    ranges={"span_fraction": (0.0, 1.0, "of the span"),
                                            "chord_fraction": (0.0, 10.0, "of the mean chord")},
                                    optional=True)}


@dataclass(frozen=True)
class SwimParams(RobotSpec, RunSettings):
    """The robot (:class:`RobotSpec`) and how it is run (:class:`RunSettings`)."""


def planform(ctx) -> Planform | None:
    """The optional planform input as a checked :class:`Planform` (None: the default outline)."""
    if "planform" not in ctx.data:
        return None
    df = ctx.data["planform"]
    pf = Planform(tuple(df["span_fraction"].astype(float)), tuple(df["chord_fraction"].astype(float)))
    try:
        pf.validate()
    except ValueError as exc:
        raise ctx.data_error("planform", str(exc), key="chord_fraction") from None
    return pf


def robot(p: SwimParams, pf: Planform | None = None) -> RobotParams:
    """The model's constants of ``p``; a bad value is a SpecError naming its parameter."""
    try:
        P = p.robot_params(pf)
    except ValueError as exc:
        name = str(exc).split(" ")[0]  # the physics names the constant first, when there is one
        name = name if name in declarations(type(p)) else None
        raise SpecError(str(exc), key=name, param=name) from None
    if p.backend == "numba" and not kernels.available():
        raise SpecError("backend numba needs numba installed (pip install numba); use auto or numpy", key="backend",
                        param="backend")
    return P


def planform_table(P: RobotParams) -> pd.DataFrame:
    return pd.DataFrame({"span_fraction": P.planform.span, "chord_fraction": P.planform.chord})


PRINTED_VALUES = (  # (value name, key of printed.check_printed_equations, description)
    ("eq12_printed_skew", "eq12_printed_skew", "1 if eq. 12 as printed makes Ddot - 2C skew-symmetric"),
    ("eq12_corrected_skew", "eq12_corrected_skew", ""),
    ("eq22_printed_matches", "eq22_matches",
     "1 if eq. 22 as printed equals the derived right-wing velocity Jacobian"),
    ("eq23_printed_matches", "eq23_matches", ""),
    ("eq25_printed_matches", "eq25_matches", "eq. 25 with R_cf read as R_f"),
    ("eq26_printed_matches", "eq26_matches", ""),
    ("eq22_printed_error", "eq22_error", "largest relative error of eq. 22's printed columns at a random state"),
)


@analysis("swim", params=SwimParams, inputs=PLANFORM_INPUT, check=robot)
def swim(ctx) -> Result:
    """A swimming (or flying) run from rest: trajectory, Text S7.2 stability summary, figures."""
    p: SwimParams = ctx.params
    P = robot(p, planform(ctx))
    r = scenarios.swim(P, p, ctx.rng())
    sim, summ = r.sim, r.summary
    res = Result()
    res.add_table("trajectory", *written(pd.DataFrame(trajectory_columns(sim)), TRAJECTORY_ANGLES))
    res.add_table("summary", *written(pd.DataFrame([{k: summ[k] for k in SUMMARY_KEYS}]), SUMMARY_ANGLES))
    res.add_table("status", pd.DataFrame([{
        "status": sim.status, "message": sim.message, "simulated_s": sim.t_end, "requested_s": p.duration,
        "solver": sim.method, "rhs_evaluations": sim.nfev}]))
    F, G = r.wing_force, r.wing_torque
    res.add_table("wing_loads", pd.DataFrame({
        "t_s": sim.t, "force_x_mn": F[:, 0], "force_y_mn": F[:, 1], "force_z_mn": F[:, 2],
        "torque_x_unm": G[:, 0], "torque_y_unm": G[:, 1], "torque_z_unm": G[:, 2]}), units=WING_LOAD_UNITS)
    res.add_table("planform", planform_table(P))
    # the wing scale is calibrated (hover lift at 265 Hz balances 175 mg), so every dynamic result rests on it
    basis = "calibrated"
    fine = fine_run(ctx, P, p)
    rtol_f = p.rtol / rz.RTOL_FACTOR
    near = nearby_run(ctx, P, p) if fine else None
    reso = rz.row_resolution(summ, fine[0], rtol_f, near[0]) if fine else dict.fromkeys(rz.SUMMARY_SI, 0.0)
    for name in SUMMARY_ANGLES:
        res.add_value(name, summ[name], "rad", basis=basis, resolution=reso[name] if fine else None,
                      description=f"resolution: {rz.HOW}" if name == "max_abs_pitch" else "")
    res.add_value("mean_ascent_speed", summ["mean_ascent_speed_mps"], "m/s", basis=basis,
                  resolution=reso.get("mean_ascent_speed_mps"))
    cond = rz.conditions(summ, reso, sim.status == "ok")
    res.add_value("stable", float(cond.stable == "holds"), "1", basis=basis,
                  derived_from=("max_abs_pitch", "max_abs_roll", "mean_ascent_speed"),
                  description="both Text S7.2 conditions hold beyond the numerical resolution over a complete run")
    res.add_value("upright", float(cond.complete and cond.upright == "holds"), "1", basis=basis,
                  derived_from=("max_abs_pitch", "max_abs_roll"),
                  description="first Text S7.2 condition only: max |pitch|, |roll| < 90 deg beyond the numerical "
                              "resolution over a complete run")
    if fine:
        res.explain("upright", rz.flat_sentence(rz.Conditions(cond.complete, cond.upright, "holds", "")) + cond.text + ".")
        res.explain("stable", rz.flat_sentence(cond) + cond.text + ".")
    res.add_value("run_complete", float(sim.status == "ok"), "1")
    res.add_timing("wall_time_per_simulated_second", sim.wall_s / max(sim.t_end, 1e-12))
    wing_force = r.mean_wing_vertical_force
    fz_fine = fine[1] if fine else None
    res.add_value("mean_wing_vertical_force", float("nan") if wing_force is None else wing_force, "N",
                  resolution=rz.worse(rz.error(wing_force, fz_fine, rtol_f),
                                      rz.spread(wing_force, near[1] if near[1] is not None else math.nan))
                  if wing_force is not None and fz_fine is not None else None, description="cycle mean over the steady window (NaN if the run is shorter)")
    res.add_value("net_weight", r.net_weight, "N", description="weight net of buoyancy")
    for name, key, desc in PRINTED_VALUES:
        res.add_value(name, float(r.printed[key]), "1", description=desc, derived_from=())  # printed vs derived form
    res.notes.append(
        f"{p.frequency:g} Hz in a fluid of {p.fluid_density:g} kg/m³ for {sim.t_end:.3g} s "
        f"(status {sim.status}; {sim.nfev} right-hand-side evaluations): "
        f"pitch amplitude {fmt_q(summ['pitch_amplitude'], 'deg', '.2f')}, "
        f"bias {fmt_q(summ['pitch_bias'], 'deg', '.2f')}, max |pitch| {fmt_q(summ['max_abs_pitch'], 'deg', '.2f')}, "
        f"max |roll| {fmt_q(summ['max_abs_roll'], 'deg', '.2g')}, "
        f"mean ascent speed {fmt_q(summ['mean_ascent_speed_mps'], 'cm/s', '.2f')} over the last {p.steady_periods} "
        f"periods; stable (Text S7.2) = {summ['stable']}.")
    if r.mean_wing_vertical_force is not None:
        res.notes.append(
            f"Cycle-mean vertical fluid force of the wings {fmt_q(r.mean_wing_vertical_force, 'mN', '.3f')} "
            f"against the weight net of buoyancy {fmt_q(r.net_weight, 'mN', '.3f')} (body drag balances the rest).")
    if sim.status != "ok":
        res.notes.append(f"The run did not complete: {sim.message}.")
    return res


def fine_run(ctx, P: RobotParams, p: SwimParams) -> tuple[dict, float | None] | None:
    """The same run at the fine settings of :mod:`.resolution`: (its summary, its cycle-mean vertical wing
    force or None).  None in the engine's nudged reruns, which compare values only (no resolution needed)."""
    if getattr(ctx, "nudged", False):
        return None
    with rz.timed(ctx):
        return _summary_and_force(scenarios.run(P, rz.fine_settings(p)), p.steady_periods, P.frequency)


def nearby_run(ctx, P: RobotParams, p: SwimParams) -> tuple[dict, float | None] | None:
    """The same run with the drive :data:`.resolution.PERTURBATION` larger, at the run's own settings: how
    far the last digits of the drive move it (chaos, where the hinge beats on its stop)."""
    if getattr(ctx, "nudged", False):
        return None
    with rz.timed(ctx):
        return _summary_and_force(scenarios.run(rz.perturbed(P), p), p.steady_periods, P.frequency)


def _summary_and_force(sim, periods: int, frequency: float) -> tuple[dict, float | None]:
    fz = cycle_mean_wing_force(sim, periods)[2] if sim.t_end >= periods / frequency else None
    return summarize(sim, periods), fz
