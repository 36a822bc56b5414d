"""Fig. S7 A/B (Text S4): the pressure traces with their four events, drawn from ``results/pressure/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure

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
        ms = (t - t0) * 1e3
        ax.axhline(0, color="0.6", lw=0.6)
        ax.plot(ms, q / 1e3, color="C3" if name == "reference" else "C0", lw=0.8)
        if shaded:
            m = (t >= t0) & (t <= t0 + t_exit)
            ax.fill_between(ms[m], 0, q[m] / 1e3, color="0.75", lw=0, label="impulse before exit")
            ax.axvline(t_exit * 1e3, color="k", ls="--", lw=0.7)
            ax.text(t_exit * 1e3, peak / 1e3 * 0.55, " exit", fontsize=6, ha="left", va="center")
        for e, r in ev.iterrows():
            x, yv = (r["t_s"] - t0) * 1e3, r["pressure_pa"]
            ax.plot(x, yv / 1e3, "o", ms=3.5, mfc="white", mec="k", mew=0.8, zorder=4)
            dx, ha = EVENT_OFFSETS[e]
            ax.text(x + dx, yv / 1e3 + 0.04 * peak / 1e3, str(int(r["label"])), fontsize=7, ha=ha, va="bottom",
                    fontweight="bold")
        ax.set_xlim(ms[0], min(ms[-1], 4.0))
        ax.set_xlabel("time after ignition (ms)")
        ax.set_ylabel("pressure (kPa)")
        stem = s.inputs[name].stem if name in s.inputs else str(row["file"]).rsplit(".", 1)[0]
        ax.set_title(f"{name}: {stem}", fontsize=7)
        figs.panel_label(ax, letter)
        if shaded:
            ax.legend(fontsize=6, loc="upper right")
    return fig
