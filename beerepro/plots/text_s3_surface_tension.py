"""Text S3 / Movie S7: implied maximum lift over weight for each reading of eq. 6,
drawn from ``results/surface-tension/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import fmt_q

SOAPY_BELOW = 0.050  # N/m: a surface tension below it is drawn as soapy water


@figure("surface-tension")
def surface_tension_budget(s):
    t, p = s.tables["surface_budget"], s.params
    fig, ax = figs.new(width=figs.SINGLE, height=2.5)
    labels, colors = [], []
    for r in t.itertuples():
        labels.append(f"{r.beam_count}×{r.contact_lines_per_beam}\n{r.surface_tension_mn_per_m:g}")
    for gamma in s.si("surface_budget", "surface_tension_mn_per_m"):
        colors.append("C0" if gamma < SOAPY_BELOW else "C2")
    x = np.arange(len(t))
    ax.bar(x, t["lift_to_weight"], color=colors)
    ax.axhline(1.0, color="k", lw=0.8, ls="--")
    ax.text(-0.5, 1.03, "lift = weight", ha="left", va="bottom", fontsize=6)
    ax.set_xticks(x, labels, fontsize=5.5)
    ax.set_xlabel(f"beams × contact lines per beam / γ ({s.symbol('surface_budget', 'surface_tension_mn_per_m')})")
    ax.set_ylabel("implied max lift / weight")
    ax.set_title(f"surface force / {p.lift_ratio:g} vs weight of {fmt_q(p.robot_mass, 'mg')}")
    return fig
