"""Text S7.1 / Fig. S12 A: passive upright stability in unpowered free fall (experiment ``freefall``)."""
from __future__ import annotations

import numpy as np
import pandas as pd

from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..physics.stability import freefall as ff
from . import resolution as rz
from ..plots import text_s7_freefall as _figures  # noqa: F401  (registers the figures)

#: the pitch columns of the traces and of the eq. 57 tables (rad in the tables), written in degrees
TRACE_UNITS = {"theta_linear_deg": "deg", "theta_nonlinear_deg": "deg"}
EQ57_UNITS = {"theta_closed_form_deg": "deg", "theta_numeric_deg": "deg"}
#: the values of the eq. 57 section (:func:`_eq57_section`)
EQ57_VALUES = ("eq57_peak_pitch", "eq57_a", "eq57_b", "eq57_horizon", "eq57_max_error", "eq57_closed_form_matches")


@analysis("freefall", params=ff.FreefallParams)
def freefall(ctx) -> Result:
    """Eq. 52 and its linearisation eq. 54 from a perturbed start, the Lyapunov function of eq. 55,
    and the closed form of the time-varying eq. 57 against numerics, with the errors of eq. 58."""
    p: ff.FreefallParams = ctx.params
    # eq. 57's closed form is most of the cost: a nudged rerun of the dependency pass that asks for none of its
    # values leaves it out (engine/run/runner.Context.wants)
    sol = ff.solve(p, eq57=ctx.wants(*EQ57_VALUES))
    tr, e57, e58 = sol.traces, sol.eq57, sol.eq58
    res = Result()
    res.add_table("freefall_traces", pd.DataFrame({
        "t_s": tr.t, "theta_linear_deg": tr.theta_linear,
        "theta_nonlinear_deg": tr.theta_nonlinear, "lyapunov_j": tr.lyapunov,
        "lyapunov_rate_numeric_w": tr.lyapunov_rate_numeric, "lyapunov_rate_eq56_w": tr.lyapunov_rate_eq56,
        "energy_nonlinear_j": tr.energy, "energy_rate_w": tr.energy_rate}), units=TRACE_UNITS)
    res.add_value("alpha1", sol.alpha1, "N*m", description="α1 = c1 ż² r")
    res.add_value("alpha2", sol.alpha2, "J*s", description="α2 = c2 |θ̇0|")
    res.add_value("natural_frequency", sol.natural_frequency, "Hz")
    res.add_value("decay_rate", sol.decay_rate, "1/s", description="-max Re s of I s² + α2 s + α1 = 0")
    # numerical resolution: DOP853 at rtol/10 with twice the samples (skipped in the engine's nudged reruns).
    # The yes/no checks below do not name the values they read (derived_from): naming them would make the
    # dependency pass nudge the seven assumptions one by one (seven more runs of the eq. 57 closed form)
    r = None
    if not ctx.nudged:
        with ctx.timed("resolution_s"):
            r = ff.resolve(p, sol)
    how = (f"resolution: |coarse - fine|, fine = DOP853 at rtol/{ff.RESOLUTION_FACTOR} with twice the samples "
           "(the finite-difference dV/dt step-doubled too)")

    def reso(name):
        return None if r is None else getattr(r, name)

    res.add_value("decay_rate_fitted", sol.decay_rate_fitted, "1/s", resolution=reso("decay_rate_fitted"),
                  description="from the slope of ln V of the numerical solution; " + how)
    res.add_value("linear_max_error", sol.linear_max_error, "rad", resolution=reso("linear_max_error"))
    checks = {}
    for key, what, rise in (("lyapunov", "V of eq. 55 along eq. 54", sol.lyapunov_largest_rise),
                            ("energy", "E along eq. 52", sol.energy_largest_rise)):
        y = getattr(tr, key)
        steps = r.steps(key) if r is not None else np.full(len(y) - 1, ff.DRIFT * y.max())
        kinds = rz.classify(np.diff(y), steps)
        checks[key] = "rises" not in kinds
        res.add_value(f"{key}_largest_rise", rise, "1", resolution=None if r is None else float(steps.max() / y.max()),
                      description=f"largest step-to-step rise of {what} / its maximum")
        n = {k: kinds.count(k) for k in ("falls", "rises", "flat")}
        res.explain("lyapunov_nonincreasing" if key == "lyapunov" else "energy_nonincreasing",
                    f"Of {len(kinds)} steps of {what}, {n['falls']} fall, {n['flat']} are flat (within the numerical "
                    f"resolution, at most {steps.max() / y.max():.2g} of its maximum) and {n['rises']} rise beyond "
                    f"it; largest rise {rise:.2g} of the maximum.")
    res.add_value("lyapunov_nonincreasing", float(checks["lyapunov"]), "1",
                  description="no step of V rises beyond the numerical resolution")
    r56 = reso("eq56_relative_error")
    res.add_value("eq56_relative_error", sol.eq56_relative_error, "1", resolution=r56)
    side56 = rz.margin(sol.eq56_relative_error, ff.EQ56_TOLERANCE, 0.0 if r56 is None else r56)
    res.add_value("eq56_holds", float(side56 == "below"), "1",
                  description=f"dV/dt matches eq. 56 to below {ff.EQ56_TOLERANCE:g} (relative) beyond resolution")
    if r56 is not None:
        res.explain("eq56_holds", ("Flat: within resolution of the bound. " if side56 == "flat" else "")
                    + f"Relative error {sol.eq56_relative_error:.3g} ± {r56:.2g} against {ff.EQ56_TOLERANCE:g}.")
    zeros = sol.pitch_rate_zeros
    res.add_value("pitch_rate_zeros", float(zeros), "1",
                  description="how often θ̇ passes through zero along eq. 54, where V̇ = -α2 θ̇² is zero")
    res.add_value("lyapunov_rate_strictly_negative", float(zeros == 0 and sol.alpha2 > 0), "1", derived_from=(),
                  description="V̇ < 0 at every instant: false wherever θ̇ = 0, which eq. 56 makes V̇ = 0")
    res.add_value("energy_nonincreasing", float(checks["energy"]), "1",
                  description="no step of E rises beyond the numerical resolution")
    res.add_value("stable_in_window", float(sol.stable_in_window), "1")
    res.add_value("attenuation_in_window", sol.attenuation_in_window, "1", resolution=reso("attenuation_in_window"),
                  description="amplitude left after the window, √(V_end/V_0)")

    # --- eq. 57: ż = -g t
    if e57 is not None:
        _eq57_section(res, p, e57, reso)
    _eq58_section(res, e58)
    _notes(res, p, sol, checks)
    return res


def _eq57_section(res: Result, p: ff.FreefallParams, e57, reso) -> None:
    """Eq. 57's closed form against numerics: its tables, values (:data:`EQ57_VALUES`) and the text."""
    res.add_table("eq57", pd.DataFrame({"t_s": e57.t, "theta_closed_form_deg": e57.closed,
                                        "theta_numeric_deg": e57.numeric,
                                        "difference_rad": e57.closed - e57.numeric}), units=EQ57_UNITS)
    res.add_table("eq57_early", pd.DataFrame({"t_s": e57.t_early, "theta_closed_form_deg": e57.closed_early,
                                              "theta_numeric_deg": e57.numeric_early}), units=EQ57_UNITS)
    res.add_value("eq57_peak_pitch", e57.peak_pitch, "rad", description="largest |θ| of eq. 57 (small-angle validity)")
    res.add_value("eq57_a", e57.a, "1/s")
    res.add_value("eq57_b", e57.b, "1/s^4")
    res.add_value("eq57_horizon", e57.horizon, "s")
    r57 = reso("eq57_max_error")
    limit57 = ff.eq57_match_limit(p)
    res.add_value("eq57_max_error", e57.max_error, "rad", resolution=r57,
                  description=f"max |closed form - DOP853 (rtol {ff.RTOL_EQ57:g})|; resolution: its difference from "
                              f"a rerun at rtol {ff.RTOL_EQ57 / ff.RESOLUTION_FACTOR:g}")
    side57 = rz.margin(e57.max_error, limit57, 0.0 if r57 is None else r57)
    res.add_value("eq57_closed_form_matches", float(side57 == "below"), "1",
                  description="closed form and numerics agree below the limit, beyond resolution")
    if r57 is not None:
        res.explain("eq57_closed_form_matches", ("Flat: within resolution of the limit. " if side57 == "flat" else "")
                    + f"Max difference {e57.max_error:.2g} ± {r57:.2g} rad against a limit of {limit57:.2g} rad.")
    k1, k2 = e57.kummer
    res.add_text("eq57_closed_form", (
        "Eq. 57, θ'' + a θ' + b t² θ = 0, solved in closed form (derivation in docs/stability.md):\n"
        "  θ(t) = e^{-a t/2 - i √b t²/2} [C1 M(1/4 - i a²/(16√b), 1/2, i √b t²)\n"
        "                                + C2 t M(3/4 - i a²/(16√b), 3/2, i √b t²)]\n"
        "  both bracketed terms times the exponential are real; C1 = θ(0), C2 = θ'(0) + a θ(0)/2.\n"
        f"Here a = {e57.a:.6g} 1/s, b = {e57.b:.6g} 1/s^4: first parameters {k1.real:g}{k1.imag:+.6g}i and "
        f"{k2.real:g}{k2.imag:+.6g}i.\n"
        f"Checked against DOP853 (rtol 1e-12) over {e57.horizon:.4g} s: max |difference| = {e57.max_error:.3g} rad.\n"))



def _eq58_section(res: Result, e58) -> None:
    """Eq. 58's printed elements, one at a time."""
    res.add_table("eq58_errata", pd.DataFrame([
        {"element": e.key, "basis_solution": e.basis_solution, "printed": e.printed, "derived": e.derived,
         "residual_printed": float(f"{e.residual_printed:.3g}"), "residual_derived": float(f"{e.residual_derived:.3g}")}
        for e in e58.elements]))
    for e in e58.elements:
        res.add_value(f"eq58_{e.key}_solves", float(e.solves), "1", derived_from=(),  # a check of the printed form
                      description=f"eq. 58 with the printed {e.key} solves eq. 57")
    res.add_value("eq58_as_printed_solves", float(e58.as_printed_solves), "1", derived_from=())
    res.add_value("eq58_derived_solves", float(e58.derived_solves), "1", derived_from=())


def _notes(res: Result, p: ff.FreefallParams, sol, checks: dict) -> None:
    e57 = sol.eq57
    roots, v_up = sol.roots, sol.lyapunov_largest_rise
    res.notes.append(
        f"Linear eq. 54: α1 = {sol.alpha1:.3g} N·m, α2 = {sol.alpha2:.3g} N·m·s, natural frequency "
        f"{sol.natural_frequency:.2f} Hz, decay rate {sol.decay_rate:.4g} 1/s (characteristic roots "
        f"{roots[0]:.4g}, {roots[1]:.4g}); the numerical solution decays at {sol.decay_rate_fitted:.4g} 1/s. "
        "V of eq. 55 "
        + ("never increases" if checks["lyapunov"] else f"rises by up to {v_up:.1e} of its maximum")
        + f" and its numerical derivative matches eq. 56 to {sol.eq56_relative_error:.1e} (relative).")
    res.notes.append(
        f"Over the {p.duration:g} s window the perturbation keeps {100 * sol.attenuation_in_window:.1f} % of its "
        "amplitude: the quadratic rotational drag of eq. 52 damps only weakly, and α2 = c2|θ̇0| vanishes for a start "
        "at rest (θ̇0 = 0), where eq. 54 is undamped and only the nonlinear drag remains.")
    if e57 is None:  # a nudged rerun that left eq. 57 out: its notes are not compared
        return
    res.notes.append(
        f"Eq. 57 closed form agrees with numerical integration to {e57.max_error:.1e} rad over {e57.horizon:.3g} s "
        + (f"({p.eq57_decay_times:g} decay times 2/a). " if e57.horizon * e57.a >= 2 * p.eq57_decay_times * (1 - 1e-12)
           or e57.horizon <= p.duration else f"(cut at {p.eq57_max_cycles:g} cycles of its chirp, short of "
                                           f"{p.eq57_decay_times:g} decay times 2/a). ")
        + "Eq. 58 as printed does not solve eq. 57; each printed element "
        "was swapped into the derived solution alone, and each one breaks it (tables/eq58_errata.csv).")
    res.notes.append(
        f"With ż = -g t there is no restoring torque at release (b t² = 0), so a tumble rate of "
        f"{fmt_q(abs(p.initial_pitch_rate), 'deg/s', bare=True)}°/s carries eq. 57 to "
        f"{fmt_q(e57.peak_pitch, 'deg', '.0f')} before "
        "the drag builds up; beyond about 30° the linear model is only a mathematical check.")
