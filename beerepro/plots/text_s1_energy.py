"""Text S1: the energy per take-off and the fill time under each reading of the current,
drawn from ``results/text-s1/``."""
from __future__ import annotations

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure


@figure("text-s1")
def text_s1_energy_readings(s):
    t, p = s.tables["current_models"], s.params
    e_ideal = s.value("ideal_energy")
    fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.75, height=2.4)
    labels = [m.replace("implied-by-paper-energy", "paper's\n16 J").replace("ohmic-onset", "ohmic\n-onset")
              for m in t["current_model"]]
    x = list(range(len(t)))
    panels = [("energy_j", e_ideal, "C2", f"ideal nΔH = {e_ideal:.2f} J", "energy per take-off V·I·T (J)"),
              ("time_to_fill_s", p.fill_time, "k", f"stated fill time {p.fill_time:g} s",
               "time to fill the chamber (s)")]
    for ax, letter, (col, ref, color, ref_label, ylabel) in zip(axes, "AB", panels):
        ax.bar(x, t[col], color=["C0", "C1", "C1", "0.6"])
        ax.axhline(ref, color=color, ls="--", lw=0.9, label=ref_label)
        ax.set_ylim(0, 1.35 * t[col].max())
        ax.legend(loc="upper right")
        ax.set_xticks(x, labels, fontsize=6)
        ax.set_ylabel(ylabel)
        ax.set_xlabel("which current enters V·I·T")
        figs.panel_label(ax, letter)
    return fig
