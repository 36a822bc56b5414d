"""Fig. S12 A (Text S7.1): free-fall pitch and the Lyapunov function, and the eq. 57 check,
drawn from ``results/freefall/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import in_unit, symbol

ANGLE, ENERGY = "deg", "nJ"  # the units the pitch and the Lyapunov function are drawn in


@figure("freefall")
def freefall_lyapunov(s):
    t = s.tables["freefall_traces"]
    fig, axes = figs.new(1, 2, width=figs.DOUBLE, height=2.3)
    ax = axes[0]
    ax.plot(t["t_s"], s.column("freefall_traces", "theta_linear_deg", ANGLE), color="C0", label="linear, eq. 54")
    ax.plot(t["t_s"], s.column("freefall_traces", "theta_nonlinear_deg", ANGLE), color="C1", ls="--",
            label="nonlinear, eq. 52")
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"pitch θ ({ANGLE})")
    lo, hi = ax.get_ylim()
    ax.set_ylim(lo, hi + 0.35 * (hi - lo))
    ax.legend(loc="upper center", ncol=2)
    figs.panel_label(ax, "A")
    ax = axes[1]
    # the energies are written in J (SI, no declared unit)
    ax.plot(t["t_s"], in_unit(t["lyapunov_j"].to_numpy(), ENERGY, si="J"), color="C0", label="V, eq. 55 (linear)")
    ax.plot(t["t_s"], in_unit(t["energy_nonlinear_j"].to_numpy(), ENERGY, si="J"), color="C1", ls="--",
            label="E with 1 − cos θ (eq. 52)")
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"V ({symbol(ENERGY)})")
    ax.set_ylim(bottom=0)
    ax.legend(loc="lower left")
    figs.panel_label(ax, "B")
    return fig


@figure("freefall")
def eq57_closed_form(s):
    t = s.tables["eq57"]
    e = s.tables["eq57_early"]
    fig, axes = figs.new(2, 1, width=figs.SINGLE, height=3.4)
    axes[0].plot(e["t_s"], s.column("eq57_early", "theta_numeric_deg", ANGLE), color="0.6", lw=2.0,
                 label="numerical")
    axes[0].plot(e["t_s"], s.column("eq57_early", "theta_closed_form_deg", ANGLE), color="C3", lw=0.7,
                 label="closed form (1F1)")
    axes[0].set_ylabel(f"θ ({ANGLE})")
    axes[0].set_xlabel("time (s)")
    lo, hi = axes[0].get_ylim()
    axes[0].set_ylim(lo, hi + 0.3 * (hi - lo))
    axes[0].legend(loc="upper right", ncol=2)
    axes[0].set_title("eq. 57 with ż = −g t")
    figs.panel_label(axes[0], "A")
    figs.panel_label(axes[1], "B")
    axes[1].semilogy(t["t_s"], np.abs(t["difference_rad"]) + 1e-18, color="k", lw=0.7)
    axes[1].set_ylabel("|closed − numerical| (rad)")
    axes[1].set_xlabel("time (s)")
    return fig
