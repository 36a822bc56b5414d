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


def _preferred_model(s):
    """The resistance model the stored fit prefers: (formula, r(w + g in m) in Ω, C, r0 or None, the reason).

    r0 + C(w+g) contains C(w+g), so its R² is never the lower one; the two are compared on the reduced χ²
    of their weighted fits (which counts the extra parameter), or, where the plates have no standard errors,
    on R² adjusted for the number of parameters."""
    prop = ("r = C(w+g)", s.value("proportional_C"), None)
    aff = ("r = r0 + C(w+g)", s.value("affine_C"), s.value("affine_r0"))
    chi = (s.values.get("proportional_chi2_reduced", np.nan), s.values.get("affine_chi2_reduced", np.nan))
    r2 = (s.value("proportional_R2"), s.value("affine_R2"))
    n = len(s.tables["plate_resistance"])
    if all(np.isfinite(chi)):
        pick = int(chi[1] < chi[0])
        stat, kept, other = "χ²/dof", f"{chi[pick]:.2f}", f"{chi[1 - pick]:.2f}"
    else:
        adj = [1 - (1 - r) * (n - 1) / (n - k) if n > k else np.nan for r, k in zip(r2, (1, 2))]
        pick = int(np.nan_to_num(adj[1], nan=-np.inf) > np.nan_to_num(adj[0], nan=-np.inf))
        stat, kept, other = "adjusted R²", f"{adj[pick]:.3f}", f"{adj[1 - pick]:.3f}"
    why = f"{stat} {kept} ({other} for {(prop, aff)[1 - pick][0]})"
    formula, c, r0 = (prop, aff)[pick]
    return formula, (lambda x, c=c, r0=r0 or 0.0: r0 + c * x), c, r0, why


def _label_contours(ax, cs, fmt: str = "%.0f", fontsize: float = 6, margin: float = 0.14) -> None:
    """Label each contour at the middle of its run through the inner part of the panel, ``margin`` (a
    fraction of the axes) clear of every edge, so that no label can be cut by the frame; a contour that does
    not enter the inner part (one that only clips a corner) is left unlabelled. Placed in axes fractions from
    the data limits, so the layout drawn later does not move a label out."""
    to_frac = ax.transLimits
    levels, where = [], []
    for level, path in zip(cs.levels, cs.get_paths()):
        v = path.vertices
        if not len(v):
            continue
        f = to_frac.transform(v)
        inner = np.all((f > margin) & (f < 1 - margin), axis=1)
        if not inner.any():
            continue
        fi = f[inner]
        mid = fi[np.argmin(np.hypot(*(fi - fi.mean(axis=0)).T))]
        levels.append(level)
        where.append(tuple(to_frac.inverted().transform(mid)))
    if levels:
        ax.clabel(cs, levels=levels, manual=where, fontsize=fontsize, fmt=fmt, inline=True)


@figure("plate-resistance")
def fig_s1gh_resistance_maps(s):
    import matplotlib.colors as mcolors
    import matplotlib.cm as mcm

    t = s.tables["plate_resistance"]
    formula, model, c, r0, why = _preferred_model(s)
    synthetic = (s.manifest.get("inputs") or {}).get("data", {}).get("basis") == "synthetic"
    xe = _edges(np.sort(t["width_mm"].unique()))
    ye = _edges(np.sort(t["gap_mm"].unique()))
    W, G = np.meshgrid(np.linspace(xe[0], xe[-1], 120), np.linspace(ye[0], ye[-1], 120))
    unit = s.unit("plate_resistance", "width_mm")  # the axes' unit (gap_mm is written in it too)
    R = model(si_of(W + G, unit))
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
        ax.plot(t["width_mm"], t["gap_mm"], "o", mfc="none", mec="red", ms=5, mew=0.9)
    else:
        # plates off a grid: each plate one disc in its own colour, ringed in red (the paper's "red circle"),
        # the ring being the disc's edge so that it cannot cover the colour it marks
        ax.scatter(t["width_mm"], t["gap_mm"], c=t["resistance_ohm"], cmap="viridis", norm=norm, s=60,
                   edgecolors="red", linewidths=0.9)
    ax.set_title("measured (o: plate)" + ("\nSYNTHETIC data" if synthetic else ""), loc="left", fontsize=7,
                 pad=14)
    figs.panel_label(ax, "G")
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])
    ax2 = axes[1]
    ax2.contourf(W, G, R, levels=np.linspace(lo, hi, 21), cmap="viridis", norm=norm)
    ax2.set_xlim(xe[0], xe[-1])
    ax2.set_ylim(ye[0], ye[-1])
    cs = ax2.contour(W, G, R, levels=6, colors="w", linewidths=0.5)
    _label_contours(ax2, cs)
    affine = r0 is not None
    cee = fmt_q(c, "ohm/mm", ".0f", si=s.units["affine_C" if affine else "proportional_C"])
    r0_text = f"r0 = {fmt_q(r0, 'ohm', '.1f', si=s.units['affine_r0'])}, " if affine else ""
    # the model the fit prefers, the statistic it is preferred on, and the other model's value of it
    ax2.set_title(f"model {formula}, preferred by the fit:\n{why}\n{r0_text}C = {cee} (least squares)",
                  loc="left", fontsize=7, pad=14)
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
