"""Text S4, eqs. 2–8: the impulse–momentum balance of take-off, solved for the water momentum p_w."""
from __future__ import annotations

import numpy as np
import pandas as pd

from beerepro.errors import SpecError
from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..physics.takeoff import momentum as mom
from ..physics.takeoff.signals import DataError
from ..plots import text_s4_momentum as _figures  # noqa: F401  (registers the figure)
from .text_s4_pressure import TRACE, TRACE_RANGES, calibrated_basis, trace_error, use_optional

#: plausible ranges of a tracked rise out of the water: a recording of hours at most, within 100 m
TRAJECTORY_RANGES = {"t_s": (-1e4, 1e4, "s"), "z_m": (-1e2, 1e2, "m")}

CASES = (("data", "pressure", "trajectory", ""),  # case, pressure input, trajectory input, value prefix
         ("reference", "reference_pressure", "reference_trajectory", "reference_"))
CURVE_POINTS = 300  # samples of each u(t) profile in tables/velocity_profiles.csv


def read_trajectory(ctx, name: str, p: mom.MomentumParams, case: mom.Case):
    """u(t) of trajectory input ``name`` if it takes part, else None."""
    if not use_optional(ctx, name):
        return None
    tr = ctx.data[name]
    if "trial" in tr.columns and tr["trial"].nunique() > 1:
        raise ctx.data_error(name, f"holds {tr['trial'].nunique()} trials; give one take-off", key="trial")
    try:
        return mom.trajectory_profile(tr["t_s"].to_numpy(), tr["z_m"].to_numpy(), smoothing=p.trajectory_smoothing,
                                      exit_time=case.exit_time)
    except DataError as exc:
        raise ctx.data_error(name, str(exc), key="t_s") from None


def solve_case(ctx, pname: str, tname: str, reference: bool) -> mom.CaseResult:
    p: mom.MomentumParams = ctx.params
    case = p.case(reference)
    df = ctx.data[pname]
    traj = read_trajectory(ctx, tname, p, case)
    if mom.chosen_profile(p.velocity_profile, traj is not None) == "trajectory" and traj is None:
        raise SpecError(f"'trajectory' needs a trajectory input ({tname}); or choose auto, impulse, linear or "
                        "constant", key="velocity_profile", param="velocity_profile")
    try:
        return mom.solve_case(p, case, df["t_s"].to_numpy(), df["pressure_pa"].to_numpy(), traj)
    except DataError as exc:
        raise trace_error(ctx, pname, exc) from None


@analysis("water-momentum", params=mom.MomentumParams, inputs={
    "pressure": Input(TRACE, ranges=TRACE_RANGES),
    "trajectory": Input(("t_s", "z_m"), ranges=TRAJECTORY_RANGES, optional=True),
    "reference_pressure": Input(TRACE, ranges=TRACE_RANGES, optional=True),
    "reference_trajectory": Input(("t_s", "z_m"), ranges=TRAJECTORY_RANGES, optional=True),
})
def water_momentum(ctx) -> Result:
    """Integrate every force of eq. 2 over [0, t_exit] and solve for the water momentum p_w; report each
    term's impulse, how p_w depends on the assumed velocity history, and what the robot mass changes."""
    p: mom.MomentumParams = ctx.params
    res = Result()
    cases = [CASES[0]]
    if use_optional(ctx, "reference_pressure"):
        cases.append(CASES[1])
    elif use_optional(ctx, "reference_trajectory"):
        raise SpecError("a reference trajectory needs a reference pressure trace (reference_pressure) as well",
                        param="reference_trajectory", origin="input", key="reference_trajectory")
    out: dict[str, mom.CaseResult] = {}
    budget_rows, prof_rows, mass_rows, curve_rows = [], [], [], []
    for label, pname, tname, pre in cases:
        c = out[label] = solve_case(ctx, pname, tname, label == "reference")
        basis = calibrated_basis(ctx, pname)
        b, cs = c.budget, c.case
        for term in mom.TERMS:
            budget_rows.append({"case": label, "term": term, "impulse_n_s": b.terms[term],
                                "impulse_mn_s": b.terms[term],
                                "fraction_of_explosion": b.terms[term] / b.terms["explosion"]})
        for kind, bb in c.budgets.items():
            prof_rows.append({"case": label, "profile": kind, "used": kind == c.used,
                              "viscous_mn_s": bb.terms["viscous"], "drag_mn_s": bb.terms["drag"],
                              "net_impulse_mn_s": bb.net_impulse, "water_momentum_mn_s": bb.water_momentum,
                              "robot_fraction_pct": 100 * bb.robot_momentum / bb.net_impulse})
            s = np.linspace(0, cs.exit_time, CURVE_POINTS)
            curve_rows.append(pd.DataFrame({"case": label, "profile": kind, "t_s": s,
                                            "u_mps": np.asarray(c.profiles[kind](s), dtype=float)}))
        for mr in c.masses:
            bm = mr.budget
            mass_rows.append({"case": label, "mass": mr.name, "mass_mg": mr.mass,
                              "robot_momentum_mn_s": bm.robot_momentum,
                              "water_momentum_mn_s": bm.water_momentum,
                              "robot_fraction_pct": 100 * bm.robot_momentum / bm.net_impulse,
                              "stated_robot_fraction_pct": 100 * mr.stated_robot_fraction})
        lo, hi = c.profile_spread
        vals = {
            "water_momentum": (b.water_momentum, "N*s"), "net_impulse": (b.net_impulse, "N*s"),
            "robot_momentum": (b.robot_momentum, "N*s"), "explosion_impulse": (b.terms["explosion"], "N*s"),
            "drag_impulse": (b.terms["drag"], "N*s"),
            "eq8_water_momentum": (b.eq8_water_momentum, "N*s"), "eq8_exit_speed": (c.eq8_exit_speed, "m/s"),
            "momentum_fraction": (b.robot_momentum / b.net_impulse, "1"),
            "water_momentum_profile_min": (lo, "N*s"), "water_momentum_profile_max": (hi, "N*s"),
            "other_terms_over_explosion": (c.other_terms_over_explosion, "1"),
            "peak_explosion_force": (c.events.peak * p.top_area, "N"),
            "mean_explosion_force_first_ms": (c.mean_explosion_force_first_ms, "N"),
        }
        for k, (v, u) in vals.items():
            res.add_value(f"{pre}{k}", v, u, basis=basis)
        _case_notes(res, label, ctx.input_path(pname).name, c)
    for pre, reference in (("", False), ("reference_", True)):  # the paper's own numbers: no data needed
        st = mom.stated_balance(p.case(reference))
        res.add_value(f"{pre}stated_momentum_fraction", st.momentum_fraction, "1",
                      description="m v_exit / (m v_exit + p_w) from the paper's own numbers")
        res.add_value(f"{pre}stated_mean_explosion_force", st.mean_explosion_force, "N",
                      description="(m v_exit + p_w) / t_exit from the paper's own numbers")
        res.add_value(f"{pre}mass_for_10pct", st.mass_for_10pct, "kg",
                      description="largest mass for which m v / (m v + p_w) <= 10 % with the paper's p_w")
    if "reference" not in out:
        for k in ("water_momentum", "net_impulse", "robot_momentum", "momentum_fraction",
                  "mean_explosion_force_first_ms", "eq8_exit_speed"):
            res.add_value(f"reference_{k}", float("nan"), res.values[k].unit, basis=calibrated_basis(ctx, "pressure"),
                          description="no reference trace")
        res.notes.append("No reference pressure trace: the reference case is not computed (its values are NaN).")
        for name in ("reference_water_momentum", "reference_mean_explosion_force_first_ms", "reference_eq8_exit_speed"):
            res.explain(name, "Not computed: no reference pressure trace was given.")
    res.add_table("impulse_budget", pd.DataFrame(budget_rows), units={"impulse_mn_s": "mN*s"})
    res.add_table("profile_sensitivity", pd.DataFrame(prof_rows),
                  units={c: "mN*s" for c in ("viscous_mn_s", "drag_mn_s", "net_impulse_mn_s", "water_momentum_mn_s")})
    ms = pd.DataFrame(mass_rows)
    res.add_table("mass_sensitivity", ms, units={"mass_mg": "mg", "robot_momentum_mn_s": "mN*s",
                                                 "water_momentum_mn_s": "mN*s"})
    res.add_table("velocity_profiles", pd.concat(curve_rows, ignore_index=True))
    for label in out:
        d = ms[ms["case"] == label]
        spread = d['water_momentum_mn_s'].max() - d['water_momentum_mn_s'].min()
        res.notes.append(f"{label}: across masses {fmt_q(d['mass_mg'].min(), 'mg', bare=True)}–"
                         f"{fmt_q(d['mass_mg'].max(), 'mg')}, p_w moves by {fmt_q(spread, 'uN*s', '.0f')} and the "
                         f"stated robot share stays {d['stated_robot_fraction_pct'].min():.1f}–"
                         f"{d['stated_robot_fraction_pct'].max():.1f} %: no claim depends on which mass is used.")
    if any(ctx.basis(n) == "synthetic" for _, n, _, _ in cases):
        res.notes.append("The shipped traces are SYNTHETIC and calibrated so that eq. 2 with the default (impulse) "
                         "profile gives the paper's p_w: p_w is then a round trip; the profile spread, the 10 % "
                         "statement and eq. 8 are what the run tests.")
    return res


def _case_notes(res: Result, label: str, file: str, c: mom.CaseResult) -> None:
    b, cs, st = c.budget, c.case, c.stated
    lo, hi = c.profile_spread
    te, ve, m = cs.exit_time, cs.exit_speed, cs.robot_mass
    traj = ""
    if "trajectory" in c.profiles:
        traj = (f" Note: the trajectory gives u(t_exit) = {float(c.profiles['trajectory'](te)):.3g} m/s against "
                f"v_exit = {ve:.3g} m/s.")
    def mns(v, fmt, bare=True):  # an impulse in mN·s
        return fmt_q(v, "mN*s", fmt, bare=bare)

    res.notes.append(
        f"{label} ({file}; t_exit {fmt_q(te, 'ms')}, v_exit {ve:g} m/s, m {fmt_q(m, 'mg')}, "
        f"u(t): {c.used}): explosion {mns(b.terms['explosion'], '.3f')}, viscous {mns(b.terms['viscous'], '.4f')}, "
        f"drag {mns(b.terms['drag'], '.3f')}, surface tension {mns(b.terms['surface_tension'], '.4f')}, gravity "
        f"{mns(b.terms['gravity'], '.4f', False)} → net {mns(b.net_impulse, '.3f', False)}, robot "
        f"{mns(b.robot_momentum, '.3f', False)} ({100 * b.robot_momentum / b.net_impulse:.1f} % of net), p_w = "
        f"{mns(b.water_momentum, '.3f', False)} "
        f"(eq. 8: {mns(b.eq8_water_momentum, '.3f')}). Across u(t) profiles p_w spans {mns(lo, '.3f')}–"
        f"{mns(hi, '.3f', False)}. The pressure first falls below zero {fmt_q(c.events.t_fall, 'ms', '.3f')} after "
        f"ignition, {'before' if c.events.t_fall < te else 'after'} exit." + traj)
    res.notes.append(
        f"{label}: with the paper's p_w = {fmt_q(cs.stated_water_momentum, 'mN*s')} and m = {fmt_q(m, 'mg')} the robot "
        f"carries {100 * st.momentum_fraction:.1f} % of the net impulse; it would be 10 % only below "
        f"{fmt_q(st.mass_for_10pct, 'mg', '.0f')}. Eq. 8 (explosion only) would give v_exit = "
        f"{c.eq8_exit_speed:.2f} m/s instead of {ve:g} m/s: the robot's "
        f"momentum is of the size of the neglected drag impulse, so 'explosion dominates' does not make eq. 8 a "
        f"good approximation of v_exit.")
