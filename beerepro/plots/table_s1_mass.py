"""Table S1 as a figure: the robot's mass budget, drawn from ``results/table-s1/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import in_unit, symbol


@figure("table-s1")
def mass_budget(s):
    t, p = s.tables["mass_budget"], s.params
    parts = t[t["component"] != "TOTAL"].sort_values("total_mg_high")
    total = t[t["component"] == "TOTAL"].iloc[0]
    fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.85, height=0.35 + 0.22 * (len(parts) + 1),
                         gridspec_kw={"width_ratios": [3, 2]})
    ax = axes[0]
    y = np.arange(len(parts))
    lo, hi = parts["total_mg_low"].to_numpy(), parts["total_mg_high"].to_numpy()
    ax.barh(y, lo, color="C0", height=0.6, label="low end")
    ax.barh(y, hi - lo, left=lo, color="C0", alpha=0.35, height=0.6, label="range stated in Table S1")
    ax.set_yticks(y, [f"{c} × {q}" for c, q in zip(parts["component"], parts["quantity"])], fontsize=6)
    ax.set_xlabel(f"mass, quantity × each ({symbol(s.unit('mass_budget', 'total_mg_low'))})")
    ax.legend(fontsize=6, loc="lower right")
    figs.panel_label(ax, "A")
    ax = axes[1]
    unit = s.unit("mass_budget", "total_mg_high")  # both panels' unit (total_mg_low is written in it too)
    bars = [("components, low", total["total_mg_low"]), ("components, high", total["total_mg_high"]),
            ("hovering robot", in_unit(p.hover_robot_mass, unit)), ("Table S2 model", in_unit(p.model_robot_mass, unit))]
    colours = ["C0", "C0", "C3", "0.5"]
    yy = np.arange(len(bars))
    ax.barh(yy, [b[1] for b in bars], color=colours, height=0.6)
    for k, (_, v) in enumerate(bars):
        ax.text(v, k, f" {v:.1f}", va="center", fontsize=6)
    ax.set_yticks(yy, [b[0] for b in bars], fontsize=6)
    ax.invert_yaxis()
    ax.set_xlim(0, max(b[1] for b in bars) * 1.25)
    ax.set_xlabel(f"total mass ({symbol(unit)})")
    figs.panel_label(ax, "B")
    if (s.manifest.get("inputs") or {}).get("data", {}).get("basis") == "synthetic":
        fig.suptitle("SYNTHETIC component list", fontsize=7)
    return fig
