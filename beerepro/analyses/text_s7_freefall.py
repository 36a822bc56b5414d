"""Text S7.1 / Fig. S12 A: passive upright stability in unpowered free fall (eqs. 52–58)."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.registry import Int, Q, analysis
from ..engine.result import Result
from ..physics import stability as st

#: the printed elements of eq. 58 tested one at a time: (key, basis solution, printed, derived)
ERRATA = (
    ("exponent", "y1", "e^{-0.5 t (a + i sqrt(b t))}", "e^{-a t/2 - i sqrt(b) t^2/2}"),
    ("argument", "y1", "1F1(..., i sqrt(b t))", "1F1(..., i sqrt(b) t^2)"),
    ("sign", "y2", "1F1(3/4 + i a^2/(16 sqrt b), ...)", "1F1(3/4 - i a^2/(16 sqrt b), ...)"),
    ("second", "y2", "1F1(..., 3/4, ...)", "1F1(..., 3/2, ...)"),
    ("factor", "y2", "C2 1F1(...)", "C2 t 1F1(...)"),
)


@analysis("freefall", params={
    "inertia": Q("kg*m^2", "I, body pitch moment of inertia", positive=True),
    "drag_coefficient": Q("kg/m", "c1, lateral drag coefficient of eq. 52", positive=True),
    "moment_arm": Q("mm", "r, centre of mass to centre of pressure", positive=True),
    "rotational_damping": Q("kg*m^2", "c2, rotational drag coefficient of eq. 52", min=0),
    "descent_speed": Q("m/s", "ż, constant descent speed (terminal velocity) of eq. 54", positive=True),
    "gravity": Q("m/s^2", "g of ż = -g t (eq. 57)", positive=True),
    "initial_pitch": Q("deg", "θ0, pitch perturbation", min=-math.pi / 2, max=math.pi / 2),
    "initial_pitch_rate": Q("deg/s", "θ̇0, pitch-rate perturbation"),
    "duration": Q("s", "length of the constant-speed simulations", positive=True),
    "eq57_decay_times": Q("1", "length of the eq. 57 check in decay times 2/a", positive=True, max=50),
    "n_points": Int("samples per trace", min=20, max=20000),
})
def freefall(ctx) -> Result:
    """Eq. 52 and its linearisation eq. 54 from a perturbed start, the Lyapunov function of eq. 55,
    and the closed form of the time-varying eq. 57 against numerics, with the errors of eq. 58."""
    p = ctx.p
    res = Result()
    I, c1, r, c2 = p["inertia"], p["drag_coefficient"], p["moment_arm"], p["rotational_damping"]
    th0, w0 = p["initial_pitch"], p["initial_pitch_rate"]
    alpha1, alpha2 = st.linear_coefficients(c1, p["descent_speed"], r, c2, w0)
    t = np.linspace(0.0, p["duration"], p["n_points"])
    lin_th, lin_w = st.integrate_freefall(t, I, alpha1, c2, alpha2, th0, w0, nonlinear=False)
    nl_th, nl_w = st.integrate_freefall(t, I, alpha1, c2, alpha2, th0, w0, nonlinear=True)
    exact_th, _ = st.linear_solution(t, I, alpha1, alpha2, th0, w0)
    V = st.lyapunov_linear(lin_th, lin_w, I, alpha1)
    Vdot56 = st.lyapunov_rate_linear(lin_w, alpha2)
    Vdot_num = _derivative(V, t[1] - t[0])
    E = st.energy_nonlinear(nl_th, nl_w, I, alpha1)
    Edot = st.energy_rate_nonlinear(nl_w, c2)
    res.add_table("freefall_traces", pd.DataFrame({
        "t_s": t, "theta_linear_deg": np.degrees(lin_th), "theta_nonlinear_deg": np.degrees(nl_th),
        "lyapunov_j": V, "lyapunov_rate_numeric_w": Vdot_num, "lyapunov_rate_eq56_w": Vdot56,
        "energy_nonlinear_j": E, "energy_rate_w": Edot}))
    roots = st.characteristic_roots(I, alpha1, alpha2)
    rate = st.linear_decay_rate(I, alpha1, alpha2)
    # decay rate seen in the numerical solution: V ∝ e^{-2 λ t} on average for light damping
    fitted = -0.5 * np.polyfit(t[V > 0], np.log(V[V > 0]), 1)[0] if alpha2 > 0 else 0.0
    scale = max(np.abs(Vdot56).max(), 1e-300)
    interior = slice(3, -3)
    vdot_err = float(np.abs(Vdot_num - Vdot56)[interior].max() / scale) if alpha2 > 0 else float(
        np.abs(Vdot_num[interior]).max() / max(V.max() / p["duration"], 1e-300))
    res.add_value("alpha1", alpha1, "N*m", description="α1 = c1 ż² r")
    res.add_value("alpha2", alpha2, "J*s", description="α2 = c2 |θ̇0|")
    res.add_value("natural_frequency", math.sqrt(alpha1 / I) / (2 * math.pi), "Hz")
    res.add_value("decay_rate", rate, "1/s", description="-max Re s of I s² + α2 s + α1 = 0")
    res.add_value("decay_rate_fitted", fitted, "1/s", description="from the slope of ln V of the numerical solution")
    res.add_value("linear_max_error", float(np.abs(lin_th - exact_th).max()), "rad")
    # "never increases" up to the integrator's own drift (rtol 1e-11 on θ, θ̇)
    v_up = float(max(np.diff(V).max(), 0.0) / V.max())
    res.add_value("lyapunov_nonincreasing", float(v_up <= 1e-9), "1")
    res.add_value("lyapunov_largest_rise", v_up, "1", description="largest step-to-step rise of V / max V")
    res.add_value("eq56_holds", float(vdot_err < 1e-4), "1")
    res.add_value("eq56_relative_error", vdot_err, "1")
    res.add_value("energy_nonincreasing", float(max(np.diff(E).max(), 0.0) / E.max() <= 1e-9), "1")
    res.add_value("stable_in_window", float(abs(nl_th[-1]) <= abs(th0) + 1e-15 and V[-1] <= V[0]), "1")
    res.add_value("attenuation_in_window", float(math.sqrt(V[-1] / V[0])) if V[0] > 0 else 1.0, "1",
                  description="amplitude left after the window, √(V_end/V_0)")

    # --- eq. 57: ż = -g t
    a = alpha2 / I
    b = c1 * p["gravity"] ** 2 * r / I
    horizon = p["eq57_decay_times"] * 2.0 / a if a > 0 else p["duration"]
    horizon = max(horizon, p["duration"])
    tt = np.linspace(0.0, horizon, p["n_points"])
    closed = st.eq57_closed_form(tt, a, b, th0, w0)
    numeric = st.eq57_numeric(tt, a, b, th0, w0)
    err57 = float(np.abs(closed - numeric).max())
    res.add_table("eq57", pd.DataFrame({"t_s": tt, "theta_closed_form_deg": np.degrees(closed),
                                        "theta_numeric_deg": np.degrees(numeric),
                                        "difference_rad": closed - numeric}))
    early = np.linspace(0.0, min(horizon, p["duration"]), p["n_points"])
    res.add_table("eq57_early", pd.DataFrame({"t_s": early, "theta_closed_form_deg": np.degrees(
        st.eq57_closed_form(early, a, b, th0, w0)), "theta_numeric_deg": np.degrees(st.eq57_numeric(early, a, b, th0, w0))}))
    res.add_value("eq57_peak_pitch", float(np.abs(closed).max()), "rad",
                  description="largest |θ| of eq. 57 (small-angle validity)")
    res.add_value("eq57_a", a, "1/s")
    res.add_value("eq57_b", b, "1/s^4")
    res.add_value("eq57_horizon", horizon, "s")
    res.add_value("eq57_max_error", err57, "rad")
    res.add_value("eq57_closed_form_matches", float(err57 < 1e-8 * max(abs(th0), 1e-3)), "1")
    k1, k2 = st.eq57_kummer_parameters(a, b)
    res.add_text("eq57_closed_form", (
        "Eq. 57, θ'' + a θ' + b t² θ = 0, solved in closed form (derivation in docs/stability.md):\n"
        "  θ(t) = e^{-a t/2 - i √b t²/2} [C1 M(1/4 - i a²/(16√b), 1/2, i √b t²)\n"
        "                                + C2 t M(3/4 - i a²/(16√b), 3/2, i √b t²)]\n"
        "  both bracketed terms times the exponential are real; C1 = θ(0), C2 = θ'(0) + a θ(0)/2.\n"
        f"Here a = {a:.6g} 1/s, b = {b:.6g} 1/s^4: first parameters {k1.real:g}{k1.imag:+.6g}i and "
        f"{k2.real:g}{k2.imag:+.6g}i.\n"
        f"Checked against DOP853 (rtol 1e-12) over {horizon:.4g} s: max |difference| = {err57:.3g} rad.\n"))

    # --- eq. 58's printed elements, one at a time
    ta, tb = 1.0, 4.0  # a scale-free test problem for the residuals (any a, b > 0 shows the same)
    grid = np.linspace(0.3, 3.0, 7)
    rows = []
    base_y1 = st.eq57_residual(st.eq58_variant(ta, tb, "y1"), ta, tb, grid)
    base_y2 = st.eq57_residual(st.eq58_variant(ta, tb, "y2"), ta, tb, grid)
    for key, which, printed, derived in ERRATA:
        resid = st.eq57_residual(st.eq58_variant(ta, tb, which, fix=frozenset({key})), ta, tb, grid)
        rows.append({"element": key, "basis_solution": which, "printed": printed, "derived": derived,
                     "residual_printed": float(f"{resid:.3g}"),
                     "residual_derived": float(f"{(base_y1 if which == 'y1' else base_y2):.3g}")})
        res.add_value(f"eq58_{key}_solves", float(resid < 1e-6), "1",
                      description=f"eq. 58 with the printed {key} solves eq. 57")
    res.add_table("eq58_errata", pd.DataFrame(rows))
    allp = st.eq57_residual(st.eq58_variant(ta, tb, "y2", fix=frozenset(k for k, *_ in ERRATA)), ta, tb, grid)
    res.add_value("eq58_as_printed_solves", float(allp < 1e-6), "1")
    res.add_value("eq58_derived_solves", float(max(base_y1, base_y2) < 1e-6), "1")

    res.notes.append(
        f"Linear eq. 54: α1 = {alpha1:.3g} N·m, α2 = {alpha2:.3g} N·m·s, natural frequency "
        f"{math.sqrt(alpha1 / I) / (2 * math.pi):.2f} Hz, decay rate {rate:.4g} 1/s (characteristic roots "
        f"{roots[0]:.4g}, {roots[1]:.4g}); the numerical solution decays at {fitted:.4g} 1/s. V of eq. 55 "
        + ("never increases" if v_up <= 1e-9 else f"rises by up to {v_up:.1e} of its maximum")
        + f" and its numerical derivative matches eq. 56 to {vdot_err:.1e} (relative).")
    res.notes.append(
        f"Over the {p['duration']:g} s window the perturbation keeps {100 * math.sqrt(V[-1] / V[0]):.1f} % of its "
        "amplitude: the quadratic rotational drag of eq. 52 damps only weakly, and α2 = c2|θ̇0| vanishes for a start "
        "at rest (θ̇0 = 0), where eq. 54 is undamped and only the nonlinear drag remains.")
    res.notes.append(
        f"Eq. 57 closed form agrees with numerical integration to {err57:.1e} rad over {horizon:.3g} s "
        f"({p['eq57_decay_times']:g} decay times 2/a). Eq. 58 as printed does not solve eq. 57; each printed element "
        "was swapped into the derived solution alone, and each one breaks it (tables/eq58_errata.csv).")
    res.notes.append(
        f"With ż = -g t there is no restoring torque at release (b t² = 0), so a tumble rate of "
        f"{math.degrees(abs(w0)):g}°/s carries eq. 57 to {math.degrees(float(np.abs(closed).max())):.0f}° before "
        "the drag builds up; beyond about 30° the linear model is only a mathematical check.")

    res.add_figure("freefall_lyapunov", _fig_freefall)
    res.add_figure("eq57_closed_form", _fig_eq57)
    return res


def _derivative(y: np.ndarray, h: float) -> np.ndarray:
    """dy/dt on a uniform grid: five-point central differences (fourth order), second order at the ends."""
    d = np.gradient(y, h, edge_order=2)
    d[2:-2] = (y[:-4] - 8 * y[1:-3] + 8 * y[3:-1] - y[4:]) / (12 * h)
    return d


def _fig_freefall(result: Result):
    t = result.tables["freefall_traces"]
    fig, axes = figs.new(1, 2, width=figs.DOUBLE, height=2.3)
    ax = axes[0]
    ax.plot(t["t_s"], t["theta_linear_deg"], color="C0", label="linear, eq. 54")
    ax.plot(t["t_s"], t["theta_nonlinear_deg"], color="C1", ls="--", label="nonlinear, eq. 52")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("pitch θ (deg)")
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.35 * (hi - lo))
    ax.legend(loc="upper center", ncol=2)
    figs.panel_label(ax, "A")
    ax = axes[1]
    ax.plot(t["t_s"], t["lyapunov_j"] * 1e9, color="C0", label="V, eq. 55 (linear)")
    ax.plot(t["t_s"], t["energy_nonlinear_j"] * 1e9, color="C1", ls="--", label="E with 1 − cos θ (eq. 52)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("V (nJ)")
    ax.set_ylim(bottom=0)
    ax.legend(loc="lower left")
    figs.panel_label(ax, "B")
    return fig


def _fig_eq57(result: Result):
    t = result.tables["eq57"]
    e = result.tables["eq57_early"]
    fig, axes = figs.new(2, 1, width=figs.SINGLE, height=3.4)
    axes[0].plot(e["t_s"], e["theta_numeric_deg"], color="0.6", lw=2.0, label="numerical")
    axes[0].plot(e["t_s"], e["theta_closed_form_deg"], color="C3", lw=0.7, label="closed form (1F1)")
    axes[0].set_ylabel("θ (deg)")
    axes[0].set_xlabel("time (s)")
    lo, hi = axes[0].get_ylim()
    axes[0].set_ylim(lo, hi + 0.3 * (hi - lo))
    axes[0].legend(loc="upper right", ncol=2)
    axes[0].set_title("eq. 57 with ż = −g t")
    figs.panel_label(axes[0], "A")
    figs.panel_label(axes[1], "B")
    axes[1].semilogy(t["t_s"], np.abs(t["difference_rad"]) + 1e-18, color="k", lw=0.7)
    axes[1].set_ylabel("|closed − numerical| (rad)")
    axes[1].set_xlabel("time (s)")
    return fig
