"""Text S7.2 / Fig. S12 D–F: the simplified swimming pitch model (eq. 62), its periodic
response against flapping frequency, readings of the paper's factor of three, and a
stability map over (frequency, stroke amplitude)."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.registry import Int, Q, analysis
from ..engine.result import Result
from ..physics import stability as st

_NO_ORBIT = ("tumbling", "diverged")

MODEL_PARAMS = {
    "A0": Q("kg*m^2", "A0, pitch inertia coefficient of eq. 62", positive=True),
    "A1": Q("kg", "A1, wing drag coefficient of eq. 62 (½ ρw C_D S0, eq. 60)", min=0),
    "A2": Q("kg*m^2", "A2, body rotational drag of eq. 62 (eq. 59)", min=0),
    "buoyancy_force": Q("mN", "F_b,b, buoyancy force", min=0),
    "buoyancy_arm": Q("mm", "l, centre of mass to centre of buoyancy", min=0),
    "bias_torque": Q("N*m", "τ_o, constant pitch disturbance"),
    "wing_span": Q("mm", "R of eq. 60 (set to the wing span)", positive=True),
    "mean_chord": Q("mm", "R' of eq. 60 (set to the mean chord)", positive=True),
    "stroke_amplitude": Q("deg", "α0 of eq. 61", min=0, max=math.pi),
    "frequency": Q("Hz", "f of eq. 61", positive=True),
}
SOLVER_PARAMS = {
    "steps_per_period": Int("RK4 steps per drive period", min=20, max=20000),
    "tolerance": Q("rad", "shooting tolerance on the period-to-period change of θ and θ̇/ω", positive=True),
    "warmup_periods": Int("periods simulated from rest before shooting", min=0, max=100000),
    "batch_size": Int("sweep points integrated together as one numpy state (speed only; results do not "
                      "depend on it)", min=1, max=100000),
}


def _point_model(points: list[dict]) -> st.PitchModel:
    return st.model_from_points(points)


def solve_batch(job) -> list[dict]:
    """One sweep batch: (points, solver options) -> table rows.  Module level (picklable).

    The integration is vectorised over the batch; each point's arithmetic is element-wise
    and frozen when converged, so its row does not depend on the batch.  A batch that
    raises is retried point by point; a point that still raises gets status ``failed``.
    """
    points, opts = job
    try:
        return _rows(points, opts)
    except Exception:  # noqa: BLE001 - isolate a failing point, keep the sweep
        out = []
        for p in points:
            try:
                out += _rows([p], opts)
            except Exception as exc:  # noqa: BLE001
                out.append(_failed_row(p, f"{type(exc).__name__}: {exc}"))
        return out


def _rows(points, opts) -> list[dict]:
    ss = st.steady_state(_point_model(points), n_steps=opts["steps_per_period"], tol=opts["tolerance"],
                         warmup_periods=opts["warmup_periods"])
    rows = []
    for i, p in enumerate(points):
        mu = np.abs(ss.multipliers[i])
        rows.append({
            "frequency_hz": p["frequency"],
            "stroke_amplitude_deg": math.degrees(p["stroke_amplitude"]),
            "pitch_amplitude_deg": math.degrees(ss.amplitude[i]) if ss.status[i] not in _NO_ORBIT else math.nan,
            "pitch_bias_deg": math.degrees(ss.bias[i]) if ss.status[i] not in _NO_ORBIT else math.nan,
            "max_abs_pitch_deg": math.degrees(ss.max_abs[i]) if ss.status[i] not in _NO_ORBIT else math.nan,
            "floquet_max_abs": float(mu.max()) if ss.status[i] not in _NO_ORBIT else math.nan,
            "floquet_min_abs": float(mu.min()) if ss.status[i] not in _NO_ORBIT else math.nan,
            "shooting_residual_rad": float(ss.residual[i]),
            "newton_iterations": int(ss.iterations[i]),
            "steps_per_period": int(ss.steps[i]),
            "status": str(ss.status[i]),
        })
    return rows


def _failed_row(p, message) -> dict:
    return {"frequency_hz": p["frequency"], "stroke_amplitude_deg": math.degrees(p["stroke_amplitude"]),
            "pitch_amplitude_deg": math.nan, "pitch_bias_deg": math.nan, "max_abs_pitch_deg": math.nan,
            "floquet_max_abs": math.nan, "floquet_min_abs": math.nan, "shooting_residual_rad": math.nan,
            "newton_iterations": 0, "steps_per_period": 0, "status": "failed"}


def run_sweep(ctx, points: list[dict]) -> pd.DataFrame:
    """The sweep through the engine's executor, in batches of ``batch_size`` points (the same
    batches whatever the executor; a point's result does not depend on its batch anyway)."""
    opts = {k: ctx.p[k] for k in SOLVER_PARAMS if k != "batch_size"}
    size = ctx.p["batch_size"]
    jobs = [(points[i:i + size], opts) for i in range(0, len(points), size)]
    rows = [r for batch in ctx.map(solve_batch, jobs) for r in batch]
    df = pd.DataFrame(rows)
    # values well below the solver's accuracy are rounded off, so the CSV is stable
    df["stroke_amplitude_deg"] = df["stroke_amplitude_deg"].round(9)
    for col in ("pitch_amplitude_deg", "pitch_bias_deg", "max_abs_pitch_deg"):
        df[col] = df[col].round(7)
    for col in ("floquet_max_abs", "floquet_min_abs"):
        df[col] = df[col].round(9)
    df["shooting_residual_rad"] = df["shooting_residual_rad"].map(lambda v: float(f"{v:.2g}"))
    return df


def _failed_note(res: Result, table: pd.DataFrame) -> None:
    bad = table[table["status"] != "periodic"]
    if len(bad):
        res.notes.append("Sweep points without an attracting periodic orbit: " + "; ".join(
            f"f = {r.frequency_hz:g} Hz, α0 = {r.stroke_amplitude_deg:g}° ({r.status})" for r in bad.itertuples())
            + ". They are marked in the table's status column; the rest of the sweep is unaffected.")


def _pair(p: dict, f_low: float, f_high: float, **kw) -> st.SteadyState:
    pts = [dict(p, frequency=f_low, **kw), dict(p, frequency=f_high, **kw)]
    return st.steady_state(_point_model(pts), n_steps=p["steps_per_period"], tol=p["tolerance"],
                           warmup_periods=p["warmup_periods"], record=True)


@analysis("fig-s12", params={
    **MODEL_PARAMS,
    **SOLVER_PARAMS,
    "robot_mass": Q("mg", "robot mass (weight for the buoyancy fraction)", positive=True),
    "gravity": Q("m/s^2", "g", positive=True),
    "low_frequency": Q("Hz", "Fig. S12 D frequency", positive=True),
    "high_frequency": Q("Hz", "Fig. S12 E frequency", positive=True),
    "trace_duration": Q("s", "length of the θ(t) traces from rest (Fig. S12 D/E)", positive=True),
    "fixed_duration": Q("s", "length of the fixed-length-from-rest reading", positive=True),
    "wing_span_min": Q("mm", "calibration range of R", positive=True),
    "wing_span_max": Q("mm", "calibration range of R", positive=True),
    "mean_chord_min": Q("mm", "calibration range of R'", positive=True),
    "mean_chord_max": Q("mm", "calibration range of R'", positive=True),
    "stroke_amplitude_min": Q("deg", "calibration range of α0", positive=True, max=math.pi),
    "stroke_amplitude_max": Q("deg", "calibration range of α0", positive=True, max=math.pi),
    "calibration_grid": Int("grid points per calibrated axis", min=2, max=60),
})
def swim_pitch(ctx) -> Result:
    """Eq. 62 driven by eq. 61: steady pitch amplitude and bias against frequency (Fig. S12 F),
    θ(t) at two frequencies (S12 D/E), and the readings of the factor of three."""
    from ..engine.errors import SpecError

    p = ctx.p
    for lo, hi in (("wing_span_min", "wing_span_max"), ("mean_chord_min", "mean_chord_max"),
                   ("stroke_amplitude_min", "stroke_amplitude_max")):
        if p[lo] > p[hi]:
            raise SpecError(f"{lo} must not exceed {hi}", key=lo)
    if p["low_frequency"] >= p["high_frequency"]:
        raise SpecError("low_frequency must be below high_frequency", key="low_frequency")
    res = Result()
    points = ctx.points()
    table = run_sweep(ctx, points)
    res.add_table("pitch_vs_frequency", table)
    _failed_note(res, table)
    f_lo, f_hi = p["low_frequency"], p["high_frequency"]
    # the same sweep read with a torque-limited stroke: α0(f) = α0 · f_high / f (capped at 180°)
    tl_points = [dict(q, stroke_amplitude=min(math.pi, float(st.torque_limited_stroke(q["stroke_amplitude"],
                                                                                   q["frequency"], f_hi))))
                 for q in points]
    res.add_table("pitch_vs_frequency_torque_limited", run_sweep(ctx, tl_points))

    # --- the model as printed, nominal assumptions, steady state
    pair = _pair(p, f_lo, f_hi)
    ok = all(s == "periodic" for s in pair.status)
    amp_lo, amp_hi = pair.amplitude
    bias_lo, bias_hi = pair.bias
    ratio = amp_lo / amp_hi if ok else math.nan
    res.add_value("amplitude_low", amp_lo, "rad", description=f"steady pitch amplitude at {f_lo:g} Hz")
    res.add_value("amplitude_high", amp_hi, "rad", description=f"steady pitch amplitude at {f_hi:g} Hz")
    res.add_value("bias_low", bias_lo, "rad")
    res.add_value("bias_high", bias_hi, "rad")
    res.add_value("amplitude_ratio", ratio, "1", description="amp(low f) / amp(high f), steady state")
    res.add_value("text_direction_holds", float(amp_lo < amp_hi), "1",
                  description="amplitude lower at the low frequency (Text S7.2's wording)")
    res.add_value("caption_direction_holds", float(amp_hi < amp_lo), "1",
                  description="amplitude lower at the high frequency (Fig. S12 E caption)")
    res.add_value("bias_nonzero", float(ok and abs(bias_hi) > math.radians(0.1) and abs(bias_lo) > math.radians(0.1)),
                  "1", description="|bias| above 0.1° at both frequencies")
    good = table[table["status"] == "periodic"].sort_values("frequency_hz")
    da = np.diff(good["pitch_amplitude_deg"].to_numpy())
    db = np.diff(np.abs(good["pitch_bias_deg"].to_numpy()))
    enough = len(good) >= 2 and len(good) == len(table)
    for claim, col, vals in (("s7-amplitude-monotonic", "amplitude", da), ("s7-bias-monotonic", "|bias|", db)):
        ups = [f"{a:g}→{b:g} Hz" for a, b, d in zip(good["frequency_hz"].iloc[:-1], good["frequency_hz"].iloc[1:], vals)
               if d >= 0]
        if ups:
            res.note_claim(claim, f"The {col} does not fall between " + ", ".join(ups[:6])
                           + (f" and {len(ups) - 6} more intervals" if len(ups) > 6 else "") + ".")
    res.add_value("amplitude_monotonic_decreasing", float(enough and bool(np.all(da < 0))), "1")
    res.add_value("bias_monotonic_decreasing", float(enough and bool(np.all(db < 0))), "1",
                  description="|bias| strictly decreasing over the sweep")
    weight = p["robot_mass"] * p["gravity"]
    res.add_value("buoyancy_weight_fraction", p["buoyancy_force"] / weight, "1")
    res.add_value("mass_for_stated_fraction", p["buoyancy_force"] / (0.25 * p["gravity"]), "kg",
                  description="robot mass for which F_b,b would be 25 % of the weight")
    res.add_value("floquet_max_abs_high", float(np.abs(pair.multipliers[1]).max()), "1")
    res.add_value("settling_periods_high", float(_settling_periods(pair.multipliers[1])), "1",
                  description="periods for the slowest mode to decay by e^-10 (from the Floquet multiplier)")

    # --- readings of the factor of three
    read = [{"reading": "steady state, model as printed", "amplitude_low_deg": math.degrees(amp_lo),
             "amplitude_high_deg": math.degrees(amp_hi), "ratio": ratio,
             "bias_low_deg": math.degrees(bias_lo), "bias_high_deg": math.degrees(bias_hi)}]
    a_low = float(st.torque_limited_stroke(p["stroke_amplitude"], f_lo, f_hi))
    if a_low <= math.pi:
        tl = st.steady_state(_point_model([dict(p, frequency=f_lo, stroke_amplitude=a_low),
                                           dict(p, frequency=f_hi)]), n_steps=p["steps_per_period"],
                             tol=p["tolerance"], warmup_periods=p["warmup_periods"])
        tl_ok = all(s == "periodic" for s in tl.status)
        tl_ratio = tl.amplitude[0] / tl.amplitude[1] if tl_ok else math.nan
        read.append({"reading": f"steady state, torque-limited stroke α0 ∝ 1/f ({math.degrees(a_low):.0f}° at "
                                f"{f_lo:g} Hz)", "amplitude_low_deg": math.degrees(tl.amplitude[0]),
                     "amplitude_high_deg": math.degrees(tl.amplitude[1]), "ratio": tl_ratio,
                     "bias_low_deg": math.degrees(tl.bias[0]), "bias_high_deg": math.degrees(tl.bias[1])})
    else:
        tl_ratio = math.nan
    res.add_value("torque_limited_ratio", tl_ratio, "1")
    wmodel = _point_model([dict(p, frequency=f_lo), dict(p, frequency=f_hi)])
    whole, last, mean = st.window_amplitude(wmodel, p["fixed_duration"], n_steps=p["steps_per_period"])
    read.append({"reading": f"fixed {p['fixed_duration']:g} s from rest, whole window",
                 "amplitude_low_deg": math.degrees(whole[0]), "amplitude_high_deg": math.degrees(whole[1]),
                 "ratio": whole[0] / whole[1], "bias_low_deg": math.degrees(mean[0]),
                 "bias_high_deg": math.degrees(mean[1])})
    read.append({"reading": f"fixed {p['fixed_duration']:g} s from rest, last period",
                 "amplitude_low_deg": math.degrees(last[0]), "amplitude_high_deg": math.degrees(last[1]),
                 "ratio": last[0] / last[1], "bias_low_deg": math.degrees(mean[0]),
                 "bias_high_deg": math.degrees(mean[1])})
    res.add_value("fixed_window_ratio", whole[0] / whole[1], "1")
    cal = st.calibrate_ratio(p, {"wing_span": (p["wing_span_min"], p["wing_span_max"]),
                                 "mean_chord": (p["mean_chord_min"], p["mean_chord_max"]),
                                 "stroke_amplitude": (p["stroke_amplitude_min"], p["stroke_amplitude_max"])},
                             target=3.0, f_low=f_lo, f_high=f_hi, n=p["calibration_grid"],
                             n_steps=p["steps_per_period"])
    res.add_value("calibrated_amplitude_ratio", cal.best_ratio, "1", basis="calibrated",
                  description="closest ratio to 3 over the plausible (R, R', α0) box")
    res.add_value("calibration_found", float(cal.found), "1", basis="calibrated")
    read.append({"reading": "steady state, closest (R, R', α0) in the plausible box "
                            f"(R = {cal.best['wing_span'] * 1e3:.2f} mm, R' = {cal.best['mean_chord'] * 1e3:.2f} mm, "
                            f"α0 = {math.degrees(cal.best['stroke_amplitude']):.1f}°)",
                 "amplitude_low_deg": math.nan, "amplitude_high_deg": math.nan, "ratio": cal.best_ratio,
                 "bias_low_deg": math.nan, "bias_high_deg": math.nan})
    readings = pd.DataFrame(read)
    for col in readings.columns[1:]:
        readings[col] = readings[col].astype(float).round(6)
    res.add_table("factor_of_three_readings", readings)
    res.add_table("calibration_grid", pd.DataFrame({
        "wing_span_mm": cal.grid["wing_span"] * 1e3, "mean_chord_mm": cal.grid["mean_chord"] * 1e3,
        "stroke_amplitude_deg": np.degrees(cal.grid["stroke_amplitude"]), "amplitude_ratio": cal.grid["ratio"],
    }).round(7))

    # --- notes
    res.notes.append(
        f"Eq. 62 as printed, nominal assumptions: steady pitch amplitude {math.degrees(amp_lo):.3f}° at {f_lo:g} Hz "
        f"and {math.degrees(amp_hi):.3f}° at {f_hi:g} Hz (ratio {ratio:.4f}); bias {math.degrees(bias_lo):.3f}° and "
        f"{math.degrees(bias_hi):.3f}°. Every term of eq. 62 except F_b,b l sin θ and τ_o scales with f² at fixed α0, "
        f"so once A0 ω² ≫ F_b,b l (ω0 = {math.sqrt(p['buoyancy_force'] * p['buoyancy_arm'] / p['A0']) / (2 * math.pi):.2f} Hz) "
        "the periodic response hardly depends on f: the factor of three is not reproduced.")
    res.notes.append(
        f"Over the plausible box (R {p['wing_span_min'] * 1e3:g}–{p['wing_span_max'] * 1e3:g} mm, R' "
        f"{p['mean_chord_min'] * 1e3:g}–{p['mean_chord_max'] * 1e3:g} mm, α0 {math.degrees(p['stroke_amplitude_min']):g}–"
        f"{math.degrees(p['stroke_amplitude_max']):g}°; R and α0 enter only as R α0) the steady ratio stays in "
        f"{cal.ratio_range[0]:.4f}–{cal.ratio_range[1]:.4f}; d ln(ratio)/d ln x at the nominal point: "
        + ", ".join(f"{k} {v:+.2e}" for k, v in cal.sensitivity.items()) + ".")
    res.notes.append(
        f"Readings: a torque-limited stroke (α0 ∝ 1/f) gives a ratio of {tl_ratio:.3f}; a {p['fixed_duration']:g} s "
        f"simulation from rest gives {whole[0] / whole[1]:.3f} (whole window) and {last[0] / last[1]:.3f} (last period). "
        "None gives three; `beerepro calibrate fig-s12` finds how fast the stroke would have to fall.")
    res.notes.append(
        f"F_b,b = {p['buoyancy_force'] * 1e3:g} mN is {100 * p['buoyancy_force'] / weight:.1f} % of the "
        f"{p['robot_mass'] * 1e6:g} mg robot's weight, not 25 %; 25 % would hold for a "
        f"{p['buoyancy_force'] / (0.25 * p['gravity']) * 1e6:.0f} mg robot.")
    d = 100 * (amp_hi / amp_lo - 1)
    side = "text" if amp_lo < amp_hi else "caption"
    res.note_claim("s7-text-direction",
                   f"The printed model sides with the {side}, by {abs(d):.2f} % ({math.degrees(amp_lo):.3f}° at "
                   f"{f_lo:g} Hz, {math.degrees(amp_hi):.3f}° at {f_hi:g} Hz); the torque-limited reading "
                   f"(α0 ∝ 1/f) gives a ratio of {tl_ratio:.2f}, the caption's direction. The text's 'reduces from "
                   "10 Hz to 5 Hz' is most likely the slip.")
    res.note_claim("s7-buoyancy-fraction",
                   f"{100 * p['buoyancy_force'] / weight:.1f} % of {p['robot_mass'] * 1e6:g} mg; 25 % would be a "
                   f"{p['buoyancy_force'] / (0.25 * p['gravity']) * 1e6:.0f} mg robot.")
    res.note_claim("s7-factor-three", f"Steady ratio {ratio:.4f}; torque-limited stroke {tl_ratio:.3f}; fixed "
                                      f"window {whole[0] / whole[1]:.3f}; closest calibrated {cal.best_ratio:.4f}.")

    # --- traces and figures
    t, th = st.simulate(wmodel, p["trace_duration"], n_steps=p["steps_per_period"])
    step = max(1, p["steps_per_period"] // 50)
    parts = []
    for i, f in enumerate((f_lo, f_hi)):
        keep = t[::step, i] <= p["trace_duration"] * (1 + 1e-12)
        parts.append(pd.DataFrame({"frequency_hz": f, "t_s": t[::step, i][keep],
                                   "theta_deg": np.degrees(th[::step, i][keep])}))
    trace = pd.concat(parts, ignore_index=True).round(9)
    res.add_table("pitch_traces", trace)
    res.add_figure("fig_s12_de", lambda r: _fig_traces(r, f_lo, f_hi, pair))
    res.add_figure("fig_s12_f", _fig_sweep)
    return res


def _settling_periods(mult) -> float:
    m = float(np.abs(mult).max())
    return 10.0 / -math.log(m) if 0 < m < 1 else math.inf


def _fig_traces(result: Result, f_lo, f_hi, pair):
    tr = result.tables["pitch_traces"]
    fig, axes = figs.new(1, 2, width=figs.DOUBLE, height=2.3, sharey=True)
    for ax, f, col, i, letter in ((axes[0], f_lo, "C3", 0, "D"), (axes[1], f_hi, "C2", 1, "E")):
        d = tr[tr["frequency_hz"] == f]
        ax.plot(d["t_s"], d["theta_deg"], color=col, lw=0.6)
        b, a = math.degrees(pair.bias[i]), math.degrees(pair.amplitude[i])
        ax.axhline(b, color="k", lw=0.6, ls=":")
        ax.axhspan(b - a, b + a, color="0.85", lw=0, zorder=0)
        ax.set_xlabel("time (s)")
        ax.set_title(f"{f:g} Hz from rest; grey band: steady orbit\n±{a:.2f}° about {b:.2f}°", fontsize=7)
        figs.panel_label(ax, letter)
    axes[0].set_ylabel("body pitch θ (deg)")
    return fig


def _fig_sweep(result: Result):
    fig, axes = figs.new(1, 2, width=figs.DOUBLE, height=2.5)
    for ax, name, title, letter in (
            (axes[0], "pitch_vs_frequency", "eq. 62 as printed, α0 fixed", "F"),
            (axes[1], "pitch_vs_frequency_torque_limited", "reading: torque-limited stroke, α0 ∝ 1/f", "")):
        t = result.tables[name].sort_values("frequency_hz")
        ok = t[t["status"] == "periodic"]
        ax.plot(ok["frequency_hz"], ok["pitch_amplitude_deg"], "-", color="k", marker="o", ms=2.5,
                label="amplitude")
        ax.plot(ok["frequency_hz"], ok["pitch_bias_deg"].abs(), ":", color="k", marker="s", ms=2.5,
                label="|bias|")
        for r in t[t["status"] != "periodic"].itertuples():
            ax.axvline(r.frequency_hz, color="C3", lw=0.6, alpha=0.5)
        ax.set_xlabel("flapping frequency (Hz)")
        ax.set_ylabel("steady pitch (deg)")
        ax.set_ylim(bottom=0)
        ax.legend(loc="lower left")
        ax.set_title(title)
        if letter:
            figs.panel_label(ax, letter)
    return fig


# --------------------------------------------------------------------- stability map


@analysis("stability-map", params={**MODEL_PARAMS, **SOLVER_PARAMS,
                                        "max_pitch": Q("deg", "Text S7.2 criterion: max |pitch| below this",
                                                       positive=True)})
def stability_map(ctx) -> Result:
    """Upright stability (max |θ| < 90° on an attracting periodic orbit) over frequency × stroke amplitude."""
    p = ctx.p
    res = Result()
    table = run_sweep(ctx, ctx.points())
    stable = (table["status"] == "periodic") & (table["max_abs_pitch_deg"] < math.degrees(p["max_pitch"]))
    table["upright_stable"] = stable
    res.add_table("stability_map", table)
    res.add_value("stable_fraction", float(stable.mean()), "1")
    un = table[~stable]
    res.add_value("smallest_unstable_stroke", math.radians(un["stroke_amplitude_deg"].min()) if len(un) else math.nan,
                  "rad")
    if len(un):
        over = un[un["status"] == "periodic"]
        reasons = ", ".join(f"{k}: {v}" for k, v in un["status"].value_counts().sort_index().items())
        res.notes.append(
            f"{len(un)} of {len(table)} points fail the criterion; the smallest failing stroke amplitude is "
            f"{un['stroke_amplitude_deg'].min():g}° (status of the failing points: {reasons}; "
            f"{len(over)} of them have an attracting orbit that swings past {math.degrees(p['max_pitch']):g}°).")
    if "steps_per_period" in table:
        fine = table[table["steps_per_period"] > p["steps_per_period"]]
        if len(fine):
            res.notes.append(f"{len(fine)} points needed more than {p['steps_per_period']} RK4 steps per period "
                             "to pass the accuracy check (large strokes stiffen the wing-drag coupling).")
    res.notes.append("Because every dynamic term of eq. 62 scales with f² at a fixed α0, the boundary is nearly "
                     "independent of frequency above ω0 = √(F_b,b l / A0): it is set by the stroke amplitude.")
    res.add_figure("stability_map", _fig_map)
    return res


def _fig_map(result: Result):
    t = result.tables["stability_map"]
    fs = np.sort(t["frequency_hz"].unique())
    aa = np.sort(t["stroke_amplitude_deg"].unique())
    z = np.full((len(aa), len(fs)), np.nan)
    for r in t.itertuples():
        i, j = np.searchsorted(aa, r.stroke_amplitude_deg), np.searchsorted(fs, r.frequency_hz)
        z[i, j] = r.max_abs_pitch_deg if r.status == "periodic" else 180.0
    fig, ax = figs.new(width=figs.SINGLE, height=2.6)

    def edges(v):
        if len(v) == 1:
            return np.array([v[0] - 0.5, v[0] + 0.5])
        mid = 0.5 * (v[1:] + v[:-1])
        return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])

    import matplotlib.colors as mcolors

    m = ax.pcolormesh(edges(fs), edges(aa), z, cmap="viridis", norm=mcolors.Normalize(0, 180), shading="flat")
    if len(fs) > 1 and len(aa) > 1:
        ax.contour(fs, aa, np.nan_to_num(z, nan=180.0), levels=[90.0], colors="w", linewidths=1.0)
    cb = fig.colorbar(m, ax=ax)
    cb.set_label("max |pitch| (deg); 180 = tumbles")
    ax.set_xlabel("flapping frequency (Hz)")
    ax.set_ylabel("stroke amplitude α0 (deg)")
    ax.set_title("upright stable below the white line (max |θ| < 90°)")
    return fig


# --------------------------------------------------------------------- calibration report (beerepro calibrate)


def calibration_report(p: dict, *, target: float = 3.0, grid: int | None = None) -> tuple[str, dict]:
    """Search the unstated (R, R', α0) of the fig-s12 spec for the paper's factor of ``target``
    between the low and high frequency, and test the other readings.  ``p``: resolved SI params.

    Returns (text report, summary dict).  Called by ``beerepro calibrate fig-s12``.
    """
    f_lo, f_hi = p["low_frequency"], p["high_frequency"]
    n = grid or p["calibration_grid"]
    N = p["steps_per_period"]
    lines = [f"Calibration of eq. 62 (Text S7.2) for amp({f_lo:g} Hz) / amp({f_hi:g} Hz) = {target:g}", ""]
    nominal = float(st.amplitude_ratio(p, f_lo, f_hi, n_steps=N)[0])
    # structure: R and α0 only as a product
    swap = float(st.amplitude_ratio(p, f_lo, f_hi, n_steps=N, wing_span=2 * p["wing_span"],
                                    stroke_amplitude=p["stroke_amplitude"] / 2)[0])
    w0 = math.sqrt(p["buoyancy_force"] * p["buoyancy_arm"] / p["A0"])
    lines += [
        "Structure of eq. 62:",
        f"  R and α0 enter only through R·α0 (ratio {nominal:.6f} at (R, α0), {swap:.6f} at (2R, α0/2));",
        "  A1 and R' enter as A1 R'^2 (coupling damping) and A1 R' R α0 (drive).",
        "  At fixed α0 the inertia, wing-drag and body-drag terms all scale with f^2; only F_b,b l sin θ and τ_o",
        f"  do not. So f matters only through F_b,b l / (A0 ω^2): ω0 = √(F_b,b l/A0) = {w0 / (2 * math.pi):.2f} Hz,",
        f"  (ω0/ω)^2 = {(w0 / (2 * math.pi * f_lo)) ** 2:.3f} at {f_lo:g} Hz and {(w0 / (2 * math.pi * f_hi)) ** 2:.3f} "
        f"at {f_hi:g} Hz.", ""]
    ranges = {"wing_span": (p["wing_span_min"], p["wing_span_max"]),
              "mean_chord": (p["mean_chord_min"], p["mean_chord_max"]),
              "stroke_amplitude": (p["stroke_amplitude_min"], p["stroke_amplitude_max"])}
    cal = st.calibrate_ratio(p, ranges, target=target, f_low=f_lo, f_high=f_hi, n=n, n_steps=N)
    b = cal.best
    lines += [
        f"Search over the plausible box on a {n} x {n} grid of (R·α0, R'):",
        f"  R {ranges['wing_span'][0] * 1e3:g}-{ranges['wing_span'][1] * 1e3:g} mm, R' "
        f"{ranges['mean_chord'][0] * 1e3:g}-{ranges['mean_chord'][1] * 1e3:g} mm, α0 "
        f"{math.degrees(ranges['stroke_amplitude'][0]):g}-{math.degrees(ranges['stroke_amplitude'][1]):g} deg",
        f"  steady ratio over the box: {cal.ratio_range[0]:.4f} to {cal.ratio_range[1]:.4f} (nominal {nominal:.4f})",
        ("  FOUND" if cal.found else "  NOT FOUND: no plausible values give the factor;")
        + f" closest ratio {cal.best_ratio:.4f} at R = {b['wing_span'] * 1e3:.2f} mm, R' = {b['mean_chord'] * 1e3:.2f} mm,"
          f" α0 = {math.degrees(b['stroke_amplitude']):.1f} deg",
        "  sensitivity d ln(ratio)/d ln(x) at the nominal point: "
        + ", ".join(f"{k} {v:+.2e}" for k, v in cal.sensitivity.items()), ""]
    # readings
    a_hi = p["stroke_amplitude"]
    tl = float(st.amplitude_ratio(p, f_lo, f_hi, stroke_low=a_hi * f_hi / f_lo, stroke_high=a_hi, n_steps=N)[0])
    p_nom = st.stroke_exponent_for_ratio(p, target, f_lo, f_hi, n_steps=N, p_max=3.0)
    p_low = st.stroke_exponent_for_ratio(dict(p, stroke_amplitude=p["stroke_amplitude_min"]), target, f_lo, f_hi,
                                         n_steps=N, p_max=3.0)
    lines += [
        "Reading: stroke amplitude falling with frequency (fixed actuator torque against quadratic drag, α0 ∝ 1/f):",
        f"  α0 = {math.degrees(a_hi * f_hi / f_lo):.0f} deg at {f_lo:g} Hz, {math.degrees(a_hi):.0f} deg at {f_hi:g} Hz:"
        f" ratio {tl:.3f}",
        f"  exponent p of α0 ∝ f^-p giving {target:g}: "
        + (f"{p_nom:.2f} with α0({f_hi:g} Hz) = {math.degrees(a_hi):g} deg" if math.isfinite(p_nom) else
           f"none with α0({f_hi:g} Hz) = {math.degrees(a_hi):g} deg (the {f_lo:g} Hz stroke it needs tumbles)")
        + "; " + (f"{p_low:.2f} with α0({f_hi:g} Hz) = {math.degrees(p['stroke_amplitude_min']):g} deg"
                  if math.isfinite(p_low) else "none at the lowest α0"), ""]
    lines.append("Reading: a simulation of fixed length from rest (not the steady state):")
    wm = _point_model([dict(p, frequency=f_lo), dict(p, frequency=f_hi)])
    fixed = {}
    for T in (0.5, 1.0, 2.0, 5.0):
        whole, last, mean = st.window_amplitude(wm, T, n_steps=N)
        fixed[T] = whole[0] / whole[1]
        lines.append(f"  {T:>4g} s: ratio {whole[0] / whole[1]:.3f} (whole window), {last[0] / last[1]:.3f} (last period);"
                     f" window-mean bias {math.degrees(mean[0]):.2f} / {math.degrees(mean[1]):.2f} deg")
    # outside the box: how strong would the frequency-independent terms have to be?
    ks = np.geomspace(1, 1000, 31)
    rk = st.amplitude_ratio(p, f_lo, f_hi, n_steps=N, buoyancy_force=p["buoyancy_force"] * ks,
                            bias_torque=p["bias_torque"] * ks)
    hit = np.where(np.isfinite(rk) & (rk >= target))[0]
    lines += ["", "Outside the stated model: scaling F_b,b and τ_o together by K (A0 ω^2 unchanged):",
              "  " + ", ".join(f"K={k:.3g}: {r:.3f}" for k, r in list(zip(ks, rk))[::6]),
              (f"  the ratio first reaches {target:g} at K ≈ {ks[hit[0]]:.3g}" if hit.size else
               f"  no K up to {ks[-1]:g} gives {target:g} with a periodic orbit at both frequencies")]
    summary = {"found": cal.found, "best": b, "best_ratio": cal.best_ratio, "ratio_range": cal.ratio_range,
               "sensitivity": cal.sensitivity, "nominal_ratio": nominal, "torque_limited_ratio": tl,
               "stroke_exponent": p_nom, "fixed_window_ratio": fixed}
    return "\n".join(lines), summary
