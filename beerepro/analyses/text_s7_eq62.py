"""Text S7.2 / Fig. S12 D–F: the simplified pitch model under water (eq. 62), its periodic response
against flapping frequency and the readings of the paper's factor of three (experiment ``fig-s12``);
the calibration report of ``calibrate``."""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np
import pandas as pd

from beerepro.errors import SpecError
from beerepro.engine.claims import direction as dn
from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..params import quantity
from ..physics import stability as st
from ..physics.stability import factor_of_three as rd
from ..plots import text_s7_eq62 as _figures  # noqa: F401  (registers the figures)
from .text_s7_sweep import SWEEP_UNITS, Batching, rounded_in, run_sweep

#: the columns a run from rest adds to the sweep table (rad in the table), written in degrees
REST_UNITS = {c: "deg" for c in ("bias_averaged_balance_deg", "bias_from_rest_deg", "amplitude_from_rest_deg")}
#: the angle columns of the readings of the factor of three (rad in the table), written in degrees
READING_UNITS = {c: "deg" for c in ("amplitude_low_deg", "amplitude_high_deg", "bias_low_deg", "bias_high_deg")}
#: the yes/no values of Fig. S12 F's "decreases monotonically" (:func:`_monotonic_claims`)
MONOTONIC_VALUES = ("amplitude_monotonic_decreasing", "bias_monotonic_decreasing", "bias_from_rest_monotonic_decreasing")
#: the calibration grid's (R, R', α0) columns (SI in the table) and the units they are written in
GRID_UNITS = {"wing_span_mm": "mm", "mean_chord_mm": "mm", "stroke_amplitude_deg": "deg"}


@dataclass(frozen=True)
class Fig12Params(Batching, rd.FactorOfThreeParams):
    """Eq. 62 at its nominal point, the sweep's solver and batch limit, and the readings' settings (SI)."""

    visible_change: float = quantity("1", "smallest change over the sweep, as a share of the curve's mean level, "
                                     "that a reader of Fig. S12 F could see", positive=True, max=1)


def _check(p: Fig12Params) -> None:
    for lo, hi in (("wing_span_min", "wing_span_max"), ("mean_chord_min", "mean_chord_max"),
                   ("stroke_amplitude_min", "stroke_amplitude_max")):
        if getattr(p, lo) > getattr(p, hi):
            raise SpecError(f"{lo} must not exceed {hi}", key=lo, param=lo)
    if p.low_frequency >= p.high_frequency:
        raise SpecError("low_frequency must be below high_frequency", key="low_frequency", param="low_frequency")


def _failed_note(res: Result, table: pd.DataFrame) -> None:
    bad = table[table["status"] != "periodic"]
    if len(bad):
        res.notes.append("Sweep points without an attracting periodic orbit: " + "; ".join(
            f"f = {r.frequency_hz:g} Hz, α0 = {fmt_q(r.stroke_amplitude_deg, 'deg')} ({r.status})"
            for r in bad.itertuples())
            + ". They are marked in the table's status column; the rest of the sweep is unaffected.")


def _reading(name, amp, ratio, bias) -> dict:
    """One row of the readings table (angles in rad, written in degrees: READING_UNITS)."""
    return {"reading": name, "amplitude_low_deg": float(amp[0]), "amplitude_high_deg": float(amp[1]),
            "ratio": ratio, "bias_low_deg": float(bias[0]), "bias_high_deg": float(bias[1])}


def _with_rest_columns(p: Fig12Params, table: pd.DataFrame) -> pd.DataFrame:
    """The sweep table with what a run from rest shows beside each steady state: the e-folding time of
    the slowest Floquet mode, the bias the period-averaged balance predicts from the steady amplitude,
    and the mean and half peak-to-peak of θ over ``trace_duration`` from rest (Fig. S12 D/E's window)."""
    f = table["frequency_hz"].to_numpy()
    rest = rd.from_rest(p, f, p.trace_duration, n_steps=p.steps_per_period)
    out = table.copy()
    out["from_rest_error_rad"] = [float(f"{v:.2g}") for v in rest.error]
    out["slow_mode_time_s"] = np.round(rd.slow_mode_time(f, table["floquet_max_abs"]), 6)
    out["bias_averaged_balance_deg"] = rd.averaged_bias(p, table["pitch_amplitude_deg"].to_numpy())
    out["bias_from_rest_deg"] = rest.window.mean
    out["amplitude_from_rest_deg"] = rest.window.whole
    for col, unit in REST_UNITS.items():
        out[col] = rounded_in(out[col], unit, 7)
    return out


def _monotonic_claims(ctx, res: Result, p: Fig12Params, table: pd.DataFrame, steady: str) -> None:
    """Fig. S12 F's 'decreases monotonically', judged three ways over the sweep: the steady amplitude, the
    steady |bias|, and |mean θ| over the traces' window from rest.  A curve falls only when every step is
    beyond its numerical error (step doubling) and falls at every corner of the plausible box, and the
    whole fall is one a reader could see (``visible_change`` of its level)."""
    good = table[table["status"] == "periodic"].sort_values("frequency_hz")
    enough = len(good) >= 2 and len(good) == len(table)
    freqs = good["frequency_hz"].to_numpy()
    N, T = p.steps_per_period, p.trace_duration
    good = good.copy()
    good["from_rest_error_rad"] = good["from_rest_error_rad"].fillna(np.inf)
    # a run from rest stands for the model only once its start has decayed: a window shorter than the slow
    # mode's settling reads a transient, an artefact of the window, which can neither reproduce nor refute
    tau = good["slow_mode_time_s"].to_numpy(float)
    unsettled = int(np.sum(~(T >= rd.SETTLING_E_FOLDS * tau)))
    # the verdicts need the step doubling and the box corners; the curves' changes need neither, and a nudged
    # rerun asking for no verdict (engine/run/runner.Context.wants) gets the changes alone
    decide = ctx.wants(*MONOTONIC_VALUES)
    if len(freqs) and not decide:
        fine, c_amp, c_bias, rest_c = None, *(np.zeros((len(freqs), 0)) for _ in range(3))
    elif len(freqs):
        with ctx.timed("resolution_s"):
            fine = rd.step_doubled([p.at(f) for f in freqs], p)
        c_amp, c_bias = rd.corner_values(p, freqs)
        # the box corners of the runs from rest decide only a settled window's verdict: an unsettled one is
        # undecided whatever they show, so they are not solved (nor shown in its note)
        rest_c = (np.zeros((len(freqs), 0)) if unsettled
                  else rd.from_rest(p, freqs, T, n_steps=N, corners=True).window.mean)
    else:
        fine, c_amp, c_bias, rest_c = None, np.zeros((0, 8)), np.zeros((0, 8)), np.zeros((0, 8))
    amp = good["pitch_amplitude_deg"].to_numpy()
    bias = np.abs(good["pitch_bias_deg"].to_numpy())
    rest = np.abs(good["bias_from_rest_deg"].to_numpy())
    cases = (
        ("amplitude_monotonic_decreasing", "amplitude", "steady amplitude", amp,
         rd.resolution(amp, fine.amplitude, p.tolerance) if fine is not None else amp, c_amp, ("amplitude_low", "amplitude_high")),
        ("bias_monotonic_decreasing", "bias", "steady |bias|", bias,
         rd.resolution(bias, np.abs(fine.bias), p.tolerance) if fine is not None else bias, np.abs(c_bias),
         ("bias_low", "bias_high")),
        ("bias_from_rest_monotonic_decreasing", "bias_from_rest",
         f"|mean θ| over {T:g} s from rest", rest, good["from_rest_error_rad"].to_numpy(), np.abs(rest_c), ()),
    )
    res.add_value("from_rest_window_settled", float(len(tau) > 0 and unsettled == 0), "1", derived_from=(),
                  description=f"the {T:g} s window from rest outlasts {rd.SETTLING_E_FOLDS:g} e-folding times of the "
                              "slowest mode at every frequency of the sweep")
    for value, stem, label, coarse, r, corners, derived in cases:
        tr = dn.trend(coarse, r, corners, p.visible_change)  # the decision: engine/claims/direction.py
        total, level, seen, noise = tr.total, tr.level, tr.seen, tr.within_resolution
        res.add_value(f"{stem}_relative_change", total / level if level else math.nan, "1",
                      description=f"{label}: change over the sweep as a share of its mean")
        if not decide:
            continue
        holds = float(tr.monotonic(dn.FALLS, complete=enough))
        if not len(freqs):  # no point of the sweep settled on a periodic orbit: there is no curve to read
            holds = math.nan
            res.explain(value, f"No frequency of the sweep reached a periodic state (statuses: "
                               f"{', '.join(sorted(set(map(str, table['status']))))}), so the {label} has no curve "
                               "to read.")
        elif stem == "bias_from_rest" and unsettled:
            holds = math.nan
            res.explain(value, f"The {T:g} s window from rest is shorter than {rd.SETTLING_E_FOLDS:g} "
                               f"e-folding times of the slowest mode at {unsettled} of {len(tau)} frequencies (up to "
                               f"{np.nanmax(tau):.2g} s each), so the curve is a transient of the window, not the "
                               "model's bias; what follows describes that transient, at the nominal point only (the box corners "
                               "decide only a settled window's verdict, so they are not solved).")
        res.add_value(value, holds, "1",
                      derived_from=derived + (f"{stem}_relative_change", "visible_change")
                      + (("from_rest_window_settled",) if stem == "bias_from_rest" else ()),
                      description=f"{label} falling beyond the numerical error, at every corner of the plausible "
                                  "box, over every interval of the sweep, by a visible share of its level"
                                  + (", over a window that has settled" if stem == "bias_from_rest" else ""))
        if not len(freqs):
            continue
        kinds = tr.kinds
        n = {k: tr.count(k) for k in dn.KINDS}
        res.explain(value, f"Over {freqs[0]:g}–{freqs[-1]:g} Hz the {label} changes by "
                           f"{fmt_q(total, 'deg', '+.3g')} in all ({total / level:+.2%} of its mean "
                           f"{fmt_q(level, 'deg', '.3g')}; a change shows on the figure from {p.visible_change:.0%} of the level: "
                           f"{'visible' if seen else 'not visible, so the curve is flat'}); of {len(kinds)} "
                           f"intervals {n['falls']} fall, {n['rises']} rise and {n['flat']} are flat ({noise} "
                           f"within the numerical error, largest {fmt_q(float(r.max()) if r.size else math.nan, 'deg', '.2g')}"
                           + ("; the rest of one sign at some corners of the plausible R, R', α0 box and of the "
                              "other at others; a step counts only when every corner agrees)."
                              if n["flat"] > noise else ")."))
    if not decide:
        return
    res.explain("amplitude_monotonic_decreasing", steady)
    if len(freqs):
        _bias_finding(res, p, good, steady)


def _bias_finding(res: Result, p: Fig12Params, good: pd.DataFrame, steady: str) -> None:
    """Why the steady bias does not follow f, and what a run from rest shows instead (s7-bias-monotonic)."""
    pred, b = good["bias_averaged_balance_deg"].to_numpy(), good["pitch_bias_deg"].to_numpy()
    tau = good["slow_mode_time_s"].to_numpy()
    rest = good["bias_from_rest_deg"].to_numpy()
    f = good["frequency_hz"].to_numpy()
    res.add_value("bias_balance_error_max", float(np.max(np.abs(pred - b))), "rad",
                  description="largest |steady bias − asin(−τ_o / (F_b,b l J0(a)))| over the sweep")
    res.add_value("slow_mode_time_low_f", float(tau[0]), "s", description="slowest mode's e-folding time, lowest f")
    res.add_value("slow_mode_time_high_f", float(tau[-1]), "s",
                  description="slowest mode's e-folding time, highest f")
    text = (f"The steady bias is pinned by the period-averaged balance sin b = −τ_o / (F_b,b l J0(a)), where f "
            f"enters only through the amplitude a: that balance gives the steady bias within "
            f"{fmt_q(np.max(np.abs(pred - b)), 'deg', '.2g')} at every frequency. The slowest Floquet mode, the bias relaxing towards "
            f"it, decays with an e-folding time of {tau[0]:.2g} s at {f[0]:g} Hz and {tau[-1]:.2g} s at {f[-1]:g} Hz "
            f"(longer at high f), so a {p.trace_duration:g} s run from rest is far from the steady bias, and "
            f"further at high f: its mean θ is {fmt_q(rest[0], 'deg', '.3g')} at {f[0]:g} Hz and "
            f"{fmt_q(rest[-1], 'deg', '.3g')} at {f[-1]:g} Hz. "
            "Fig. S12 F's falling bias is what such a window shows (s7-bias-monotonic-from-rest), not the steady "
            "state. ")
    res.explain("bias_monotonic_decreasing", text + steady)
    res.explain("bias_from_rest_monotonic_decreasing", text)


@analysis("fig-s12", params=Fig12Params, sweeps=True, check=_check)
def fig_s12(ctx) -> Result:
    """Eq. 62 driven by eq. 61: steady pitch amplitude and bias against frequency (Fig. S12 F),
    θ(t) at two frequencies (S12 D/E), and the readings of the factor of three."""
    p: Fig12Params = ctx.params
    _check(p)
    res = Result()
    points = ctx.points()
    table = _with_rest_columns(p, run_sweep(ctx, points, p.batch_size))
    res.add_table("pitch_vs_frequency", table, units={**SWEEP_UNITS, **REST_UNITS})
    _failed_note(res, table)
    f_lo, f_hi = p.low_frequency, p.high_frequency
    # the same sweep read with a torque-limited stroke: α0(f) = α0 · f_high / f (capped at 180°)
    # (a table only, which the dependency pass's nudged reruns, comparing values alone, leave out)
    if not ctx.nudged:
        res.add_table("pitch_vs_frequency_torque_limited", run_sweep(ctx, rd.torque_limited_points(points, f_hi),
                                                                     p.batch_size), units=SWEEP_UNITS)

    # --- the model as printed, nominal assumptions, steady state
    sol = rd.solve(p, traces=not ctx.nudged)  # the traces are a figure's data, which a nudged rerun leaves out
    pair, ratio, cal, win = sol.pair, sol.ratio, sol.calibration, sol.window
    amp_lo, amp_hi = pair.amplitude
    bias_lo, bias_hi = pair.bias
    # numerical resolution by step doubling, and the spread over the plausible (R, R', α0) box
    with ctx.timed("resolution_s"):
        fine = rd.step_doubled([p.at(f_lo), p.at(f_hi)], p)
    r_amp = rd.resolution(pair.amplitude, fine.amplitude, p.tolerance)
    r_bias = rd.resolution(pair.bias, fine.bias, p.tolerance)
    pair_corners = rd.corner_values(p, [f_lo, f_hi])  # solved once: the spreads and the direction read them
    s_amp, s_bias = rd.spread_over_box(p, [f_lo, f_hi], pair_corners)
    res.add_value("amplitude_low", amp_lo, "rad", resolution=r_amp[0],
                  description=f"steady pitch amplitude at {f_lo:g} Hz")
    res.add_value("amplitude_high", amp_hi, "rad", resolution=r_amp[1],
                  description=f"steady pitch amplitude at {f_hi:g} Hz")
    res.add_value("bias_low", bias_lo, "rad", resolution=r_bias[0])
    res.add_value("bias_high", bias_hi, "rad", resolution=r_bias[1])
    res.add_value("amplitude_ratio", ratio, "1", resolution=ratio * (r_amp[0] / amp_lo + r_amp[1] / amp_hi),
                  description="amp(low f) / amp(high f), steady state")
    for name, spread in (("amplitude_spread_over_assumptions", s_amp), ("bias_spread_over_assumptions", s_bias)):
        res.add_value(name, float(np.nanmin(spread)) if np.isfinite(spread).any() else math.nan, "rad",
                      description="half the range over the (R, R', α0) box corners, smaller of the two frequencies")
    d_amp = amp_hi - amp_lo
    thr = r_amp[0] + r_amp[1]
    # the same difference at every corner of the plausible (R, R', α0) box: a direction holds only if
    # every corner agrees in sign (the difference, not the level, is what must be robust)
    c_amp_pair = pair_corners[0]
    d_corners = c_amp_pair[1] - c_amp_pair[0]
    res.add_value("amplitude_difference", d_amp, "rad", resolution=thr, derived_from=("amplitude_low", "amplitude_high"),
                  description="amp(high f) - amp(low f); resolution: numerical error by step doubling")
    for name, fn in (("amplitude_difference_min_over_box", np.min), ("amplitude_difference_max_over_box", np.max)):
        res.add_value(name, float(fn(d_corners)) if np.isfinite(d_corners).all() else math.nan, "rad",
                      description="amp(high f) - amp(low f) over the corners of the plausible (R, R', α0) box")
    mean_amp = 0.5 * (amp_lo + amp_hi)
    verdict = dn.change(d_amp, thr, d_corners, mean_amp, p.visible_change)  # the decision: engine/claims
    direction = verdict.kind
    res.add_value("visible_change", p.visible_change, "1",
                  description="smallest change a reader of Fig. S12 F could see, as a share of the curve's level")
    amps = ("amplitude_difference", "amplitude_difference_min_over_box", "amplitude_difference_max_over_box",
            "visible_change")
    res.add_value("text_direction_holds", float(direction == dn.RISES), "1", derived_from=amps,
                  description="amplitude lower at the low frequency (Text S7.2's wording), beyond resolution")
    res.add_value("caption_direction_holds", float(direction == dn.FALLS), "1", derived_from=amps,
                  description="amplitude lower at the high frequency (Fig. S12 E caption), beyond resolution")
    res.add_value("bias_nonzero", float(sol.bias_nonzero), "1", derived_from=("bias_low", "bias_high"),
                  description="|bias| above 0.1° at both frequencies")
    mu = np.abs(pair.multipliers).max(axis=1)
    steady = (f"Both are steady states (shooting; slowest Floquet multiplier {mu.min():.2f}–{mu.max():.2f} per "
              f"period, so a run from rest needs ~{sol.settling_periods_high:.0f} periods to settle).")
    if direction == dn.FLAT:
        lo_c, hi_c = ((float(np.nanmin(d_corners)), float(np.nanmax(d_corners))) if np.isfinite(d_corners).any()
                      else (math.nan, math.nan))
        why = {dn.NOT_VISIBLE: f"only {abs(d_amp) / mean_amp:.2%} of the mean amplitude, below the "
                               f"{p.visible_change:.0%} a reader of the figure could see",
               dn.WITHIN_RESOLUTION: f"within the numerical error ({fmt_q(thr, 'deg', '.2g')})",
               dn.CORNERS_DISAGREE: f"of one sign at some corners of the plausible R, R', α0 box and of the other "
                                    f"at others ({fmt_q(lo_c, 'deg', '+.3g')} to {fmt_q(hi_c, 'deg', '+.3g')})",
               }[verdict.why]
        text = (f"Flat: amp({f_hi:g} Hz) − amp({f_lo:g} Hz) = {fmt_q(d_amp, 'deg', '+.3g')} is {why}, so the "
                "model supports neither direction. ")
    else:
        text = (f"The model's amplitude {direction} from {f_lo:g} to {f_hi:g} Hz by "
                f"{fmt_q(abs(d_amp), 'deg', '.3g')}. ")
    for name in ("text_direction_holds", "caption_direction_holds"):
        res.explain(name, text + steady)
    _monotonic_claims(ctx, res, p, table, steady)
    res.add_value("buoyancy_weight_fraction", sol.buoyancy_weight_fraction, "1")
    res.add_value("mass_for_stated_fraction", sol.mass_for_stated_fraction, "kg",
                  description="robot mass for which F_b,b would be 25 % of the weight")
    res.add_value("floquet_max_abs_high", float(np.abs(pair.multipliers[1]).max()), "1")
    res.add_value("settling_periods_high", float(sol.settling_periods_high), "1",
                  description="periods for the slowest mode to decay by e^-10 (from the Floquet multiplier)")

    # --- readings of the factor of three
    read = [_reading("steady state, model as printed", pair.amplitude, ratio, pair.bias)]
    tl, tl_ratio = sol.torque_limited, sol.torque_limited_ratio
    if tl is not None:
        a_low = fmt_q(sol.torque_limited_stroke, "deg", ".0f")
        read.append(_reading(f"steady state, torque-limited stroke α0 ∝ 1/f ({a_low} at {f_lo:g} Hz)",
                             tl.amplitude, tl_ratio, tl.bias))
    res.add_value("torque_limited_ratio", tl_ratio, "1")
    read.append(_reading(f"fixed {p.fixed_duration:g} s from rest, whole window", win.whole, win.ratio_whole, win.mean))
    read.append(_reading(f"fixed {p.fixed_duration:g} s from rest, last period", win.last, win.ratio_last, win.mean))
    res.add_value("fixed_window_ratio", win.ratio_whole, "1")
    res.add_value("calibrated_amplitude_ratio", cal.best_ratio, "1", basis="calibrated", fitted_to=("s7-factor-three",),
                  description="closest ratio to 3 over the plausible (R, R', α0) box")
    res.add_value("calibration_found", float(cal.found), "1", basis="calibrated")
    b = cal.best
    read.append({"reading": "steady state, closest (R, R', α0) in the plausible box "
                            f"(R = {fmt_q(b.wing_span, 'mm', '.2f')}, R' = {fmt_q(b.mean_chord, 'mm', '.2f')}, "
                            f"α0 = {fmt_q(b.stroke_amplitude, 'deg', '.1f')})",
                 "amplitude_low_deg": math.nan, "amplitude_high_deg": math.nan, "ratio": cal.best_ratio,
                 "bias_low_deg": math.nan, "bias_high_deg": math.nan})
    readings = pd.DataFrame(read)
    for col in readings.columns[1:]:
        readings[col] = (rounded_in(readings[col], READING_UNITS[col], 6) if col in READING_UNITS
                         else readings[col].astype(float).round(6))
    res.add_table("factor_of_three_readings", readings, units=READING_UNITS)
    g = cal.grid
    grid = pd.DataFrame({"wing_span_mm": g.wing_span, "mean_chord_mm": g.mean_chord,
                         "stroke_amplitude_deg": g.stroke_amplitude, "amplitude_ratio": g.ratio})
    for col in grid.columns:
        grid[col] = rounded_in(grid[col], GRID_UNITS[col], 7) if col in GRID_UNITS else grid[col].round(7)
    res.add_table("calibration_grid", grid, units=GRID_UNITS)

    # --- notes
    frac = sol.buoyancy_weight_fraction
    sens = ", ".join(f"{k} {v:+.2e}" for k, v in asdict(cal.sensitivity).items())
    res.notes.append(
        f"Eq. 62 as printed, nominal assumptions: steady pitch amplitude {fmt_q(amp_lo, 'deg', '.3f')} at {f_lo:g} Hz "
        f"and {fmt_q(amp_hi, 'deg', '.3f')} at {f_hi:g} Hz (ratio {ratio:.4f}); bias {fmt_q(bias_lo, 'deg', '.3f')} and "
        f"{fmt_q(bias_hi, 'deg', '.3f')}. Every term of eq. 62 except F_b,b l sin θ and τ_o scales with f² at fixed α0, "
        f"so once A0 ω² ≫ F_b,b l (ω0 = {sol.natural_frequency / (2 * math.pi):.2f} Hz) "
        "the periodic response hardly depends on f: the factor of three is not reproduced.")
    res.notes.append(
        f"Over the plausible box (R {fmt_q(p.wing_span_min, 'mm', bare=True)}–{fmt_q(p.wing_span_max, 'mm')}, R' "
        f"{fmt_q(p.mean_chord_min, 'mm', bare=True)}–{fmt_q(p.mean_chord_max, 'mm')}, α0 "
        f"{fmt_q(p.stroke_amplitude_min, 'deg', bare=True)}–{fmt_q(p.stroke_amplitude_max, 'deg')}; R and α0 enter only as R α0) the steady ratio stays in "
        f"{cal.ratio_range[0]:.4f}–{cal.ratio_range[1]:.4f}; d ln(ratio)/d ln x at the nominal point: {sens}.")
    res.notes.append(
        f"Readings: a torque-limited stroke (α0 ∝ 1/f) gives a ratio of {tl_ratio:.3f}; a {p.fixed_duration:g} s "
        f"simulation from rest gives {win.ratio_whole:.3f} (whole window) and {win.ratio_last:.3f} (last period). "
        "None gives three; `beerepro calibrate fig-s12` finds how fast the stroke would have to fall.")
    res.notes.append(
        f"F_b,b = {fmt_q(p.buoyancy_force, 'mN')} is {fmt_q(frac, '%', '.1f')} of the "
        f"{fmt_q(p.robot_mass, 'mg')} robot's weight, not 25 %; 25 % would hold for a "
        f"{fmt_q(sol.mass_for_stated_fraction, 'mg', '.0f')} robot.")
    res.explain("text_direction_holds",
                f"The torque-limited reading (α0 ∝ 1/f) gives a ratio of {tl_ratio:.2f}, the caption's direction; "
                "the text's 'reduces from 10 Hz to 5 Hz' is most likely the slip.")
    res.explain("buoyancy_weight_fraction",
                f"{fmt_q(frac, '%', '.1f')} of {fmt_q(p.robot_mass, 'mg')}; 25 % would be a "
                f"{fmt_q(sol.mass_for_stated_fraction, 'mg', '.0f')} robot.")
    res.explain("amplitude_ratio", f"Steady ratio {ratio:.4f}; torque-limited stroke {tl_ratio:.3f}; fixed "
                                   f"window {win.ratio_whole:.3f}; closest calibrated {cal.best_ratio:.4f}.")

    # --- traces from rest (Fig. S12 D/E)
    if sol.traces is None:
        return res
    t, th = sol.traces
    step = max(1, p.steps_per_period // 50)
    parts = []
    for i, f in enumerate((f_lo, f_hi)):
        keep = t[::step, i] <= p.trace_duration * (1 + 1e-12)
        parts.append(pd.DataFrame({"frequency_hz": f, "t_s": t[::step, i][keep], "theta_deg": th[::step, i][keep]}))
    traces = pd.concat(parts, ignore_index=True)
    for col in traces.columns:
        traces[col] = rounded_in(traces[col], "deg", 9) if col == "theta_deg" else traces[col].round(9)
    res.add_table("pitch_traces", traces, units={"theta_deg": "deg"})
    return res


# --------------------------------------------------------------------- calibration report (calibrate fig-s12)


def _deg(angle: float, fmt: str = "g") -> str:
    """An angle (rad) as the number of degrees alone: the plain-text report spells the unit "deg"."""
    return fmt_q(angle, "deg", fmt, bare=True)


def calibration_report(p: Fig12Params, *, target: float = 3.0, grid: int | None = None) -> tuple[str, dict]:
    """Search the unstated (R, R', α0) of the fig-s12 spec for the paper's factor of ``target``
    between the low and high frequency, and test the other readings.  ``p``: the typed params.

    Returns (text report, summary dict).  Called by ``beerepro.api.calibrate``.
    """
    f_lo, f_hi = p.low_frequency, p.high_frequency
    n = grid or p.calibration_grid
    N = p.steps_per_period
    lines = [f"Calibration of eq. 62 (Text S7.2) for amp({f_lo:g} Hz) / amp({f_hi:g} Hz) = {target:g}", ""]
    nominal = float(st.amplitude_ratio(p, f_lo, f_hi, n_steps=N)[0])
    # structure: R and α0 only as a product
    swap = float(st.amplitude_ratio(p, f_lo, f_hi, n_steps=N, wing_span=2 * p.wing_span,
                                    stroke_amplitude=p.stroke_amplitude / 2)[0])
    w0 = st.natural_frequency(p)
    lines += [
        "Structure of eq. 62:",
        f"  R and α0 enter only through R·α0 (ratio {nominal:.6f} at (R, α0), {swap:.6f} at (2R, α0/2));",
        "  A1 and R' enter as A1 R'^2 (coupling damping) and A1 R' R α0 (drive).",
        "  At fixed α0 the inertia, wing-drag and body-drag terms all scale with f^2; only F_b,b l sin θ and τ_o",
        f"  do not. So f matters only through F_b,b l / (A0 ω^2): ω0 = √(F_b,b l/A0) = {w0 / (2 * math.pi):.2f} Hz,",
        f"  (ω0/ω)^2 = {(w0 / (2 * math.pi * f_lo)) ** 2:.3f} at {f_lo:g} Hz and {(w0 / (2 * math.pi * f_hi)) ** 2:.3f} "
        f"at {f_hi:g} Hz.", ""]
    box = p.box()
    cal = st.calibrate_ratio(p, box, target=target, f_low=f_lo, f_high=f_hi, n=n, n_steps=N)
    b = cal.best
    lines += [
        f"Search over the plausible box on a {n} x {n} grid of (R·α0, R'):",
        f"  R {fmt_q(box.low.wing_span, 'mm', bare=True)}-{fmt_q(box.high.wing_span, 'mm')}, R' "
        f"{fmt_q(box.low.mean_chord, 'mm', bare=True)}-{fmt_q(box.high.mean_chord, 'mm')}, α0 "
        f"{_deg(box.low.stroke_amplitude)}-{_deg(box.high.stroke_amplitude)} deg",
        f"  steady ratio over the box: {cal.ratio_range[0]:.4f} to {cal.ratio_range[1]:.4f} (nominal {nominal:.4f})",
        ("  FOUND" if cal.found else "  NOT FOUND: no plausible values give the factor;")
        + f" closest ratio {cal.best_ratio:.4f} at R = {fmt_q(b.wing_span, 'mm', '.2f')}, "
          f"R' = {fmt_q(b.mean_chord, 'mm', '.2f')}, α0 = {_deg(b.stroke_amplitude, '.1f')} deg",
        "  sensitivity d ln(ratio)/d ln(x) at the nominal point: "
        + ", ".join(f"{k} {v:+.2e}" for k, v in asdict(cal.sensitivity).items()), ""]
    # readings
    a_hi = p.stroke_amplitude
    tl = float(st.amplitude_ratio(p, f_lo, f_hi, stroke_low=a_hi * f_hi / f_lo, stroke_high=a_hi, n_steps=N)[0])
    p_nom = st.stroke_exponent_for_ratio(p, target, f_lo, f_hi, n_steps=N, p_max=3.0)
    p_low = st.stroke_exponent_for_ratio(replace(p, stroke_amplitude=p.stroke_amplitude_min), target, f_lo, f_hi,
                                         n_steps=N, p_max=3.0)
    lines += [
        "Reading: stroke amplitude falling with frequency (fixed actuator torque against quadratic drag, α0 ∝ 1/f):",
        f"  α0 = {_deg(a_hi * f_hi / f_lo, '.0f')} deg at {f_lo:g} Hz, {_deg(a_hi, '.0f')} deg at {f_hi:g} Hz:"
        f" ratio {tl:.3f}",
        f"  exponent p of α0 ∝ f^-p giving {target:g}: "
        + (f"{p_nom:.2f} with α0({f_hi:g} Hz) = {_deg(a_hi)} deg" if math.isfinite(p_nom) else
           f"none with α0({f_hi:g} Hz) = {_deg(a_hi)} deg (the {f_lo:g} Hz stroke it needs tumbles)")
        + "; " + (f"{p_low:.2f} with α0({f_hi:g} Hz) = {_deg(p.stroke_amplitude_min)} deg"
                  if math.isfinite(p_low) else "none at the lowest α0"), ""]
    lines.append("Reading: a simulation of fixed length from rest (not the steady state):")
    wm = st.stack([p.at(f_lo), p.at(f_hi)])
    fixed = {}
    for T in (0.5, 1.0, 2.0, 5.0):
        whole, last, mean = st.window_amplitude(wm, T, n_steps=N)
        fixed[T] = whole[0] / whole[1]
        lines.append(f"  {T:>4g} s: ratio {whole[0] / whole[1]:.3f} (whole window), {last[0] / last[1]:.3f} (last period);"
                     f" window-mean bias {_deg(mean[0], '.2f')} / {_deg(mean[1], '.2f')} deg")
    # outside the box: how strong would the frequency-independent terms have to be?
    ks = np.geomspace(1, 1000, 31)
    rk = st.amplitude_ratio(p, f_lo, f_hi, n_steps=N, buoyancy_force=p.buoyancy_force * ks,
                            bias_torque=p.bias_torque * ks)
    hit = np.where(np.isfinite(rk) & (rk >= target))[0]
    lines += ["", "Outside the stated model: scaling F_b,b and τ_o together by K (A0 ω^2 unchanged):",
              "  " + ", ".join(f"K={k:.3g}: {r:.3f}" for k, r in list(zip(ks, rk))[::6]),
              (f"  the ratio first reaches {target:g} at K ≈ {ks[hit[0]]:.3g}" if hit.size else
               f"  no K up to {ks[-1]:g} gives {target:g} with a periodic orbit at both frequencies")]
    summary = {"found": cal.found, "best": asdict(b), "best_ratio": cal.best_ratio, "ratio_range": cal.ratio_range,
               "sensitivity": asdict(cal.sensitivity), "nominal_ratio": nominal, "torque_limited_ratio": tl,
               "stroke_exponent": p_nom, "fixed_window_ratio": fixed}
    return "\n".join(lines), summary
