"""Text S4, eqs. 2–8: the impulse–momentum balance of take-off, solved for the water's momentum p_w."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.errors import SpecError
from ..engine.registry import Choice, Input, Int, Q, analysis
from ..engine.result import Result
from ..physics import takeoff as tk
from .text_s4_pressure import TRACE, calibrated_basis, use_optional

TERMS = ("explosion", "viscous", "drag", "surface_tension", "gravity")
# masses compared in tables/mass_sensitivity.csv (kg): Table S2; the hovering robot (Movie S1);
# each with the 20 mg FR4 plate of the reinforced sealed chamber (Text S4)
MASSES = {"Table S2": 170e-6, "robot (Movie S1)": 175e-6, "Table S2 + FR4 plate": 190e-6,
          "robot + FR4 plate": 195e-6}
FIRST_MS = 1e-3

CASE_PARAMS = {
    "exit_time": Q("ms", "t_exit: time from ignition until the robot has left the water", positive=True),
    "exit_speed": Q("m/s", "v_exit: robot speed on leaving the water"),
    "robot_mass": Q("mg", "m_r = m: robot mass", positive=True),
    "stated_water_momentum": Q("mN*s", "the paper's p_w for this case (only for the 10 % check)", min=0),
}


def _params():
    p = dict(CASE_PARAMS)
    p.update({f"reference_{k}": Q(v.unit, f"{v.doc} (for --reference-pressure)", min=v.min, max=v.max)
              if not v.exclusive_min else Q(v.unit, f"{v.doc} (for --reference-pressure)", positive=True)
              for k, v in CASE_PARAMS.items()})
    p.update({
        "ignition_time": Q("ms", "time of ignition on the pressure trace's clock (t = 0 of eq. 2)"),
        "velocity_profile": Choice("auto", "impulse", "linear", "constant", "trajectory",
                                   doc="u(t) for eqs. 4–5; auto: the trajectory if given, else impulse"),
        "trajectory_smoothing": Int("samples in the local straight-line fit giving dz/dt of a trajectory",
                                    min=2, max=101),
        "top_area": Q("mm^2", "A_t: top plate area (Table S2)", positive=True),
        "wetted_area": Q("mm^2", "A_w: wetted area (Table S2)", min=0),
        "viscosity": Q("mPa*s", "μ: water viscosity (Table S2)", min=0),
        "kinematic_viscosity": Q("mm^2/s", "ν: kinematic viscosity (Table S2)", positive=True),
        "water_density": Q("kg/m^3", "ρ: water density", positive=True),
        "drag_coefficient": Q("1", "C_D: drag coefficient (Table S2)", min=0),
        "surface_tension": Q("mN/m", "γ: soapy-water surface tension (Table S2)", min=0),
        "beam_length": Q("mm", "L: balance beam length (Table S2)", min=0),
        "gravity": Q("m/s^2", "g (Table S2)", min=0),
    })
    return p


def _case(ctx, pname: str, tname: str | None, pre: str) -> dict:
    """Everything for one case: the trace, u(t) for every profile, the budget, the sensitivity rows."""
    P = ctx.p
    df = ctx.data[pname]
    t = df["t_s"].to_numpy() - P["ignition_time"]
    pr = df["pressure_pa"].to_numpy()
    te, ve, m = P[f"{pre}exit_time"], P[f"{pre}exit_speed"], P[f"{pre}robot_mass"]
    try:
        tk.check_time(t, "t_s")
        ev = tk.detect_pressure_events(t, pr, ignition_time=0.0)
    except ValueError as exc:
        raise ctx.data_error(pname, str(exc), key="pressure_pa" if "pulse" in str(exc) else "t_s") from None
    if not (0 < te <= t[-1]) or t[0] > 0:
        raise ctx.data_error(pname, f"exit time {te * 1e3:.4g} ms is outside the trace, which covers "
                                    f"{t[0] * 1e3:.4g} to {t[-1] * 1e3:.4g} ms after ignition", key="t_s")
    q = pr - ev.baseline
    phys = dict(top_area=P["top_area"], wetted_area=P["wetted_area"], viscosity=P["viscosity"],
                kinematic_viscosity=P["kinematic_viscosity"], water_density=P["water_density"],
                drag_coefficient=P["drag_coefficient"], surface_tension=P["surface_tension"],
                beam_length=P["beam_length"], gravity=P["gravity"])
    profiles = {}
    try:
        for kind in tk.PROFILES:
            profiles[kind] = tk.velocity_profile(kind, exit_time=te, exit_speed=ve, t=t, pressure=q)
    except ValueError as exc:
        raise ctx.data_error(pname, str(exc), key="pressure_pa") from None
    traj_note = ""
    if tname is not None and use_optional(ctx, tname):
        tr = ctx.data[tname]
        if "trial" in tr.columns and tr["trial"].nunique() > 1:
            raise ctx.data_error(tname, f"holds {tr['trial'].nunique()} trials; give one take-off", key="trial")
        tt = tr["t_s"].to_numpy()
        try:
            profiles["trajectory"] = tk.trajectory_velocity(tt, tr["z_m"].to_numpy(),
                                                            smooth_samples=P["trajectory_smoothing"])
        except ValueError as exc:
            raise ctx.data_error(tname, str(exc), key="t_s") from None
        if tt[-1] < te:
            raise ctx.data_error(tname, f"the trajectory ends at {tt[-1] * 1e3:.4g} ms, before the exit time "
                                        f"{te * 1e3:.4g} ms", key="t_s")
        u_end = float(profiles["trajectory"](te))
        traj_note = f"the trajectory gives u(t_exit) = {u_end:.3g} m/s against v_exit = {ve:.3g} m/s"
    choice = P["velocity_profile"]
    if choice == "auto":
        choice = "trajectory" if "trajectory" in profiles else "impulse"
    if choice not in profiles:
        raise SpecError("'trajectory' needs a trajectory input (--trajectory FILE); or choose auto, impulse, linear "
                        "or constant", key="velocity_profile")
    budgets = {k: tk.impulse_budget(t, q, u, exit_time=te, exit_speed=ve, mass=m, **phys)
               for k, u in profiles.items()}
    b = budgets[choice]
    imp_first = P["top_area"] * tk.trapezoid_between(t, q, 0.0, min(FIRST_MS, t[-1]))
    return dict(t=t, q=q, ev=ev, te=te, ve=ve, m=m, profiles=profiles, budgets=budgets, choice=choice, b=b,
                phys=phys, imp_first=imp_first, traj_note=traj_note, file=ctx.input_path(pname).name,
                stated=P[f"{pre}stated_water_momentum"])


@analysis("water-momentum", params=_params(), inputs={
    "pressure": Input(TRACE),
    "trajectory": Input(("t_s", "z_m"), optional=True),
    "reference_pressure": Input(TRACE, optional=True),
    "reference_trajectory": Input(("t_s", "z_m"), optional=True),
})
def water_momentum(ctx) -> Result:
    """Integrate every force of eq. 2 over [0, t_exit] and solve for the water momentum p_w; report each
    term's impulse, how p_w depends on the assumed velocity history, and what the robot mass changes."""
    res = Result()
    cases = [("data", "pressure", "trajectory", "")]
    if use_optional(ctx, "reference_pressure"):
        cases.append(("reference", "reference_pressure", "reference_trajectory", "reference_"))
    elif use_optional(ctx, "reference_trajectory"):
        raise ctx.data_error("reference_trajectory", "a reference trajectory needs --reference-pressure",
                             key="reference_pressure")
    out = {}
    budget_rows, prof_rows, mass_rows = [], [], []
    for label, pname, tname, pre in cases:
        c = _case(ctx, pname, tname, pre)
        out[label] = c
        basis = calibrated_basis(ctx, pname)
        b = c["b"]
        for term in TERMS:
            budget_rows.append({"case": label, "term": term, "impulse_n_s": b.terms[term],
                                "impulse_mn_s": b.terms[term] * 1e3,
                                "fraction_of_explosion": b.terms[term] / b.terms["explosion"]})
        for kind, bb in c["budgets"].items():
            prof_rows.append({"case": label, "profile": kind, "used": kind == c["choice"],
                              "viscous_mn_s": bb.terms["viscous"] * 1e3, "drag_mn_s": bb.terms["drag"] * 1e3,
                              "net_impulse_mn_s": bb.net_impulse * 1e3, "water_momentum_mn_s": bb.water_momentum * 1e3,
                              "robot_fraction_pct": 100 * bb.robot_momentum / bb.net_impulse})
        for mname, mass in MASSES.items():
            bm = tk.impulse_budget(c["t"], c["q"], c["profiles"][c["choice"]], exit_time=c["te"],
                                   exit_speed=c["ve"], mass=mass, **c["phys"])
            mass_rows.append({"case": label, "mass": mname, "mass_mg": mass * 1e6,
                              "robot_momentum_mn_s": bm.robot_momentum * 1e3,
                              "water_momentum_mn_s": bm.water_momentum * 1e3,
                              "robot_fraction_pct": 100 * bm.robot_momentum / bm.net_impulse,
                              "stated_robot_fraction_pct": 100 * mass * c["ve"] / (mass * c["ve"] + c["stated"])})
        spread = [bb.water_momentum for bb in c["budgets"].values()]
        others = sum(abs(v) for k, v in b.terms.items() if k != "explosion")
        pm_st = c["m"] * c["ve"]
        vals = {
            "water_momentum": (b.water_momentum, "N*s"), "net_impulse": (b.net_impulse, "N*s"),
            "robot_momentum": (b.robot_momentum, "N*s"), "explosion_impulse": (b.terms["explosion"], "N*s"),
            "eq8_water_momentum": (b.eq8_water_momentum, "N*s"),
            "eq8_exit_speed": ((b.terms["explosion"] - b.water_momentum) / c["m"], "m/s"),
            "momentum_fraction": (b.robot_momentum / b.net_impulse, "1"),
            "water_momentum_profile_min": (min(spread), "N*s"), "water_momentum_profile_max": (max(spread), "N*s"),
            "other_terms_over_explosion": (others / b.terms["explosion"], "1"),
            "peak_explosion_force": (c["ev"].peak * ctx.p["top_area"], "N"),
            "mean_explosion_force_first_ms": (c["imp_first"] / FIRST_MS, "N"),
        }
        for k, (v, u) in vals.items():
            res.add_value(f"{pre}{k}", v, u, basis=basis)
        ev = c["ev"]
        res.notes.append(
            f"{label} ({c['file']}; t_exit {c['te'] * 1e3:g} ms, v_exit {c['ve']:g} m/s, m {c['m'] * 1e6:g} mg, "
            f"u(t): {c['choice']}): explosion {b.terms['explosion'] * 1e3:.3f}, viscous {b.terms['viscous'] * 1e3:.4f}, "
            f"drag {b.terms['drag'] * 1e3:.3f}, surface tension {b.terms['surface_tension'] * 1e3:.4f}, gravity "
            f"{b.terms['gravity'] * 1e3:.4f} mN·s → net {b.net_impulse * 1e3:.3f} mN·s, robot {b.robot_momentum * 1e3:.3f} "
            f"mN·s ({100 * b.robot_momentum / b.net_impulse:.1f} % of net), p_w = {b.water_momentum * 1e3:.3f} mN·s "
            f"(eq. 8: {b.eq8_water_momentum * 1e3:.3f}). Across u(t) profiles p_w spans {min(spread) * 1e3:.3f}–"
            f"{max(spread) * 1e3:.3f} mN·s. The pressure first falls below zero {ev.t_fall * 1e3:.3f} ms after "
            f"ignition, {'before' if ev.t_fall < c['te'] else 'after'} exit."
            + (f" Note: {c['traj_note']}." if c["traj_note"] else ""))
        res.notes.append(
            f"{label}: with the paper's p_w = {c['stated'] * 1e3:g} mN·s and m = {c['m'] * 1e6:g} mg the robot carries "
            f"{100 * pm_st / (pm_st + c['stated']):.1f} % of the net impulse; it would be 10 % only below "
            f"{c['stated'] / (9 * c['ve']) * 1e6:.0f} mg. Eq. 8 (explosion only) would give v_exit = "
            f"{(b.terms['explosion'] - b.water_momentum) / c['m']:.2f} m/s instead of {c['ve']:g} m/s: the robot's "
            f"momentum is of the size of the neglected drag impulse, so 'explosion dominates' does not make eq. 8 a "
            f"good approximation of v_exit.")
    P = ctx.p
    for pre in ("", "reference_"):  # the paper's own numbers: no data needed
        pm, pw, te, ve = (P[f"{pre}robot_mass"] * P[f"{pre}exit_speed"], P[f"{pre}stated_water_momentum"],
                          P[f"{pre}exit_time"], P[f"{pre}exit_speed"])
        res.add_value(f"{pre}stated_momentum_fraction", pm / (pm + pw), "1",
                      description="m v_exit / (m v_exit + p_w) from the paper's own numbers")
        res.add_value(f"{pre}stated_mean_explosion_force", (pm + pw) / te, "N",
                      description="(m v_exit + p_w) / t_exit from the paper's own numbers")
        res.add_value(f"{pre}mass_for_10pct", pw / (9 * ve) if ve > 0 else float("nan"), "kg",
                      description="largest mass for which m v / (m v + p_w) <= 10 % with the paper's p_w")
    if "reference" not in out:
        for k in ("water_momentum", "net_impulse", "robot_momentum", "momentum_fraction",
                  "mean_explosion_force_first_ms", "eq8_exit_speed"):
            res.add_value(f"reference_{k}", float("nan"), res.values[k].unit, basis=calibrated_basis(ctx, "pressure"),
                          description="no reference trace")
        res.notes.append("No --reference-pressure: the reference case is not computed (its values are NaN).")
        for cid in ("s4-pw-sealed-7", "s4-fexpl-several-n-sealed", "s4-eq8-sealed"):
            res.note_claim(cid, "Not computed: no --reference-pressure trace was given.")
    res.add_table("impulse_budget", pd.DataFrame(budget_rows))
    res.add_table("profile_sensitivity", pd.DataFrame(prof_rows))
    ms = pd.DataFrame(mass_rows)
    res.add_table("mass_sensitivity", ms)
    for label in out:
        d = ms[ms["case"] == label]
        res.notes.append(f"{label}: across masses {d['mass_mg'].min():g}–{d['mass_mg'].max():g} mg, p_w moves by "
                         f"{(d['water_momentum_mn_s'].max() - d['water_momentum_mn_s'].min()) * 1e3:.0f} µN·s and the "
                         f"stated robot share stays {d['stated_robot_fraction_pct'].min():.1f}–"
                         f"{d['stated_robot_fraction_pct'].max():.1f} %: no claim depends on which mass is used.")
    if any(ctx.basis(n) == "synthetic" for _, n, _, _ in cases):
        res.notes.append("The shipped traces are SYNTHETIC and calibrated so that eq. 2 with the default (impulse) "
                         "profile gives the paper's p_w: p_w is then a round trip; the profile spread, the 10 % "
                         "statement and eq. 8 are what the run tests.")

    # ------------------------------------------------------------------ figures
    def fig_budget(result: Result):
        fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.85, height=2.6)
        ax = axes[0]
        labels = list(out)
        y = np.arange(len(TERMS))
        h = 0.8 / len(labels)
        for i, lab in enumerate(labels):
            b = out[lab]["b"]
            mag = [abs(b.terms[k]) * 1e3 for k in TERMS]
            ax.barh(y + (i - (len(labels) - 1) / 2) * h, mag, height=h,
                    color="C0" if lab == "data" else "C3", label=f"{lab} ({out[lab]['file'].rsplit('.', 1)[0]})")
        ax.set_xscale("log")
        ax.set_yticks(y, ["explosion (+)", "viscous (−)", "drag (−)", "surface tension (−)", "gravity (−)"])
        ax.invert_yaxis()
        ax.set_xlabel("|impulse| over [0, t_exit] (mN·s)")
        ax.legend(fontsize=6, loc="center right", bbox_to_anchor=(1.0, 0.28))
        figs.panel_label(ax, "A")
        ax = axes[1]
        for lab in labels:
            c = out[lab]
            s = np.linspace(0, c["te"], 300)
            for kind, ls in (("impulse", "-"), ("linear", "--"), ("constant", ":"), ("trajectory", "-.")):
                if kind not in c["profiles"]:
                    continue
                pw = c["budgets"][kind].water_momentum * 1e3
                ax.plot(s * 1e3, c["profiles"][kind](s), ls=ls, color="C0" if lab == "data" else "C3", lw=1.0,
                        label=f"{lab}, {kind}: {pw:.2f}")
        ax.set_xlabel("time after ignition (ms)")
        ax.set_ylabel("robot speed u (m/s)")
        ax.legend(fontsize=5.5, loc="upper right", title="u(t) profile: p_w (mN·s)", title_fontsize=5.5)
        ax.set_ylim(0, 1.1 * max(abs(c["ve"]) for c in out.values()))
        ax.set_xlim(0, 1.6 * max(c["te"] for c in out.values()) * 1e3)
        figs.panel_label(ax, "B")
        return fig

    res.add_figure("impulse_budget", fig_budget)
    return res
