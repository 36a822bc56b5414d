"""Fig. S1 G/H (Text S1): plate resistance maps, the model fits and example I–V sweeps,
drawn from ``results/plate-resistance/``."""
from __future__ import annotations

import numpy as np

from beerepro.engine.store import figures as figs
from beerepro.engine.spec.registry import figure
from beerepro.engine.store.quantities import fmt_q, in_unit, si_of, symbol

CURRENT = "mA"  # the unit the I–V examples show the current in


def _grid(t):
    ws, gs = np.sort(t["width_mm"].unique()), np.sort(t["gap_mm"].unique())
    if len(ws) * len(gs) != len(t):
        return None
    Z = np.full((len(gs), len(ws)), np.nan)
    for r in t.itertuples():
        Z[np.searchsorted(gs, r.gap_mm), np.searchsorted(ws, r.width_mm)] = r.resistance_ohm
    return ws, gs, Z


def _edges(x):
    x = np.asarray(x, float)
    if len(x) == 1:
        return np.array([x[0] - 0.025, x[0] + 0.025])
    mid = 0.5 * (x[1:] + x[:-1])
    return np.concatenate([[x[0] - (mid[0] - x[0])], mid, [x[-1] + (x[-1] - mid[-1])]])


@figure("plate-resistance")
def fig_s1gh_resistance_maps(s):
    import matplotlib.colors as mcolors
    import matplotlib.cm as mcm

    t = s.tables["plate_resistance"]
    c = s.value("proportional_C")  # ohm/m
    synthetic = (s.manifest.get("inputs") or {}).get("data", {}).get("basis") == "synthetic"
    xe = _edges(np.sort(t["width_mm"].unique()))
    ye = _edges(np.sort(t["gap_mm"].unique()))
    W, G = np.meshgrid(np.linspace(xe[0], xe[-1], 120), np.linspace(ye[0], ye[-1], 120))
    unit = s.unit("plate_resistance", "width_mm")  # the axes' unit (gap_mm is written in it too)
    R = c * si_of(W + G, unit)
    # one colour scale for both panels, wide enough for the measured plates and the model alike
    lo = min(float(t["resistance_ohm"].min()), float(R.min()))
    hi = max(float(t["resistance_ohm"].max()), float(R.max()))
    norm = mcolors.Normalize(lo, hi)
    fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.85, height=2.9)
    fig.get_layout_engine().set(wspace=0.12)
    grid = _grid(t)
    ax = axes[0]
    if grid is not None:
        ws, gs, Z = grid
        ax.pcolormesh(_edges(ws), _edges(gs), Z, cmap="viridis", norm=norm, shading="flat")
    else:
        ax.scatter(t["width_mm"], t["gap_mm"], c=t["resistance_ohm"], cmap="viridis", norm=norm, s=60)
    ax.plot(t["width_mm"], t["gap_mm"], "o", mfc="none", mec="red", ms=5, mew=0.9)
    ax.set_title("measured (o: plate)" + ("\nSYNTHETIC data" if synthetic else ""), loc="left", fontsize=7,
                 pad=14)
    figs.panel_label(ax, "G")
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])
    ax2 = axes[1]
    ax2.contourf(W, G, R, levels=np.linspace(lo, hi, 21), cmap="viridis", norm=norm)
    cs = ax2.contour(W, G, R, levels=6, colors="w", linewidths=0.5)
    ax2.clabel(cs, fontsize=5, fmt="%.0f")
    ax2.set_title(f"model r = C(w+g)\nC = {fmt_q(c, 'ohm/mm', '.0f', si=s.units['proportional_C'])} (least squares)", loc="left", fontsize=7, pad=14)
    figs.panel_label(ax2, "H")
    for a in axes:
        a.set_xlabel(f"finger width w ({s.symbol('plate_resistance', 'width_mm')})")
        a.set_ylabel(f"gap g ({s.symbol('plate_resistance', 'gap_mm')})")
        a.set_aspect("equal")
    cb = fig.colorbar(mcm.ScalarMappable(norm=norm, cmap="viridis"), ax=axes, shrink=0.9)
    cb.set_label("resistance (Ω)")
    return fig


@figure("plate-resistance")
def plate_resistance_fit_residuals(s):
    t, res, p = s.tables["plate_resistance"], s.tables["model_residuals"], s.params
    c, r0, c_aff = s.value("proportional_C"), s.value("affine_r0"), s.value("affine_C")
    unit = s.unit("plate_resistance", "width_mm")  # the x axis' unit
    sums = (t["width_mm"] + t["gap_mm"]).to_numpy()
    fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.8, height=2.4)
    ax = axes[0]
    ax.errorbar(sums, t["resistance_ohm"], yerr=t["resistance_stderr_ohm"], fmt="o", color="k", ms=3,
                label="plates")
    xs = np.linspace(0, sums.max() * 1.05, 50)
    ax.plot(xs, c * si_of(xs, unit), color="C0", label=f"C(w+g), R²={s.value('proportional_R2'):.3f}")
    ax.plot(xs, r0 + c_aff * si_of(xs, unit), color="C1", ls="--", label=f"r0+C(w+g), R²={s.value('affine_R2'):.3f}")
    ax.plot([in_unit(2 * p.small_pitch, unit), in_unit(2 * p.design_pitch, unit)],
            [p.stated_resistance_small, p.stated_resistance_design], "s", mfc="none", color="C3", ms=6,
            label="paper: 59, 98 Ω")
    ax.set_xlabel(f"w + g ({symbol(unit)})")
    ax.set_ylabel("resistance (Ω)")
    ax.set_xlim(0, None)
    ax.set_ylim(0, None)
    ax.legend(fontsize=6)
    ax = axes[1]
    ax.axhline(0, color="0.6", lw=0.7)
    ax.plot(res["pitch_sum_mm"], res["residual_proportional_ohm"], "o", color="C0", ms=3, label="proportional")
    ax.plot(res["pitch_sum_mm"] + 0.004, res["residual_affine_ohm"], "^", color="C1", ms=3, label="affine")
    ax.set_xlabel(f"w + g ({s.symbol('model_residuals', 'pitch_sum_mm')})")
    ax.set_ylabel("residual (Ω)")
    ax.legend(fontsize=6)
    return fig


@figure("plate-resistance")
def plate_iv_examples(s):
    pts, fits = s.tables["iv_examples"], s.tables["iv_example_fits"]
    plates = s.tables["plate_resistance"].set_index("plate")
    fig, ax = figs.new(width=figs.SINGLE, height=2.5)
    for k, plate in enumerate(pts["plate"].unique()):
        d, f, row = pts[pts["plate"] == plate], fits[fits["plate"] == plate], plates.loc[plate]
        ax.plot(d["voltage_v"], in_unit(d["current_a"], CURRENT, si="A"), "o", ms=2.5, color=f"C{k}")
        ax.plot(f["voltage_v"], in_unit(f["current_a"], CURRENT, si="A"), color=f"C{k}", lw=0.9,
                label=f"plate {plate}: {row['resistance_ohm']:.0f} Ω, onset {row['onset_voltage_v']:.2f} V")
    ax.set_xlabel("voltage (V)")
    ax.set_ylabel(f"current ({symbol(CURRENT)})")
    ax.legend(fontsize=6)
    return fig
