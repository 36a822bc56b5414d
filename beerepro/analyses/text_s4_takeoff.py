"""Text S4 / Fig. S6 D/E: take-off speeds from tracked trials, group statistics, reductions."""
from __future__ import annotations

import re

import numpy as np
import pandas as pd

from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..physics.takeoff import speed as sp
from ..physics.takeoff.signals import DataError
from ..plots import text_s4_takeoff as _figures  # noqa: F401  (registers the figures)

COLUMNS = ("trial", "group", "t_s", "x_m", "z_m")
SIGNAL_COLUMN = {"time": "t_s", "position": "z_m"}
#: plausible ranges of a tracked take-off: a video of hours at most, a robot within 100 m of its start
RANGES = {"t_s": (-1e4, 1e4, "s"), "x_m": (-1e2, 1e2, "m"), "z_m": (-1e2, 1e2, "m")}
REDUCTIONS = ("vz_reduction_chamber", "vx_reduction_robot", "vz_reduction_robot")  # the values the paper states
EXAMPLES = ("chamber-sealed", "chamber-openings")
TRIAL_UNITS = {"window_start_ms": "ms", "window_end_ms": "ms", "rms_residual_x_um": "um", "rms_residual_z_um": "um"}


def snake(name: str) -> str:
    return re.sub(r"[^0-9a-zA-Z]+", "_", str(name)).strip("_").lower()


def read_trials(ctx, name: str = "data") -> list[sp.Trial]:
    """The tracked trials of input ``name``, each in one group."""
    df = ctx.data[name]
    df = df.assign(trial=df["trial"].astype(str), group=df["group"].astype(str))
    trials = []
    for trial, d in df.groupby("trial", sort=False):
        groups = d["group"].unique()
        if len(groups) != 1:
            raise ctx.data_error(name, f"trial {trial} is in more than one group ({', '.join(groups)})", key="group")
        trials.append(sp.Trial(trial, groups[0], d["t_s"].to_numpy(), d["x_m"].to_numpy(), d["z_m"].to_numpy()))
    return trials


def reduction_stem(r: sp.Reduction) -> str:
    a, b = r.from_group, r.to_group
    return snake(a[: -len("sealed")]) if a.endswith("sealed") and b.endswith("openings") else f"{snake(a)}_to_{snake(b)}"


@analysis("takeoff-speed", params=sp.TakeoffSpeedParams, inputs={"data": Input(COLUMNS, text=("trial", "group"), ranges=RANGES)})
def takeoff_speed(ctx) -> Result:
    """Initial horizontal and vertical speed of each tracked trial, group mean ± std, and the percent
    reductions between groups with bootstrap intervals."""
    p: sp.TakeoffSpeedParams = ctx.params
    basis = ctx.basis("data")
    trials = read_trials(ctx)
    try:
        sol = sp.solve(p, trials, ctx.rng())
    except DataError as exc:
        raise ctx.data_error("data", str(exc), key=SIGNAL_COLUMN.get(exc.signal, "t_s")) from None
    res = Result()
    per = pd.DataFrame([{"trial": tf.trial, "group": tf.group, "vx_mps": f.vx, "vz_mps": f.vz,
                         "vx_stderr_mps": f.vx_stderr, "vz_stderr_mps": f.vz_stderr, "speed_mps": tf.speed,
                         "window_start_ms": f.t_start, "window_end_ms": f.t_end, "n_points": f.n_points,
                         "rms_residual_x_um": f.rms_x, "rms_residual_z_um": f.rms_z,
                         "drag_correction_vz_mps": f.drag_correction_z} for tf in sol.fits for f in [tf.fit]])
    res.add_table("takeoff_speed", per, units=TRIAL_UNITS)
    lines = ["[[Model]] x = x0 + vx s + a_x s²/2, z = z0 + vz s + a_z s²/2 (a: gravity + air drag, known)",
             f"    window: {fmt_q(p.fit_window, 'ms')} after a {fmt_q(p.clearance_height, 'mm')} rise",
             "[[Trials]]   trial      group                n   vx (m/s)            vz (m/s)            rms z (um)"]
    for r in per.itertuples():
        lines.append(f"    {r.trial:<10} {r.group:<20} {r.n_points:>3}  {r.vx_mps:+.4f} +/- {r.vx_stderr_mps:.4f}  "
                     f"{r.vz_mps:+.4f} +/- {r.vz_stderr_mps:.4f}  {fmt_q(r.rms_residual_z_um, 'um', '.1f', bare=True)}")
    res.add_text("fit report: take-off speeds", "\n".join(lines))
    for g in sol.groups:
        res.add_value(f"vx_mean_{snake(g.group)}", g.vx_abs_mean, "m/s", basis=basis, description=f"mean |vx|, {g.group}")
        res.add_value(f"vz_mean_{snake(g.group)}", g.vz_mean, "m/s", basis=basis, description=f"mean vz, {g.group}")
        res.add_value(f"n_trials_{snake(g.group)}", g.n_trials, "1", basis=basis)
        if g.single:
            res.notes.append(f"Group {g.group} has one trial ({g.first_trial}): its speeds are reported as measured, "
                             "not averaged, and it has no standard deviation.")
    res.add_table("group_stats", pd.DataFrame([
        {"group": g.group, "n_trials": g.n_trials, "vx_abs_mean_mps": g.vx_abs_mean, "vx_abs_std_mps": g.vx_abs_std,
         "vz_mean_mps": g.vz_mean, "vz_std_mps": g.vz_std,
         "note": "single trial: its value, not an average; no std" if g.single else ""} for g in sol.groups]))
    one = "a group has one trial: its scatter is unknown, only its fit error enters the interval"
    reductions = pd.DataFrame([
        {"from_group": r.from_group, "to_group": r.to_group, "axis": r.axis, "reduction_pct": r.reduction_pct,
         "ci_low_pct": r.ci_low_pct, "ci_high_pct": r.ci_high_pct, "confidence": r.confidence,
         "note": one if r.one_trial_group else ""} for r in sol.reductions],
        columns=["from_group", "to_group", "axis", "reduction_pct", "ci_low_pct", "ci_high_pct", "confidence", "note"])
    for r in sol.reductions:
        name = f"{'vx' if r.axis == 'horizontal' else 'vz'}_reduction_{reduction_stem(r)}"
        res.add_value(name, r.reduction_pct / 100, "1", basis=basis)
        for end, pct in (("low", r.ci_low_pct), ("high", r.ci_high_pct)):
            res.add_value(f"{name}_ci_{end}", pct / 100, "1", basis=basis,
                          description=f"{end} end of its {100 * r.confidence:g} % bootstrap interval")
    res.add_table("group_reductions", reductions)
    _paper_statements(res, sol, basis)
    res.add_table("example_tracks", pd.DataFrame(
        [{"trial": tr.name, "t_s": t, "rise_m": z - tr.z[0]}
         for tr in trials if tr.name in {g.first_trial for g in sol.groups[:4]} for t, z in zip(tr.t, tr.z)],
        columns=["trial", "t_s", "rise_m"]))
    # SI (s): what each fit had, and its sampling step; a track whose last sample falls short of the window's
    # end by more than one step ended early
    span = per["window_end_ms"] - per["window_start_ms"]
    step = span / (per["n_points"] - 1).clip(lower=1)
    short = per[span + 1.5 * step < p.fit_window]
    if len(short):
        worst = short.loc[(short["window_end_ms"] - short["window_start_ms"]).idxmin()]
        res.notes.append(
            f"WARNING: {len(short)} of {len(per)} trials end before the {fmt_q(p.fit_window, 'ms')} window does, so "
            f"their fits cover less (shortest: {worst['trial']}, "
            f"{fmt_q(worst['window_end_ms'] - worst['window_start_ms'], 'ms', '.3g')} over {int(worst['n_points'])} "
            "points); their speeds rest on fewer points than the others' (tables/takeoff_speed.csv gives each "
            "window).")
    res.notes.append(
        f"Speeds are the ballistic fit over {fmt_q(p.fit_window, 'ms')} (or the rest of a shorter track) after the "
        "tracked point has risen "
        f"{fmt_q(p.clearance_height, 'mm')}; gravity is in the model, air drag (k = ½ρC_DA/m = {sol.drag_per_mass:.3g} "
        f"1/m) is added as a known deceleration. It moves vz by at most {fmt_q(sol.max_drag_correction_vz, 'mm/s', '.2g')} "
        f"({sol.max_drag_correction_over_stderr:.2g} standard errors); median vz standard error "
        f"{fmt_q(sol.median_vz_stderr, 'mm/s', '.2g')}.")
    for r in reductions.itertuples():
        res.notes.append(f"{r.axis.capitalize()} speed {r.from_group} → {r.to_group}: {r.reduction_pct:.1f} % lower "
                         f"({100 * r.confidence:g} % bootstrap interval {r.ci_low_pct:.1f} to {r.ci_high_pct:.1f} %)"
                         + (f"; {r.note}" if r.note else "") + ".")
    if basis == "synthetic":
        res.notes.append(
            "The shipped trials are SYNTHETIC, generated to the paper's summary numbers (beerepro.synthetic.takeoff). "
            "Recovering them shows that the pipeline (tracked points → ballistic fits → group statistics) returns "
            "its inputs within the stated uncertainty; it is no evidence for the paper's numbers.")
    for nm in REDUCTIONS:
        hit = [r for r in sol.reductions if r.axis == ("horizontal" if nm.startswith("vx") else "vertical")
               and r.from_group.startswith(nm.split("_")[-1])]
        if hit:
            r = hit[0]
            res.explain(nm, f"fitted {r.reduction_pct:.1f} % ({100 * r.confidence:g} % CI {r.ci_low_pct:.1f}–"
                            f"{r.ci_high_pct:.1f} %).")
    return res


def _paper_statements(res: Result, sol: sp.TakeoffSpeedResult, basis: str) -> None:
    """The values the claims name, NaN (with a claim note) when the data lacks the groups."""
    for nm in ("vz_reduction_chamber", "vx_reduction_chamber", "vx_reduction_robot", "vz_reduction_robot"):
        if nm not in res.values:
            res.add_value(nm, float("nan"), "1", basis=basis, description="groups not in the data")
    for nm in REDUCTIONS:
        if not np.isfinite(res.values[nm].value):
            stem = nm.split("_")[-1]
            res.explain(nm, f"Not computed: the data has no {stem}-sealed and {stem}-openings groups.")
    for g in EXAMPLES:
        if sol.group(g) is None:
            res.explain(f"example_vz_{snake(g)}", f"Not computed: the data has no {g} group.")
    if not any(tf.group.startswith("chamber") for tf in sol.fits):
        res.explain("vz_over_vx_chamber", "Not computed: the data has no chamber-* groups.")
    res.add_value("vz_over_vx_chamber", sol.pooled_vz_over_vx("chamber"), "1", basis=basis,
                  description="pooled mean vz / pooled mean |vx| of the chamber trials")
    for g in EXAMPLES:
        st = sol.group(g)
        res.add_value(f"example_vz_{snake(g)}", st.first_vz if st else float("nan"), "m/s",
                      basis=basis, description=f"vz of the first {g} trial (the paper's example)")
    res.add_value("max_drag_correction_over_stderr", sol.max_drag_correction_over_stderr, "1", basis=basis)
