"""Text S4 / Fig. S7 A/B: events of the detonation pressure trace, peak, positive pulse and impulse."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.registry import Input, Q, analysis
from ..engine.result import Result
from ..physics import takeoff as tk

TRACE = ("t_s", "pressure_pa")
EVENT_LABELS = {"ignition": 1, "rise": 2, "peak": 3, "fall": 4}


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


def smooth_samples(t: np.ndarray, window: float) -> int:
    if window <= 0 or t.size < 2:
        return 1
    return max(1, int(round(window / float(np.median(np.diff(t))))))


def analyse_trace(ctx, name: str, exit_time: float):
    """Detect the events of input ``name``; return (events, t, corrected pressure, smoothed) or raise a user error."""
    p = ctx.p
    df = ctx.data[name]
    t = df["t_s"].to_numpy()
    pr = df["pressure_pa"].to_numpy()
    try:
        tk.check_time(t, "t_s")
        ev = tk.detect_pressure_events(t, pr, ignition_time=p["ignition_time"], rise_fraction=p["rise_fraction"],
                                       noise_factor=p["noise_factor"], smooth_samples=smooth_samples(t, p["smooth_window"]))
    except ValueError as exc:
        raise ctx.data_error(name, str(exc), key="pressure_pa" if "pulse" in str(exc) else "t_s") from None
    if exit_time > 0 and not (p["ignition_time"] + exit_time <= t[-1]):
        raise ctx.data_error(name, f"exit time {exit_time * 1e3:.4g} ms after ignition is outside the trace "
                                   f"(it ends {(t[-1] - p['ignition_time']) * 1e3:.4g} ms after ignition)", key="t_s")
    q = pr - ev.baseline
    return ev, t, q, tk.moving_average(q, smooth_samples(t, p["smooth_window"]))


@analysis("pressure", params={
    "ignition_time": Q("ms", "time of ignition on the trace's clock (the baseline is the mean before it)"),
    "rise_fraction": Q("1", "rise detection: first crossing of this fraction of the peak, then back to zero",
                       positive=True, max=0.5),
    "noise_factor": Q("1", "a pulse must exceed this many baseline standard deviations", min=0),
    "smooth_window": Q("us", "centred moving average for event detection (0: none)", min=0),
    "exit_time": Q("ms", "water exit after ignition, for the shaded impulse (0: not known)", min=0),
    "reference_exit_time": Q("ms", "the same for the --reference trace", min=0),
}, inputs={"data": Input(TRACE),
           "reference": Input(TRACE, optional=True,
                              doc="a second trace to compare with (the paper: sealed chamber as reference)")})
def pressure(ctx) -> Result:
    """Ignition, start of rise, peak and first fall below zero; peak pressure, positive-pulse width and
    positive impulse of a trace, and, with a reference trace, how much lower the peak and wider the pulse are."""
    p = ctx.p
    res = Result()
    traces = [("data", p["exit_time"])]
    if use_optional(ctx, "reference"):
        traces.insert(0, ("reference", p["reference_exit_time"]))
    out = {}
    ev_rows, pulse_rows = [], []
    for name, t_exit in traces:
        ev, t, q, qs = analyse_trace(ctx, name, t_exit)
        basis = calibrated_basis(ctx, name)
        before = tk.trapezoid_between(t, q, p["ignition_time"], p["ignition_time"] + t_exit) if t_exit > 0 else float("nan")
        out[name] = (ev, t, q, qs, t_exit, before)
        for e, te, pe in ev.table():
            val = pe if e == "peak" else float(np.interp(te, t, q))
            ev_rows.append({"trace": name, "event": e, "label": EVENT_LABELS[e], "t_s": te, "pressure_pa": val})
        pulse_rows.append({"trace": name, "file": ctx.input_path(name).name, "baseline_pa": ev.baseline,
                           "noise_pa": ev.noise, "peak_pressure_pa": ev.peak, "positive_pulse_width_s": ev.width,
                           "positive_impulse_pa_s": ev.impulse, "exit_time_s": t_exit if t_exit > 0 else float("nan"),
                           "impulse_before_exit_pa_s": before,
                           "negative_before_exit": (ev.t_fall < p["ignition_time"] + t_exit) if t_exit > 0 else None})
        pre = "" if name == "data" else "reference_"
        res.add_value(f"{pre}peak_pressure", ev.peak, "Pa", basis=basis)
        res.add_value(f"{pre}positive_pulse_width", ev.width, "s", basis=basis)
        res.add_value(f"{pre}positive_impulse", ev.impulse, "Pa*s", basis=basis)
        res.add_value(f"{pre}peak_time", ev.t_peak - ev.t_ignition, "s", basis=basis)
        res.add_value(f"{pre}rise_delay", ev.t_rise - ev.t_ignition, "s", basis=basis)
        res.add_value(f"{pre}impulse_before_exit", before, "Pa*s", basis=basis)
        res.add_value(f"{pre}negative_before_exit",
                      float(ev.t_fall < p["ignition_time"] + t_exit) if t_exit > 0 else float("nan"), "1", basis=basis)
        for n in ev.notes:
            res.notes.append(f"{name}: {n}.")
        res.notes.append(
            f"{name} ({ctx.input_path(name).name}): baseline {ev.baseline:.4g} Pa (σ {ev.noise:.3g} Pa, {ev.n_baseline} "
            f"samples); rise {1e3 * (ev.t_rise - ev.t_ignition):.3f} ms, peak {ev.peak / 1e3:.4g} kPa at "
            f"{1e3 * (ev.t_peak - ev.t_ignition):.3f} ms, below zero at {1e3 * (ev.t_fall - ev.t_ignition):.3f} ms; "
            f"positive pulse {ev.width * 1e3:.4g} ms, impulse {ev.impulse:.4g} Pa·s"
            + (f"; impulse from ignition to exit ({t_exit * 1e3:g} ms) {before:.4g} Pa·s, pressure "
               f"{'falls below zero before' if ev.t_fall < p['ignition_time'] + t_exit else 'stays positive until'} exit"
               if t_exit > 0 else "") + ".")
    res.add_table("pressure_events", pd.DataFrame(ev_rows))
    res.add_table("pressure_pulse", pd.DataFrame(pulse_rows))
    cb = calibrated_basis(ctx, "data")
    if "reference" in out:
        evr, ev = out["reference"][0], out["data"][0]
        red, wid = evr.peak / ev.peak, ev.width / evr.width - 1.0
        res.notes.append(f"Against the reference: peak {red:.3g} times lower, positive pulse {100 * wid:+.1f} % wider.")
    else:
        red = wid = float("nan")
        for k, u in (("peak_pressure", "Pa"), ("positive_pulse_width", "s"), ("positive_impulse", "Pa*s"),
                     ("peak_time", "s"), ("rise_delay", "s"), ("impulse_before_exit", "Pa*s"),
                     ("negative_before_exit", "1")):
            res.add_value(f"reference_{k}", float("nan"), u, basis=cb, description="no reference trace")
        res.notes.append("No --reference trace: the comparisons (peak ratio, width change) are not computed.")
        for cid in ("s4-peak-3.4x", "s4-width-39pct", "s4-sealed-negative-before-exit"):
            res.note_claim(cid, "Not computed: no --reference trace was given.")
    res.add_value("peak_reduction_factor", red, "1", basis=cb, description="reference peak / data peak")
    res.add_value("pulse_width_increase", wid, "1", basis=cb, description="data width / reference width - 1")
    if any(ctx.basis(n) == "synthetic" for n, _ in traces):
        res.notes.append("The shipped traces are SYNTHETIC, calibrated to the paper's peak ratio, width ratio and the "
                         "impulses of eq. 2 (beerepro.synthetic.pressure): agreement with those numbers is a round trip.")

    def fig(result: Result):
        names = [n for n, _ in traces]
        fig, axes = figs.new(1, len(names), width=figs.SINGLE * len(names) * 1.05, height=2.6, squeeze=False)
        for ax, name, letter in zip(axes[0], names, "AB"):
            ev, t, q, qs, t_exit, before = out[name]
            t0 = ev.t_ignition
            ms = (t - t0) * 1e3
            ax.axhline(0, color="0.6", lw=0.6)
            ax.plot(ms, q / 1e3, color="C3" if name == "reference" else "C0", lw=0.8)
            if t_exit > 0:
                m = (t >= t0) & (t <= t0 + t_exit)
                ax.fill_between(ms[m], 0, q[m] / 1e3, color="0.75", lw=0, label="impulse before exit")
                ax.axvline(t_exit * 1e3, color="k", ls="--", lw=0.7)
                ax.text(t_exit * 1e3, ev.peak / 1e3 * 0.55, " exit", fontsize=6, ha="left", va="center")
            for e, te, _ in ev.table():
                yv = ev.peak if e == "peak" else float(np.interp(te, t, q))
                ax.plot((te - t0) * 1e3, yv / 1e3, "o", ms=3.5, mfc="white", mec="k", mew=0.8, zorder=4)
                dx, ha = {"ignition": (-0.04, "right"), "rise": (0.04, "left"), "peak": (0.05, "left"),
                          "fall": (0.04, "left")}[e]
                ax.text((te - t0) * 1e3 + dx, yv / 1e3 + 0.04 * ev.peak / 1e3, str(EVENT_LABELS[e]),
                        fontsize=7, ha=ha, va="bottom", fontweight="bold")
            ax.set_xlim(ms[0], min(ms[-1], 4.0))
            ax.set_xlabel("time after ignition (ms)")
            ax.set_ylabel("pressure (kPa)")
            title = {"reference": "reference", "data": "data"}[name] + f": {ctx.input_path(name).stem}"
            ax.set_title(title, fontsize=7)
            figs.panel_label(ax, letter)
            if t_exit > 0:
                ax.legend(fontsize=6, loc="upper right")
        return fig

    res.add_figure("fig_s7ab_pressure", fig)
    return res
