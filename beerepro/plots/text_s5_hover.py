"""Text S5 figure of the tethered flight run (experiment ``hover``), drawn from ``results/hover/``."""
from __future__ import annotations

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure


@figure("hover")
def hover_kinematics(s):
    k = s.tables["kinematics"]
    fg, ax = figs.new(width=figs.SINGLE, height=2.4)
    for col, lab, c in (("stroke_right_deg", "stroke α_r", "C0"), ("pitch_right_deg", "hinge pitch β_r", "C1")):
        ax.plot(k["phase"], s.column("kinematics", col, s.unit("kinematics", col)), color=c, label=lab)
    ax.axhline(0, color="0.7", lw=0.5)
    ax.set_xlabel("time / flapping period")
    ax.set_ylabel(f"angle ({s.symbol('kinematics', 'stroke_right_deg')})")
    ax.set_xlim(0, 1)
    ax.legend(loc="upper right", fontsize=6)
    ax.set_title(f"{s.params.frequency:g} Hz in air: lift / weight = {s.value('lift_to_weight'):.2f}")
    return fg
