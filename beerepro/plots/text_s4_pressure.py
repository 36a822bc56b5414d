"""Fig. S7 A/B (Text S4): the pressure traces with their four events, drawn from ``results/pressure/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import in_unit, symbol

TIME, PRESSURE = "ms", "kPa"  # the units the traces are shown in
SHOWN = 4e-3  # s after ignition; the event labels' offsets below are in TIME
EVENT_OFFSETS = {"ignition": (-0.04, "right"), "rise": (0.04, "left"), "peak": (0.05, "left"), "fall": (0.04, "left")}


@figure("pressure")
def fig_s7ab_pressure(s):
    events, pulse, traces = s.tables["pressure_events"], s.tables["pressure_pulse"], s.tables["pressure_trace"]
    names = list(pulse["trace"])
    fig, axes = figs.new(1, len(names), width=figs.SINGLE * len(names) * 1.05, height=2.6, squeeze=False)
    for ax, name, letter in zip(axes[0], names, "AB"):
        ev = events[events["trace"] == name].set_index("event")
        row = pulse[pulse["trace"] == name].iloc[0]
        tr = traces[traces["trace"] == name]
        t, q = tr["t_s"].to_numpy(), tr["pressure_pa"].to_numpy()
        t0, peak, t_exit = ev.loc["ignition", "t_s"], row["peak_pressure_pa"], row["exit_time_s"]
        shaded = bool(np.isfinite(t_exit) and t_exit > 0)
        ms = in_unit(t - t0, TIME)
        ax.axhline(0, color="0.6", lw=0.6)
        ax.plot(ms, in_unit(q, PRESSURE), color="C3" if name == "reference" else "C0", lw=0.8)
        if shaded:
            m = (t >= t0) & (t <= t0 + t_exit)
            ax.fill_between(ms[m], 0, in_unit(q[m], PRESSURE), color="0.75", lw=0, label="impulse before exit")
            ax.axvline(in_unit(t_exit, TIME), color="k", ls="--", lw=0.7)
            ax.text(in_unit(t_exit, TIME), in_unit(peak, PRESSURE) * 0.55, " exit", fontsize=6, ha="left", va="center")
        for e, r in ev.iterrows():
            x, yv = in_unit(r["t_s"] - t0, TIME), in_unit(r["pressure_pa"], PRESSURE)
            ax.plot(x, yv, "o", ms=3.5, mfc="white", mec="k", mew=0.8, zorder=4)
            dx, ha = EVENT_OFFSETS[e]
            ax.text(x + dx, yv + 0.04 * in_unit(peak, PRESSURE), str(int(r["label"])), fontsize=7, ha=ha, va="bottom",
                    fontweight="bold")
        ax.set_xlim(ms[0], min(ms[-1], in_unit(SHOWN, TIME)))
        ax.set_xlabel(f"time after ignition ({symbol(TIME)})")
        ax.set_ylabel(f"pressure ({symbol(PRESSURE)})")
        stem = s.inputs[name].stem if name in s.inputs else str(row["file"]).rsplit(".", 1)[0]
        ax.set_title(f"{name}: {stem}", fontsize=7)
        figs.panel_label(ax, letter)
        if shaded:
            ax.legend(fontsize=6, loc="upper right")
    return fig
