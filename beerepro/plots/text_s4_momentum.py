"""Text S4, eqs. 2–8: the impulse budget and the u(t) profiles, drawn from ``results/water-momentum/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import in_unit, symbol

TIME = "ms"  # the unit panel B shows time in

TERMS = ("explosion", "viscous", "drag", "surface_tension", "gravity")
TERM_LABELS = ["explosion (+)", "viscous (−)", "drag (−)", "surface tension (−)", "gravity (−)"]
PRESSURE_INPUT = {"data": "pressure", "reference": "reference_pressure"}
PROFILE_STYLE = (("impulse", "-"), ("linear", "--"), ("constant", ":"), ("trajectory", "-."))


def _file_stem(s, label: str) -> str:
    path = s.inputs.get(PRESSURE_INPUT[label])
    return path.name.rsplit(".", 1)[0] if path is not None else label


@figure("water-momentum")
def impulse_budget(s):
    budget, prof, curves = s.tables["impulse_budget"], s.tables["profile_sensitivity"], s.tables["velocity_profiles"]
    labels = list(dict.fromkeys(budget["case"]))
    fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.85, height=2.6)
    ax = axes[0]
    y = np.arange(len(TERMS))
    h = 0.8 / len(labels)
    for i, lab in enumerate(labels):
        b = budget[budget["case"] == lab].set_index("term")["impulse_mn_s"]
        mag = [abs(b[k]) for k in TERMS]
        ax.barh(y + (i - (len(labels) - 1) / 2) * h, mag, height=h, color="C0" if lab == "data" else "C3",
                label=f"{lab} ({_file_stem(s, lab)})")
    ax.set_xscale("log")
    ax.set_yticks(y, TERM_LABELS)
    ax.invert_yaxis()
    ax.set_xlabel(f"|impulse| over [0, t_exit] ({s.symbol('impulse_budget', 'impulse_mn_s')})")
    ax.legend(fontsize=6, loc="center right", bbox_to_anchor=(1.0, 0.28))
    figs.panel_label(ax, "A")
    ax = axes[1]
    cases = {lab: s.params.case(lab == "reference") for lab in labels}
    for lab in labels:
        for kind, ls in PROFILE_STYLE:
            c = curves[(curves["case"] == lab) & (curves["profile"] == kind)]
            if not len(c):
                continue
            pr = prof[(prof["case"] == lab) & (prof["profile"] == kind)]
            pw = float(pr["water_momentum_mn_s"].iloc[0])
            ax.plot(in_unit(c["t_s"], TIME, si="s"), c["u_mps"], ls=ls, color="C0" if lab == "data" else "C3", lw=1.0,
                    label=f"{lab}, {kind}: {pw:.2f}")
    ax.set_xlabel(f"time after ignition ({symbol(TIME)})")
    ax.set_ylabel("robot speed u (m/s)")
    ax.legend(fontsize=5.5, loc="upper right", title=f"u(t) profile: p_w ({s.symbol('profile_sensitivity', 'water_momentum_mn_s')})", title_fontsize=5.5)
    ax.set_ylim(0, 1.1 * max(abs(c.exit_speed) for c in cases.values()))
    ax.set_xlim(0, in_unit(1.6 * max(c.exit_time for c in cases.values()), TIME))
    figs.panel_label(ax, "B")
    return fig
