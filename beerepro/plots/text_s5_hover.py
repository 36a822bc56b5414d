"""Text S5 figure of the tethered flight run (experiment ``hover``), drawn from ``results/hover/``."""
from __future__ import annotations

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure


@figure("hover")
def hover_kinematics(s):
    k = s.tables["kinematics"]
    fg, ax = figs.new(width=figs.SINGLE, height=2.4)
    ax.plot(k["phase"], k["stroke_right_deg"], color="C0", label="stroke α_r")
    ax.plot(k["phase"], k["pitch_right_deg"], color="C1", label="hinge pitch β_r")
    ax.axhline(0, color="0.7", lw=0.5)
    ax.set_xlabel("time / flapping period")
    ax.set_ylabel("angle (°)")
    ax.set_xlim(0, 1)
    ax.legend(loc="upper right", fontsize=6)
    ax.set_title(f"{s.params.frequency:g} Hz in air: lift / weight = {s.value('lift_to_weight'):.2f}")
    return fg
