"""Text S5: the 10-DOF swimming and flying model — `swim`, `swim-sweep` and `hover` experiments."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.errors import SpecError
from ..engine.registry import Bool, Choice, Input, Int, Q, analysis
from ..engine.result import Result
from ..physics.dynamics import Planform, RobotParams, default_planform, printed
from ..physics.dynamics.kinematics import Frames
from ..physics.dynamics.simulate import (BACKENDS, METHODS, cycle_mean_wing_force, initial_state, simulate, summarize,
                                         trajectory_columns, wing_loads_along)

SUMMARY_COLUMNS = ("max_abs_pitch_deg", "max_abs_roll_deg", "pitch_amplitude_deg", "pitch_bias_deg",
                   "mean_ascent_speed_mps", "stable")
PLANFORM_COLUMNS = ("span_fraction", "chord_fraction")

# ----------------------------------------------------------------------------- parameters

MODEL_PARAMS = {
    "frequency": Q("Hz", "f, drive frequency (eqs. 45-46)", positive=True, max=2000.0),
    "duration": Q("s", "simulated time from rest", positive=True, max=60.0),
    "fluid_density": Q("kg/m^3", "ρ: 1000 water (swimming), 1.2 air (flight)", min=0.0),
    "gravity": Q("m/s^2", "g (Table S2)", min=0.0),
    "actuator_amplitude": Q("uN*m", "A of eqs. 45-46 (right +A, left -A); 0 = no drive", min=0.0),
    "actuator_asymmetry": Q("1", "(|A_l| - |A_r|)/A, a drive imbalance; 0 = symmetric", min=-1.0, max=1.0),
    "initial_roll": Q("deg", "φ at t = 0", min=-np.radians(80), max=np.radians(80)),
    "initial_pitch": Q("deg", "θ at t = 0", min=-np.radians(80), max=np.radians(80)),
    "initial_yaw": Q("deg", "ψ at t = 0", min=-np.pi, max=np.pi),
    "steady_periods": Int("K: the steady part is the last K flapping periods", min=1, max=1000),
    "solver": Choice(*METHODS, doc="scipy solve_ivp method"),
    "backend": Choice(*BACKENDS, doc="right-hand side: numba kernels, the numpy reference, or auto"),
    "rtol": Q("1", "relative tolerance of the solver", positive=True, max=1e-2),
    "samples_per_period": Int("output samples per flapping period", min=4, max=1000),
    "strips": Int("N blade elements per wing", min=1, max=400),
    "robot_mass": Q("mg", "whole robot (body + 2 wings)", positive=True),
    "wing_mass": Q("mg", "each wing with its hinge (Table S1)", positive=True),
    "body_inertia_xx": Q("kg*m^2", "body inertia about x_b (roll)", positive=True),
    "body_inertia_yy": Q("kg*m^2", "body inertia about y_b (pitch)", positive=True),
    "body_inertia_zz": Q("kg*m^2", "body inertia about z_b (yaw)", positive=True),
    "displaced_volume": Q("mm^3", "V_disp of eq. 30", min=0.0),
    "buoyancy_height": Q("mm", "centre of buoyancy above the COM", min=-20e-3, max=20e-3),
    "pressure_height": Q("mm", "centre of body drag above the COM", min=-20e-3, max=20e-3),
    "body_area_x": Q("mm^2", "frontal area normal to x_b", min=0.0),
    "body_area_y": Q("mm^2", "frontal area normal to y_b", min=0.0),
    "body_area_z": Q("mm^2", "frontal area normal to z_b (top plate, Table S2)", min=0.0),
    "body_drag_coefficient": Q("1", "C_d of eq. 28", min=0.0),
    "torque_coefficient": Q("1", "C_T of eq. 29", min=0.0),
    "wetted_area": Q("mm^2", "S_w of eq. 29 (Table S2)", min=0.0),
    "moment_arm": Q("mm", "r of eq. 29", min=0.0),
    "added_mass_length": Q("mm", "l of eq. 31", min=0.0),
    "pivot_offset": Q("mm", "lateral offset of each stroke pivot from the COM", min=0.0),
    "pivot_height": Q("mm", "stroke pivots above the COM", min=-30e-3, max=30e-3),
    "root_offset": Q("mm", "stroke pivot to membrane root", min=0.0),
    "wing_length": Q("mm", "membrane length R", positive=True),
    "mean_chord": Q("mm", "wing area / R", positive=True),
    "wing_cm_span": Q("mm", "wing COM from the pivot along the span", min=0.0),
    "wing_cm_chord": Q("mm", "wing COM behind (below) the leading edge", min=0.0),
    "wing_inertia_stroke": Q("mg*mm^2", "wing inertia about the stroke axis", positive=True),
    "wing_inertia_pitch": Q("mg*mm^2", "wing inertia about the pitch axis", positive=True),
    "actuator_inertia": Q("mg*mm^2", "actuator mass reflected to the stroke axis (m_a/T²)", min=0.0),
    "lift_coefficient": Q("1", "C_L0 of eq. 34", min=0.0),
    "drag_coefficient_min": Q("1", "C_D0 of eq. 35", min=0.0),
    "drag_coefficient_max": Q("1", "C_Dmax of eq. 35", min=0.0),
    "cop_gamma": Q("1", "γ of eq. 41", positive=True),
    "wing_added_mass": Q("1", "factor on strip-theory wing added mass (0 = the paper's model)", min=0.0, max=10.0),
    "hinge_stiffness": Q("uN*m/rad", "K_h of eqs. 43-44", positive=True),
    "hinge_damping": Q("nN*m*s/rad", "D_h of eqs. 43-44", min=0.0),
    "transmission_stiffness": Q("uN*m/rad", "K_t of eqs. 47-48", min=0.0),
    "transmission_damping": Q("nN*m*s/rad", "D_t of eqs. 47-48", min=0.0),
}
PLANFORM_INPUT = {"planform": Input(PLANFORM_COLUMNS, doc="wing outline: chord / mean chord against span fraction",
                                    optional=True)}


def robot_params(p: dict, planform: Planform | None = None) -> RobotParams:
    """RobotParams from resolved SI parameters (a sweep point)."""
    body = p["robot_mass"] - 2 * p["wing_mass"]
    return RobotParams(
        fluid_density=p["fluid_density"], gravity=p["gravity"], body_mass=body,
        body_inertia=(p["body_inertia_xx"], p["body_inertia_yy"], p["body_inertia_zz"]),
        displaced_volume=p["displaced_volume"], buoyancy_height=p["buoyancy_height"],
        pressure_height=p["pressure_height"], body_areas=(p["body_area_x"], p["body_area_y"], p["body_area_z"]),
        body_drag_coefficient=p["body_drag_coefficient"], torque_coefficient=p["torque_coefficient"],
        wetted_area=p["wetted_area"], moment_arm=p["moment_arm"], added_mass_length=p["added_mass_length"],
        pivot_offset=p["pivot_offset"], pivot_height=p["pivot_height"], root_offset=p["root_offset"],
        wing_length=p["wing_length"], mean_chord=p["mean_chord"], planform=planform or default_planform(),
        strips=p["strips"], wing_mass=p["wing_mass"], wing_cm_span=p["wing_cm_span"],
        wing_cm_chord=p["wing_cm_chord"], wing_inertia_stroke=p["wing_inertia_stroke"],
        wing_inertia_pitch=p["wing_inertia_pitch"], actuator_inertia=p["actuator_inertia"],
        lift_coefficient=p["lift_coefficient"], drag_coefficient_min=p["drag_coefficient_min"],
        drag_coefficient_max=p["drag_coefficient_max"], cop_gamma=p["cop_gamma"],
        wing_added_mass=p["wing_added_mass"], hinge_stiffness=p["hinge_stiffness"],
        hinge_damping=p["hinge_damping"], transmission_stiffness=p["transmission_stiffness"],
        transmission_damping=p["transmission_damping"], actuator_amplitude=p["actuator_amplitude"],
        actuator_asymmetry=p["actuator_asymmetry"], frequency=p["frequency"])


def _planform(ctx) -> Planform | None:
    if "planform" not in ctx.data:
        return None
    df = ctx.data["planform"]
    pf = Planform(tuple(df["span_fraction"].astype(float)), tuple(df["chord_fraction"].astype(float)))
    try:
        pf.validate()
    except ValueError as exc:
        raise ctx.data_error("planform", str(exc), key="chord_fraction") from None
    return pf


def _checked_params(p: dict, planform=None) -> RobotParams:
    if p["robot_mass"] <= 2 * p["wing_mass"]:
        raise SpecError("robot_mass must exceed the two wings' mass (2 × wing_mass)", key="robot_mass")
    P = robot_params(p, planform)
    try:
        P.validate()
    except ValueError as exc:
        raise SpecError(str(exc), key=str(exc).split(" ")[0]) from None
    return P


def _backend(p: dict) -> str:
    from ..physics.dynamics import kernels

    if p["backend"] == "numba" and not kernels.available():
        raise SpecError("backend numba needs numba installed (pip install numba); use auto or numpy", key="backend")
    return p["backend"]


def _simulate_from(p: dict, P: RobotParams, backend: str, **extra):
    """One run from the initial attitude in ``p`` with the solver settings in ``p``."""
    q0, qd0 = initial_state(p["initial_roll"], p["initial_pitch"], p["initial_yaw"])
    return simulate(P, p["duration"], q0=q0, qd0=qd0, method=p["solver"], rtol=p["rtol"],
                    samples_per_period=p["samples_per_period"], backend=backend, **extra)


def run_point(job) -> dict:
    """One swimming run from rest (module level, so every sweep executor can ship it)."""
    p, planform = job
    sim = _simulate_from(p, robot_params(p, planform), p["backend"])
    row = {"frequency_hz": p["frequency"]}
    row.update(summarize(sim, p["steady_periods"]))
    m = sim.t >= sim.t_end - p["steady_periods"] / p["frequency"] - 1e-12
    row["stroke_amplitude_deg"] = float(np.degrees(0.5 * np.ptp(sim.q[m, 6]))) if m.any() else float("nan")
    row["hinge_pitch_amplitude_deg"] = float(np.degrees(0.5 * np.ptp(sim.q[m, 7]))) if m.any() else float("nan")
    row["status"] = sim.status
    row["simulated_s"] = sim.t_end
    row["wall_s"] = sim.wall_s
    row["rhs_evaluations"] = sim.nfev
    return row


# ----------------------------------------------------------------------------- figures


def _attitude_figure(result: Result):
    tr = result.tables["trajectory"]
    fig, axes = figs.new(3, 1, width=figs.SINGLE, height=5.2, sharex=True)
    t = tr["t_s"]
    for col, lab, c in (("roll_deg", "roll φ", "C0"), ("pitch_deg", "pitch θ", "C3"), ("yaw_deg", "yaw ψ", "C2")):
        axes[0].plot(t, tr[col], color=c, lw=0.9, label=lab)
    axes[0].set_ylabel("body attitude (°)")
    axes[0].legend(loc="upper right", ncol=3)
    axes[1].plot(t, tr["z_m"] * 1e3, color="k", lw=1.0)
    axes[1].set_ylabel("height of COM (mm)")
    axes[2].plot(t, tr["stroke_right_deg"], color="C0", lw=0.8, label="stroke α_r")
    axes[2].plot(t, tr["pitch_right_deg"], color="C1", lw=0.8, label="hinge pitch β_r")
    axes[2].set_ylabel("right wing (°)")
    axes[2].set_xlabel("time (s)")
    axes[2].legend(loc="upper right", ncol=2)
    for ax, letter in zip(axes, "ABC"):
        figs.panel_label(ax, letter)
    return fig


def _sketch_points(q, P: RobotParams):
    """Side-view (x, z) outlines of the body and both wings at state q (m)."""
    fr = Frames(q[None], P)
    Rb, X = fr.Rb[0], fr.X[0]
    body = np.array([X + Rb @ np.array([0, 0, -8e-3]), X + Rb @ np.array([0, 0, P.pivot_height])])
    s = np.array(P.planform.normalized().span)
    c = np.array(P.planform.normalized().chord) * P.mean_chord
    r = P.root_offset + s * P.wing_length
    le = np.stack([np.zeros_like(r), r, np.zeros_like(r)], axis=1)
    te = np.stack([np.zeros_like(r), r, -c], axis=1)
    outline_local = np.vstack([le, te[::-1], le[:1]])
    wings = [o + outline_local @ R.T for R, o in ((fr.Rr[0], fr.o_r[0]), (fr.Rl[0], fr.o_l[0]))]
    return body, wings


def _project(pts):
    """Oblique view (m -> mm): x to the right, z up, the y axis drawn receding up-right."""
    pts = np.atleast_2d(pts)
    return (pts[:, 0] + 0.5 * pts[:, 1]) * 1e3, (pts[:, 2] + 0.3 * pts[:, 1]) * 1e3


def _sketch_figure_builder(P: RobotParams):
    def build(result: Result):
        tr = result.tables["trajectory"]
        n = len(tr)
        idx = np.linspace(0, n - 1, 6).round().astype(int)
        fig, ax = figs.new(width=figs.DOUBLE, height=2.6)
        gap = 32e-3
        tops = []
        for k, i in enumerate(idx):
            row = tr.iloc[i]
            ang = np.radians(row[["roll_deg", "pitch_deg", "yaw_deg", "stroke_right_deg", "pitch_right_deg",
                                  "stroke_left_deg", "pitch_left_deg"]].to_numpy(float))
            qq = np.concatenate([[k * gap, 0.0, 0.0], ang])  # each instant drawn about its own COM
            body, wings = _sketch_points(qq, P)
            for w, c in zip(wings, ("C0", "C1")):
                hx, hz = _project(w)
                ax.fill(hx, hz, color=c, alpha=0.45, lw=0.6, ec=c)
            bx, bz = _project(body)
            ax.plot(bx, bz, color="k", lw=2.2, solid_capstyle="round")
            cx, cz = _project(qq[:3])
            ax.plot(cx, cz, "o", color="C3", ms=3, zorder=5)
            tops.append((cx[0], max(bz.max(), max(_project(w)[1].max() for w in wings))))
            ax.annotate(f"t = {row['t_s']:.2f} s\nz = {row['z_m'] * 1e3:.0f} mm\nθ = {row['pitch_deg']:.1f}°",
                        (cx[0], 0), xycoords=("data", "axes fraction"), xytext=(0, 2), textcoords="offset points",
                        ha="center", va="bottom", fontsize=6)
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm; instants drawn 32 mm apart)")
        ax.set_ylabel("z − z_COM (mm)")
        ax.set_title("oblique view: body axis (black), COM (red), right wing (blue), left wing (orange)", pad=4)
        ax.set_ylim(-32, 18)
        return fig

    return build


# ----------------------------------------------------------------------------- swim


def _erratum_values(res: Result, rng, P: RobotParams) -> None:
    q = rng.uniform(-0.8, 0.8, 10)
    qd = rng.normal(0, 3, 10)
    chk = printed.check_printed_equations(q, qd, P)
    res.add_value("eq12_printed_skew", float(chk["eq12_printed_skew"]), "1",
                  description="1 if eq. 12 as printed makes Ddot - 2C skew-symmetric")
    res.add_value("eq12_corrected_skew", float(chk["eq12_corrected_skew"]), "1")
    res.add_value("eq22_printed_matches", float(chk["eq22_matches"]), "1",
                  description="1 if eq. 22 as printed equals the derived right-wing velocity Jacobian")
    res.add_value("eq23_printed_matches", float(chk["eq23_matches"]), "1")
    res.add_value("eq25_printed_matches", float(chk["eq25_matches"]), "1",
                  description="eq. 25 with R_cf read as R_f")
    res.add_value("eq26_printed_matches", float(chk["eq26_matches"]), "1")
    res.add_value("eq22_printed_error", chk["eq22_error"], "1",
                  description="largest relative error of eq. 22's printed columns at a random state")


@analysis("swim", params=MODEL_PARAMS, inputs=PLANFORM_INPUT)
def swim(ctx) -> Result:
    """A swimming (or flying) run from rest: trajectory, Text S7.2 stability summary, figures."""
    p = ctx.p
    pf = _planform(ctx)
    P = _checked_params(p, pf)
    sim = _simulate_from(p, P, _backend(p))
    summ = summarize(sim, p["steady_periods"])
    res = Result()
    res.add_table("trajectory", pd.DataFrame(trajectory_columns(sim)))
    res.add_table("summary", pd.DataFrame([{k: summ[k] for k in SUMMARY_COLUMNS}]))
    res.add_table("status", pd.DataFrame([{
        "status": sim.status, "message": sim.message, "simulated_s": sim.t_end, "requested_s": p["duration"],
        "solver": sim.method, "rhs_evaluations": sim.nfev}]))
    wl = wing_loads_along(sim)
    res.add_table("wing_loads", pd.DataFrame({
        "t_s": sim.t, "force_x_mn": wl["force"][:, 0] * 1e3, "force_y_mn": wl["force"][:, 1] * 1e3,
        "force_z_mn": wl["force"][:, 2] * 1e3, "torque_x_unm": wl["torque"][:, 0] * 1e6,
        "torque_y_unm": wl["torque"][:, 1] * 1e6, "torque_z_unm": wl["torque"][:, 2] * 1e6}))
    # the wing scale is calibrated (hover lift at 265 Hz balances 175 mg), so every dynamic result rests on it
    basis = "calibrated"
    res.add_value("max_abs_pitch", np.radians(summ["max_abs_pitch_deg"]), "rad", basis=basis)
    res.add_value("max_abs_roll", np.radians(summ["max_abs_roll_deg"]), "rad", basis=basis)
    res.add_value("pitch_amplitude", np.radians(summ["pitch_amplitude_deg"]), "rad", basis=basis)
    res.add_value("pitch_bias", np.radians(summ["pitch_bias_deg"]), "rad", basis=basis)
    res.add_value("mean_ascent_speed", summ["mean_ascent_speed_mps"], "m/s", basis=basis)
    res.add_value("stable", float(summ["stable"]), "1", basis=basis)
    upright = sim.status == "ok" and summ["max_abs_pitch_deg"] < 90 and summ["max_abs_roll_deg"] < 90
    res.add_value("upright", float(upright), "1", basis=basis,
                  description="first Text S7.2 condition only: max |pitch|, |roll| < 90 deg over a complete run")
    res.add_value("run_complete", float(sim.status == "ok"), "1")
    res.add_value("wall_time_per_simulated_second", sim.wall_s / max(sim.t_end, 1e-12), "1")
    if sim.t_end >= p["steady_periods"] / p["frequency"]:
        F = cycle_mean_wing_force(sim, p["steady_periods"])
        res.add_value("mean_wing_vertical_force", F[2], "N")
    _erratum_values(res, ctx.rng(), P)
    w_net = (P.total_mass - P.fluid_density * P.displaced_volume) * P.gravity
    res.notes.append(
        f"{p['frequency']:g} Hz in a fluid of {p['fluid_density']:g} kg/m³ for {sim.t_end:.3g} s "
        f"(status {sim.status}; {sim.nfev} right-hand-side evaluations, {sim.wall_s:.1f} s wall): "
        f"pitch amplitude {summ['pitch_amplitude_deg']:.2f}°, bias {summ['pitch_bias_deg']:.2f}°, "
        f"max |pitch| {summ['max_abs_pitch_deg']:.2f}°, max |roll| {summ['max_abs_roll_deg']:.2g}°, "
        f"mean ascent speed {summ['mean_ascent_speed_mps'] * 100:.2f} cm/s over the last {p['steady_periods']} "
        f"periods; stable (Text S7.2) = {summ['stable']}.")
    if "mean_wing_vertical_force" in res.values:
        res.notes.append(
            f"Cycle-mean vertical fluid force of the wings {res.value('mean_wing_vertical_force') * 1e3:.3f} mN "
            f"against the weight net of buoyancy {w_net * 1e3:.3f} mN (body drag balances the rest).")
    if sim.status != "ok":
        res.notes.append(f"The run did not complete: {sim.message}.")
    res.add_figure("swim_attitude", _attitude_figure)
    res.add_figure("swim_sketch", _sketch_figure_builder(P))
    return res


# ----------------------------------------------------------------------------- swim-sweep

SWEEP_PARAMS = dict(MODEL_PARAMS)
SWEEP_PARAMS.update({
    "low_frequency": Q("Hz", "Movie S5: the previous design plunges at this frequency", positive=True),
    "high_frequency": Q("Hz", "Movie S5: stable and rising at this frequency", positive=True),
    "resonant_frequency": Q("Hz", "Fig. S2 / Movie S5: the new design's resonant frequency", positive=True),
    "compare_eq62": Bool("set the simplified pitch model of eq. 62 (Text S7.2) beside the sweep"),
    "calibrate_drive": Bool("also find the actuator amplitude giving target_ascent_speed at resonant_frequency "
                            "and repeat the sweep with it (basis: calibrated)"),
    "target_ascent_speed": Q("cm/s", "ascent speed the calibration aims for (Fig. S2: 2 cm/s)", positive=True),
})


def calibrate_amplitude(p: dict, planform, target: float, frequency: float, *, max_factor: float = 8.0,
                        iterations: int = 12, rel_tol: float = 0.02) -> tuple[float, dict, list]:
    """Actuator amplitude at which the mean ascent speed at ``frequency`` equals ``target`` (bisection on log A).

    Returns (A, the run summary at A, the list of (A, speed) tried). A is nan when even
    ``max_factor`` times the starting amplitude does not reach the target.
    """
    base = dict(p, frequency=frequency)
    tried = []

    def speed(a):
        row = run_point((dict(base, actuator_amplitude=a), planform))
        v = row["mean_ascent_speed_mps"] if row["status"] == "ok" else -np.inf
        tried.append((a, v))
        return v, row

    lo = max(p["actuator_amplitude"], 1e-7)
    v_lo, row_lo = speed(lo)
    if v_lo >= target:
        return lo, row_lo, tried
    start = lo
    hi, v_hi, row_hi = lo, v_lo, row_lo
    while v_hi < target:
        hi *= 2.0
        if hi > max_factor * start * (1 + 1e-12):
            return float("nan"), row_hi, tried
        v_hi, row_hi = speed(hi)
        if v_hi < target:
            lo, v_lo = hi, v_hi
    best = (hi, row_hi)
    for _ in range(iterations):
        mid = np.sqrt(lo * hi)
        v, row = speed(mid)
        if v >= target:
            hi, best = mid, (mid, row)
        else:
            lo = mid
        if abs(v - target) <= rel_tol * target:
            best = (mid, row)
            break
    return best[0], best[1], tried


def _nearest(table: pd.DataFrame, f: float) -> pd.Series:
    i = int(np.argmin(np.abs(table["frequency_hz"].to_numpy() - f)))
    return table.iloc[i]


def _eq62_rows(table: pd.DataFrame, P: RobotParams):
    """Eq. 62 with its printed coefficients, driven with the 10-DOF model's own stroke amplitude."""
    try:
        from ..physics import stability as st
    except ImportError:  # pragma: no cover - depends on the other module being present
        return None
    a0 = np.radians(table["stroke_amplitude_deg"].to_numpy(float))
    ok = np.isfinite(a0)
    if not ok.any():
        return None
    model = st.PitchModel(A0=1e-9, A1=2e-4, A2=5e-8, buoyancy_force=0.2e-3, buoyancy_arm=2e-3, bias_torque=1e-7,
                          wing_span=P.wing_length, mean_chord=P.mean_chord,
                          stroke_amplitude=np.where(ok, a0, np.nanmean(a0)),
                          frequency=table["frequency_hz"].to_numpy(float))
    ss = st.steady_state(model)
    return pd.DataFrame({"eq62_pitch_amplitude_deg": np.degrees(ss.amplitude), "eq62_pitch_bias_deg":
                         np.degrees(ss.bias), "eq62_status": ss.status})


def _monotone_decreasing(y) -> bool:
    y = np.asarray(y, float)
    return bool(np.all(np.isfinite(y)) and np.all(np.diff(y) <= 1e-9))


@analysis("swim-sweep", params=SWEEP_PARAMS, inputs=PLANFORM_INPUT)
def swim_sweep(ctx) -> Result:
    """Frequency sweep of the swimming model: pitch amplitude, bias, ascent speed and stability."""
    p = ctx.p
    pf = _planform(ctx)
    points = ctx.points()
    for q in points:
        _checked_params(q, pf)
        _backend(q)
    rows = ctx.map(run_point, [(q, pf) for q in points])
    table = pd.DataFrame(rows).sort_values("frequency_hz").reset_index(drop=True)
    P = robot_params(p, pf)
    eq62 = _eq62_rows(table, P) if p["compare_eq62"] else None
    if eq62 is not None:
        table = pd.concat([table, eq62], axis=1)
    res = Result()
    res.add_table("sweep", table)
    lo, hi, fr = _nearest(table, p["low_frequency"]), _nearest(table, p["high_frequency"]), \
        _nearest(table, p["resonant_frequency"])
    cb = "calibrated"  # the wing scale is calibrated to the hover lift (see experiments/swim.yaml)
    res.add_value("low_frequency_unstable", float(not lo["stable"]), "1", basis=cb)
    res.add_value("high_frequency_stable", float(hi["stable"]), "1", basis=cb)
    res.add_value("resonant_stable", float(fr["stable"]), "1", basis=cb)
    res.add_value("resonant_pitch_amplitude", np.radians(fr["pitch_amplitude_deg"]), "rad", basis=cb)
    res.add_value("resonant_ascent_speed", fr["mean_ascent_speed_mps"], "m/s", basis=cb)
    done = table[table["status"] == "ok"]
    res.add_value("amplitude_falls_with_frequency", float(_monotone_decreasing(done["pitch_amplitude_deg"])), "1",
                  basis=cb)
    res.add_value("bias_falls_with_frequency", float(_monotone_decreasing(np.abs(done["pitch_bias_deg"]))), "1",
                  basis=cb)
    res.add_value("stable_points", float(table["stable"].sum()), "1")
    if not table["stable"].any():
        res.note_claim("movie-s5-5hz-plunges", "Only trivially: no frequency of the sweep is stable with these "
                       "assumptions (the robot sinks at every frequency), so 5 Hz failing says nothing about frequency.")
    sink = table["mean_ascent_speed_mps"] <= 0
    if sink.all():
        for cid in ("fig-s2-stable-9hz", "fig-s2-speed-2cm-s", "movie-s5-11hz-rises"):
            res.note_claim(cid, "The modelled wings do not lift the robot's weight net of buoyancy at any swept "
                           "frequency: the hinge barely pitches at low frequency (angle of attack near 90°, drag "
                           "but little lift). A larger stroke makes it rise: see the calibrated-drive claims and "
                           "docs/dynamics.md.")
    sim_s, wall_s = table["simulated_s"].sum(), table["wall_s"].sum()
    res.add_value("simulated_seconds_per_wall_second", sim_s / max(wall_s, 1e-12), "1")
    res.notes.append(
        f"{len(table)} frequencies from {table['frequency_hz'].min():g} to {table['frequency_hz'].max():g} Hz, "
        f"{p['duration']:g} s each from rest; stable at " +
        (", ".join(f"{f:g}" for f in table.loc[table["stable"], "frequency_hz"]) or "none") + " Hz. "
        f"At {fr['frequency_hz']:g} Hz: pitch amplitude {fr['pitch_amplitude_deg']:.2f}°, ascent speed "
        f"{fr['mean_ascent_speed_mps'] * 100:.2f} cm/s, stroke ±{fr['stroke_amplitude_deg']:.1f}°.")
    if p["compare_eq62"] and eq62 is None:
        res.notes.append("The eq. 62 comparison was skipped: beerepro.physics.stability is not available.")
    elif eq62 is not None:
        res.notes.append("Eq. 62 (Text S7.2, printed coefficients, R = wing length, R' = mean chord) was driven "
                         "with the stroke amplitude the 10-DOF model produced at each frequency.")

    def fig(result: Result):
        t = result.tables["sweep"]
        f = t["frequency_hz"]
        fg, axes = figs.new(3, 1, width=figs.SINGLE, height=5.4, sharex=True)
        axes[0].plot(f, t["pitch_amplitude_deg"], "o-", color="C3", label="amplitude, 10-DOF")
        axes[0].plot(f, t["pitch_bias_deg"], "s:", color="C3", mfc="none", label="bias, 10-DOF")
        if "eq62_pitch_amplitude_deg" in t:
            axes[0].plot(f, t["eq62_pitch_amplitude_deg"], "-", color="0.4", label="amplitude, eq. 62")
            axes[0].plot(f, t["eq62_pitch_bias_deg"], ":", color="0.4", label="bias, eq. 62")
        axes[0].set_ylabel("body pitch (°)")
        axes[0].legend(ncol=2, fontsize=6)
        axes[1].plot(f, t["mean_ascent_speed_mps"] * 100, "o-", color="k")
        axes[1].axhline(0, color="0.6", lw=0.6)
        axes[1].set_ylabel("ascent speed (cm/s)")
        st_ = t["stable"].astype(bool)
        axes[2].plot(f[st_], np.ones(st_.sum()), "o", color="C2", label="stable")
        axes[2].plot(f[~st_], np.zeros((~st_).sum()), "x", color="C3", label="unstable")
        axes[2].set_yticks([0, 1], ["no", "yes"])
        axes[2].set_ylim(-0.5, 1.5)
        axes[2].set_ylabel("stable (Text S7.2)")
        axes[2].set_xlabel("flapping frequency (Hz)")
        axes[2].legend(loc="center right")
        for ax, letter in zip(axes, "ABC"):
            figs.panel_label(ax, letter)
        return fg

    res.add_figure("swim_sweep", fig)
    if p["calibrate_drive"]:
        _calibrated_sweep(ctx, res, points, pf, p)
    else:
        res.add_value("calibrated_actuator_amplitude", float("nan"), "N*m", basis="calibrated")
        _no_calibration(res, "the calibration was switched off (calibrate_drive: false)")
    return res


CAL_VALUES = {"cal_resonant_ascent_speed": "m/s", "cal_resonant_pitch_amplitude": "rad", "cal_resonant_stable": "1",
              "cal_low_frequency_unstable": "1", "cal_high_frequency_stable": "1",
              "cal_amplitude_falls_with_frequency": "1", "cal_bias_falls_with_frequency": "1"}


def _no_calibration(res: Result, why: str) -> None:
    for k, u in CAL_VALUES.items():
        res.add_value(k, float("nan"), u, basis="calibrated")
    for cid in ("fig-s2-speed-calibrated", "fig-s2-pitch-under-5deg-calibrated", "movie-s5-5hz-plunges-calibrated",
                "movie-s5-11hz-rises-calibrated", "fig-s12f-amplitude-falls-calibrated"):
        res.note_claim(cid, f"Not evaluated: {why}.")


def _calibrated_sweep(ctx, res: Result, points, pf, p) -> None:
    target = p["target_ascent_speed"]
    A, row, tried = calibrate_amplitude(p, pf, target, p["resonant_frequency"])
    res.add_table("calibration", pd.DataFrame(tried, columns=["actuator_amplitude_unm", "mean_ascent_speed_mps"])
                  .assign(actuator_amplitude_unm=lambda d: d["actuator_amplitude_unm"] * 1e6))
    res.add_value("calibrated_actuator_amplitude", A, "N*m", basis="calibrated")
    if not np.isfinite(A):
        why = (f"no actuator amplitude up to 8x {p['actuator_amplitude'] * 1e6:g} µN·m gives "
               f"{target * 100:g} cm/s at {p['resonant_frequency']:g} Hz")
        res.notes.append(f"Calibration: {why}.")
        _no_calibration(res, why)
        return
    rows = ctx.map(run_point, [(dict(q, actuator_amplitude=A), pf) for q in points])
    t = pd.DataFrame(rows).sort_values("frequency_hz").reset_index(drop=True)
    res.add_table("sweep_calibrated", t)
    lo, hi, fr = _nearest(t, p["low_frequency"]), _nearest(t, p["high_frequency"]), \
        _nearest(t, p["resonant_frequency"])
    done = t[t["status"] == "ok"]
    vals = {
        "cal_resonant_ascent_speed": (fr["mean_ascent_speed_mps"], "m/s"),
        "cal_resonant_pitch_amplitude": (np.radians(fr["pitch_amplitude_deg"]), "rad"),
        "cal_resonant_stable": (float(fr["stable"]), "1"),
        "cal_low_frequency_unstable": (float(not lo["stable"]), "1"),
        "cal_high_frequency_stable": (float(hi["stable"]), "1"),
        "cal_amplitude_falls_with_frequency": (float(_monotone_decreasing(done["pitch_amplitude_deg"])), "1"),
        "cal_bias_falls_with_frequency": (float(_monotone_decreasing(np.abs(done["pitch_bias_deg"]))), "1"),
    }
    for k, (v, u) in vals.items():
        res.add_value(k, v, u, basis="calibrated")
    res.notes.append(
        f"Calibrated drive: A = {A * 1e6:.1f} µN·m gives {fr['mean_ascent_speed_mps'] * 100:.2f} cm/s at "
        f"{fr['frequency_hz']:g} Hz (stroke ±{fr['stroke_amplitude_deg']:.1f}°, hinge ±"
        f"{fr['hinge_pitch_amplitude_deg']:.1f}°, pitch amplitude {fr['pitch_amplitude_deg']:.2f}°); with it the "
        f"sweep is stable at " + (", ".join(f"{f:g}" for f in t.loc[t["stable"], "frequency_hz"]) or "none") + " Hz.")

    def fig(result: Result):
        tt = result.tables["sweep_calibrated"]
        fg, axes = figs.new(2, 1, width=figs.SINGLE, height=3.8, sharex=True)
        axes[0].plot(tt["frequency_hz"], tt["pitch_amplitude_deg"], "o-", color="C3", label="amplitude")
        axes[0].plot(tt["frequency_hz"], tt["pitch_bias_deg"], "s:", color="C3", mfc="none", label="bias")
        axes[0].set_ylabel("body pitch (°)")
        axes[0].legend(fontsize=6)
        axes[0].set_title(f"calibrated drive A = {A * 1e6:.0f} µN·m", fontsize=7)
        st_ = tt["stable"].astype(bool)
        axes[1].plot(tt["frequency_hz"], tt["mean_ascent_speed_mps"] * 100, "-", color="k", lw=0.8)
        axes[1].plot(tt["frequency_hz"][st_], tt["mean_ascent_speed_mps"][st_] * 100, "o", color="C2",
                     label="stable")
        axes[1].plot(tt["frequency_hz"][~st_], tt["mean_ascent_speed_mps"][~st_] * 100, "x", color="C3",
                     label="unstable")
        axes[1].axhline(0, color="0.6", lw=0.6)
        axes[1].set_ylabel("ascent speed (cm/s)")
        axes[1].set_xlabel("flapping frequency (Hz)")
        axes[1].legend(fontsize=6)
        for ax, letter in zip(axes, "AB"):
            figs.panel_label(ax, letter)
        return fg

    res.add_figure("swim_sweep_calibrated", fig)


# ----------------------------------------------------------------------------- hover

HOVER_PARAMS = dict(MODEL_PARAMS)
HOVER_PARAMS.update({"clamp_body": Bool("hold the body fixed (tethered) so only the wings move")})


@analysis("hover", params=HOVER_PARAMS, inputs=PLANFORM_INPUT)
def hover(ctx) -> Result:
    """The same model in air at the flight frequency: wing kinematics and cycle-mean lift against the weight."""
    p = ctx.p
    pf = _planform(ctx)
    P = _checked_params(p, pf)
    sim = _simulate_from(p, P, _backend(p), clamp_body=p["clamp_body"])
    K = p["steady_periods"]
    if sim.status != "ok" or sim.t_end < K / p["frequency"]:
        raise SpecError(f"the hover run did not reach {K} full periods ({sim.status}: {sim.message})",
                        key="duration")
    T = 1.0 / p["frequency"]
    m = sim.t >= sim.t_end - T - 1e-12
    kin = pd.DataFrame({
        "phase": (sim.t[m] - (sim.t_end - T)) / T,
        "stroke_right_deg": np.degrees(sim.q[m, 6]), "pitch_right_deg": np.degrees(sim.q[m, 7]),
        "stroke_left_deg": np.degrees(sim.q[m, 8]), "pitch_left_deg": np.degrees(sim.q[m, 9])})
    F = cycle_mean_wing_force(sim, K)
    W = P.total_mass * P.gravity
    res = Result()
    res.add_table("kinematics", kin)
    mk = sim.t >= sim.t_end - K * T - 1e-12
    stroke = 0.5 * np.ptp(sim.q[mk, 6])
    hinge = 0.5 * np.ptp(sim.q[mk, 7])
    res.add_table("lift", pd.DataFrame([{
        "frequency_hz": p["frequency"], "stroke_amplitude_deg": np.degrees(stroke),
        "hinge_pitch_amplitude_deg": np.degrees(hinge), "mean_lift_mn": F[2] * 1e3,
        "weight_mn": W * 1e3, "lift_to_weight": F[2] / W}]))
    res.add_value("stroke_amplitude", stroke, "rad", basis="calibrated")
    res.add_value("hinge_pitch_amplitude", hinge, "rad", basis="calibrated")
    res.add_value("mean_lift", F[2], "N", basis="calibrated")
    res.add_value("lift_to_weight", F[2] / W, "1", basis="calibrated")
    res.add_value("lift_supports_weight", float(F[2] >= W), "1", basis="calibrated")
    res.notes.append(
        f"In a fluid of {p['fluid_density']:g} kg/m³ at {p['frequency']:g} Hz "
        f"({'body clamped' if p['clamp_body'] else 'free body'}), over the last {K} periods: stroke "
        f"±{np.degrees(stroke):.1f}°, hinge pitch ±{np.degrees(hinge):.1f}°, cycle-mean lift "
        f"{F[2] * 1e3:.3f} mN = {F[2] / W:.2f}× the {P.total_mass * 1e6:.0f} mg weight ({W * 1e3:.3f} mN).")

    def fig(result: Result):
        k = result.tables["kinematics"]
        fg, ax = figs.new(width=figs.SINGLE, height=2.4)
        ax.plot(k["phase"], k["stroke_right_deg"], color="C0", label="stroke α_r")
        ax.plot(k["phase"], k["pitch_right_deg"], color="C1", label="hinge pitch β_r")
        ax.axhline(0, color="0.7", lw=0.5)
        ax.set_xlabel("time / flapping period")
        ax.set_ylabel("angle (°)")
        ax.set_xlim(0, 1)
        ax.legend(loc="upper right", fontsize=6)
        ax.set_title(f"{p['frequency']:g} Hz in air: lift / weight = {F[2] / W:.2f}")
        return fg

    res.add_figure("hover_kinematics", fig)
    return res
