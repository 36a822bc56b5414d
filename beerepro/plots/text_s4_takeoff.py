"""Fig. S6 D/E (Text S4): take-off speeds per group, and example fits, drawn from ``results/takeoff-speed/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import in_unit, si_of, symbol

TIME, RISE = "ms", "mm"  # the units the example fits show time and rise in


def _synthetic(s) -> bool:
    return (s.manifest.get("inputs") or {}).get("data", {}).get("basis") == "synthetic"


def _group_order(t) -> list[str]:
    return list(dict.fromkeys(t["group"]))


@figure("takeoff-speed")
def fig_s6de_takeoff_speed(s):
    t, st = s.tables["takeoff_speed"], s.tables["group_stats"]
    order = _group_order(t)
    fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.85, height=2.6)
    for ax, col, scol, label, letter in ((axes[0], "vx_mps", "vx_abs", "horizontal speed |vx| (m/s)", "D"),
                                         (axes[1], "vz_mps", "vz", "vertical speed vz (m/s)", "E")):
        for i, g in enumerate(order):
            v = t.loc[t["group"] == g, col].abs().to_numpy()
            jitter = np.linspace(-0.12, 0.12, len(v)) if len(v) > 1 else np.zeros(1)
            ax.plot(i + jitter, v, "o", color="red", ms=3.5, zorder=3, label="trial" if i == 0 else None)
            row = st[st["group"] == g].iloc[0]
            mean, sd = row[f"{scol}_mean_mps"], row[f"{scol}_std_mps"]
            if len(v) == 1:  # one trial: reported as it is, not as a mean
                ax.annotate("n = 1", (i, v[0]), xytext=(0, 6), textcoords="offset points", ha="center", fontsize=6)
                continue
            ax.errorbar(i + 0.3, mean, yerr=0 if not np.isfinite(sd) else sd, fmt="o", mfc="none", mec="C0",
                        ecolor="C0", ms=6, capsize=3, lw=1.0, zorder=2, label="mean ± std" if i == 0 else None)
        ax.set_xticks(range(len(order)), [g.replace("-", "\n") for g in order])
        ax.set_xlim(-0.5, len(order) - 0.3)
        ax.set_ylim(0, None)
        ax.set_ylabel(label)
        figs.panel_label(ax, letter)
    # the legend goes outside the axes: on a user's trials any corner may hold data
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside upper right", ncol=2, fontsize=6)
    if _synthetic(s):
        fig.suptitle("SYNTHETIC trials (generated to the paper's summary numbers)", fontsize=7)
    return fig


@figure("takeoff-speed")
def takeoff_fit_examples(s):
    t, tracks, p = s.tables["takeoff_speed"], s.tables["example_tracks"], s.params
    picks = [t[t["group"] == g].iloc[0] for g in _group_order(t)][:4]
    fig, axes = figs.new(1, len(picks), width=figs.DOUBLE, height=2.2, squeeze=False)
    for ax, row in zip(axes[0], picks):
        d = tracks[tracks["trial"].astype(str) == str(row["trial"])]
        tt, zz = d["t_s"].to_numpy(), d["rise_m"].to_numpy()
        ax.plot(in_unit(tt, TIME, si="s"), in_unit(zz, RISE, si="m"), ".", color="0.5", ms=2, label="tracked")
        t0 = si_of(row["window_start_ms"], s.unit("takeoff_speed", "window_start_ms"))
        t1 = si_of(row["window_end_ms"], s.unit("takeoff_speed", "window_end_ms"))
        sv = np.linspace(0, t1 - t0, 50)
        z0 = np.interp(t0, tt, zz)
        ax.plot(in_unit(t0 + sv, TIME), in_unit(z0 + row["vz_mps"] * sv - 0.5 * p.gravity * sv ** 2, RISE), color="C3",
                lw=1.2, label="fit window")
        ax.axhline(in_unit(p.clearance_height, RISE), color="C0", lw=0.6, ls=":")  # the last line: the legend takes it
        ax.set_title(f"{row['trial']}: vz = {row['vz_mps']:.2f} ± {row['vz_stderr_mps']:.3f} m/s", fontsize=7)
        ax.set_xlabel(f"time after ignition ({symbol(TIME)})")
    axes[0][0].set_ylabel(f"rise of tracked point ({symbol(RISE)})")
    handles, labels = axes[0][0].get_legend_handles_labels()
    handles.append(axes[0][0].get_lines()[-1])
    labels.append("clearance height")
    fig.legend(handles, labels, loc="outside upper right", ncol=3, fontsize=6)  # off every panel's data
    return fig
