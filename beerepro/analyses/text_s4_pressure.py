"""Text S4 / Fig. S7 A/B: events of the detonation pressure trace, peak, positive pulse and impulse."""
from __future__ import annotations

import numpy as np
import pandas as pd

from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.quantities import fmt_q, in_unit
from beerepro.engine.store.result import Result
from ..physics.takeoff import pressure as pp
from ..physics.takeoff.signals import DataError
from ..plots import text_s4_pressure as _figures  # noqa: F401  (registers the figure)

TRACE = ("t_s", "pressure_pa")
#: plausible ranges of a chamber's pressure trace: a recording of hours at most, gauge pressure within 1000 bar
TRACE_RANGES = {"t_s": (-1e4, 1e4, "s"), "pressure_pa": (-1e8, 1e8, "Pa")}
SIGNAL_COLUMN = {"time": "t_s", "pressure": "pressure_pa"}
EVENT_LABELS = {"ignition": 1, "rise": 2, "peak": 3, "fall": 4}
STDERR_DOC = "standard error from the noise level (redrawn noise) and the sampling (docs/takeoff.md)"
PLOTTED_MS = 4.0  # the figure shows the first 4 ms after ignition; the trace table keeps them


def calibrated_basis(ctx, name: str) -> str:
    """The shipped traces are calibrated to the paper (basis ``calibrated``); a user's keep theirs."""
    b = ctx.basis(name)
    return "calibrated" if b == "synthetic" else b


def use_optional(ctx, name: str) -> bool:
    """Whether optional input ``name`` takes part: in a user's ``fit`` only when the user gave it
    (the spec's shipped file would otherwise be mixed with the user's data)."""
    if name not in ctx.data:
        return False
    return not ctx.user_fit or ctx.basis(name) == "user-data"


def trace_error(ctx, name: str, exc: DataError):
    """A physics data error about trace ``name``, located at its file and column."""
    return ctx.data_error(name, str(exc), key=SIGNAL_COLUMN.get(exc.signal, "t_s"))


@analysis("pressure", params=pp.PressureParams, inputs={
    "data": Input(TRACE, ranges=TRACE_RANGES),
    "reference": Input(TRACE, ranges=TRACE_RANGES, optional=True, doc="a second trace to compare with (the paper: sealed chamber as reference)")})
def pressure(ctx) -> Result:
    """Ignition, start of rise, peak and first fall below zero; peak pressure, positive-pulse width and
    positive impulse of a trace, and, with a reference trace, how much lower the peak and wider the pulse are."""
    p: pp.PressureParams = ctx.params
    res = Result()
    traces = [("data", p.exit_time)]
    if use_optional(ctx, "reference"):
        traces.insert(0, ("reference", p.reference_exit_time))
    out: dict[str, pp.TraceResult] = {}
    ev_rows, pulse_rows, trace_rows = [], [], []
    rng = ctx.rng()  # the noise redraws behind the standard errors (seeded: same inputs, same bytes)
    for name, t_exit in traces:
        df = ctx.data[name]
        try:
            tr = out[name] = pp.solve(p, df["t_s"].to_numpy(), df["pressure_pa"].to_numpy(), t_exit, rng)
        except DataError as exc:
            raise trace_error(ctx, name, exc) from None
        ev, before, neg, se = tr.events, tr.impulse_before_exit, tr.negative_before_exit, tr.uncertainty
        basis = calibrated_basis(ctx, name)
        for e, te, pe in ev.table():
            ev_rows.append({"trace": name, "event": e, "label": EVENT_LABELS[e], "t_s": te,
                            "pressure_pa": tr.event_pressure(e, te, pe)})
        pulse_rows.append({"trace": name, "file": ctx.input_path(name).name, "baseline_pa": ev.baseline,
                           "noise_pa": ev.noise, "peak_pressure_pa": ev.peak, "positive_pulse_width_s": ev.width,
                           "positive_impulse_pa_s": ev.impulse, "exit_time_s": t_exit if t_exit > 0 else float("nan"),
                           "impulse_before_exit_pa_s": before, "negative_before_exit": neg,
                           "peak_pressure_stderr_pa": se.peak, "positive_pulse_width_stderr_s": se.width,
                           "positive_impulse_stderr_pa_s": se.impulse})
        keep = np.flatnonzero(in_unit(tr.t - ev.t_ignition, "ms") <= PLOTTED_MS)
        keep = np.arange(min(tr.t.size, (keep[-1] + 2) if keep.size else 1))
        trace_rows.append(pd.DataFrame({"trace": name, "t_s": tr.t[keep], "pressure_pa": tr.pressure[keep]}))
        pre = "" if name == "data" else "reference_"
        res.add_value(f"{pre}peak_pressure", ev.peak, "Pa", basis=basis)
        res.add_value(f"{pre}positive_pulse_width", ev.width, "s", basis=basis)
        res.add_value(f"{pre}positive_impulse", ev.impulse, "Pa*s", basis=basis)
        for k, v, u in (("peak_pressure", se.peak, "Pa"), ("positive_pulse_width", se.width, "s"),
                        ("positive_impulse", se.impulse, "Pa*s")):
            res.add_value(f"{pre}{k}_stderr", v, u, basis=basis, description=STDERR_DOC)
        res.add_value(f"{pre}peak_time", ev.t_peak - ev.t_ignition, "s", basis=basis)
        res.add_value(f"{pre}rise_delay", ev.t_rise - ev.t_ignition, "s", basis=basis)
        res.add_value(f"{pre}impulse_before_exit", before, "Pa*s", basis=basis)
        res.add_value(f"{pre}negative_before_exit", float(neg) if neg is not None else float("nan"), "1", basis=basis)
        for n in ev.notes:
            res.notes.append(f"{name}: {n}.")
        res.notes.append(
            f"{name} ({ctx.input_path(name).name}): baseline {ev.baseline:.4g} Pa (σ {ev.noise:.3g} Pa, {ev.n_baseline} "
            f"samples); rise {fmt_q(ev.t_rise - ev.t_ignition, 'ms', '.3f')}, peak {fmt_q(ev.peak, 'kPa', '.4g')} at "
            f"{fmt_q(ev.t_peak - ev.t_ignition, 'ms', '.3f')}, below zero at "
            f"{fmt_q(ev.t_fall - ev.t_ignition, 'ms', '.3f')}; positive pulse {fmt_q(ev.width, 'ms', '.4g', bare=True)} ± "
            f"{fmt_q(se.width, 'ms', '.2g')}, impulse {ev.impulse:.4g} ± "
            f"{se.impulse:.2g} Pa·s, peak ± {fmt_q(se.peak, 'kPa', '.2g')} (standard errors from the noise and the sampling)"
            + (f"; impulse from ignition to exit ({fmt_q(t_exit, 'ms')}) {before:.4g} Pa·s, pressure "
               f"{'falls below zero before' if neg else 'stays positive until'} exit" if t_exit > 0 else "") + ".")
    res.add_table("pressure_events", pd.DataFrame(ev_rows))
    res.add_table("pressure_pulse", pd.DataFrame(pulse_rows))
    res.add_table("pressure_trace", pd.concat(trace_rows, ignore_index=True))
    cb = calibrated_basis(ctx, "data")
    if "reference" in out:
        red = pp.peak_reduction_factor(out["reference"], out["data"])
        wid = pp.pulse_width_increase(out["reference"], out["data"])
        d, r = out["data"], out["reference"]
        rel_pk = np.hypot(d.uncertainty.peak / d.events.peak, r.uncertainty.peak / r.events.peak)
        rel_w = np.hypot(d.uncertainty.width / d.events.width, r.uncertainty.width / r.events.width)
        red_se, wid_se = red * rel_pk, (1.0 + wid) * rel_w
        res.notes.append(f"Against the reference: peak {red:.3g} ± {red_se:.2g} times lower, positive pulse "
                         f"{100 * wid:+.1f} ± {100 * wid_se:.1f} % wider.")
    else:
        red = wid = red_se = wid_se = float("nan")
        for k, u in (("peak_pressure", "Pa"), ("positive_pulse_width", "s"), ("positive_impulse", "Pa*s"),
                     ("peak_pressure_stderr", "Pa"), ("positive_pulse_width_stderr", "s"),
                     ("positive_impulse_stderr", "Pa*s"),
                     ("peak_time", "s"), ("rise_delay", "s"), ("impulse_before_exit", "Pa*s"),
                     ("negative_before_exit", "1")):
            res.add_value(f"reference_{k}", float("nan"), u, basis=cb, description="no reference trace")
        res.notes.append("No reference trace: the comparisons (peak ratio, width change) are not computed.")
        for name in ("peak_reduction_factor", "pulse_width_increase", "reference_negative_before_exit"):
            res.explain(name, "Not computed: no reference trace was given.")
    res.add_value("peak_reduction_factor", red, "1", basis=cb, description="reference peak / data peak")
    res.add_value("pulse_width_increase", wid, "1", basis=cb, description="data width / reference width - 1")
    res.add_value("peak_reduction_factor_stderr", red_se, "1", basis=cb, description=STDERR_DOC)
    res.add_value("pulse_width_increase_stderr", wid_se, "1", basis=cb, description=STDERR_DOC)
    if any(ctx.basis(n) == "synthetic" for n, _ in traces):
        res.notes.append("The shipped traces are SYNTHETIC, calibrated to the paper's peak ratio, width ratio and the "
                         "impulses of eq. 2 (beerepro.synthetic.pressure): agreement with those numbers is a round trip.")
    return res
