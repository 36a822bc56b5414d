"""Fig. S1 G/H: plate resistance from I–V sweeps, and the r = C (w + g) model."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..engine import figures as figs
from ..engine.errors import SpecError
from ..engine.registry import Choice, Input, Q, analysis
from ..engine.result import Result
from ..physics import fitting
from ..physics.electrolysis import iv_curve

COLUMNS = ("plate", "width_mm", "gap_mm", "voltage_v", "current_a")


def fit_plates(df: pd.DataFrame, method: str, v_min: float, where: str | None = None) -> tuple[pd.DataFrame, dict]:
    rows, fits = [], {}
    for plate, d in df.groupby("plate", sort=True):
        w, g = d["width_mm"].unique(), d["gap_mm"].unique()
        if len(w) != 1 or len(g) != 1:
            raise SpecError(f"plate {plate} has more than one width or gap", where=where, key="plate")
        try:
            if method == "hinge":
                f = fitting.fit_iv_hinge(d["voltage_v"].to_numpy(), d["current_a"].to_numpy())
            else:
                f = fitting.fit_iv_linear_above(d["voltage_v"].to_numpy(), d["current_a"].to_numpy(), v_min)
        except ValueError as exc:
            raise SpecError(f"plate {plate}: {exc}", where=where, key="current_a") from None
        fits[plate] = f
        rows.append({"plate": plate, "width_mm": float(w[0]), "gap_mm": float(g[0]),
                     "resistance_ohm": f.params["resistance"], "resistance_stderr_ohm": f.stderr_of("resistance"),
                     "onset_voltage_v": f.params["onset_voltage"], "onset_stderr_v": f.stderr_of("onset_voltage"),
                     "n_points": f.n, "r2": f.r2})
    return pd.DataFrame(rows), fits


def fit_models(plates: pd.DataFrame) -> tuple[fitting.FitResult, fitting.FitResult]:
    s = (plates["width_mm"] + plates["gap_mm"]).to_numpy() * 1e-3  # m
    r = plates["resistance_ohm"].to_numpy()
    prop = fitting.linear_lstsq(s[:, None], r, ["C"], "proportional: r = C (w + g)", ["ohm/m"])
    aff = fitting.linear_lstsq(np.column_stack([np.ones_like(s), s]), r, ["r0", "C"],
                               "affine: r = r0 + C (w + g)", ["ohm", "ohm/m"])
    return prop, aff


@analysis("plate-resistance", params={
    "onset_method": Choice("hinge", "linear-above",
                           doc="hinge: fit the onset; linear-above: straight line over V >= ohmic_min_voltage"),
    "ohmic_min_voltage": Q("V", "lowest voltage used by linear-above", min=0),
    "stated_resistance_small": Q("ohm", "paper: R at w = g = small_pitch (59 Ω)", positive=True),
    "stated_resistance_design": Q("ohm", "paper: R at w = g = design_pitch (98 Ω)", positive=True),
    "small_pitch": Q("mm", "w = g of the most efficient plates", positive=True),
    "design_pitch": Q("mm", "w = g of the take-off plates", positive=True),
}, inputs={"data": Input(COLUMNS)})
def plate_resistance(ctx) -> Result:
    """Per-plate resistance (ohmic part, onset handled), then r = C(w+g) and r = r0 + C(w+g)."""
    p = ctx.p
    df = ctx.data["data"]
    basis = ctx.basis("data")
    res = Result()
    plates, fits = fit_plates(df, p["onset_method"], p["ohmic_min_voltage"], str(ctx.input_path("data")))
    res.add_table("plate_resistance", plates[["plate", "width_mm", "gap_mm", "resistance_ohm",
                                              "resistance_stderr_ohm", "onset_voltage_v", "onset_stderr_v",
                                              "n_points", "r2"]])
    if len(plates) < 3:
        raise ctx.data_error("data", f"need at least 3 plates to compare the models, got {len(plates)}", key="plate")
    prop, aff = fit_models(plates)
    rows = []
    for name, f in (("proportional", prop), ("affine", aff)):
        for pn, v, se, u in zip(f.names, f.values, f.stderr, f.units):
            scale = 1e-3 if u == "ohm/m" else 1.0  # report C in ohm/mm
            rows.append({"model": name, "parameter": pn, "value": v * scale, "stderr": se * scale,
                         "unit": "ohm/mm" if u == "ohm/m" else u})
        rows.append({"model": name, "parameter": "R2", "value": f.r2, "stderr": float("nan"), "unit": "1"})
    res.add_table("model_fit", pd.DataFrame(rows))
    res.add_text("fit report: proportional", prop.report())
    res.add_text("fit report: affine", aff.report())

    def at(pitch):  # measured plate at w = g = pitch, else the affine model's prediction
        m = np.isclose(plates["width_mm"], pitch * 1e3) & np.isclose(plates["gap_mm"], pitch * 1e3)
        if m.any():
            row = plates[m].iloc[0]
            return float(row["resistance_ohm"]), float(row["resistance_stderr_ohm"]), "measured plate"
        return float(aff.values[0] + aff.values[1] * 2 * pitch), float("nan"), "affine model"

    r_small, se_small, how_small = at(p["small_pitch"])
    r_design, se_design, how_design = at(p["design_pitch"])
    res.add_value("resistance_small", r_small, "ohm", basis=basis)
    res.add_value("resistance_small_stderr", se_small, "ohm", basis=basis)
    res.add_value("resistance_design", r_design, "ohm", basis=basis)
    res.add_value("resistance_design_stderr", se_design, "ohm", basis=basis)
    res.add_value("design_over_small", r_design / r_small - 1.0, "1", basis=basis)
    res.add_value("proportional_C", prop.values[0], "ohm/m", basis=basis)
    res.add_value("proportional_R2", prop.r2, "1", basis=basis)
    res.add_value("affine_r0", aff.values[0], "ohm", basis=basis)
    res.add_value("affine_r0_stderr", aff.stderr[0], "ohm", basis=basis)
    res.add_value("affine_C", aff.values[1], "ohm/m", basis=basis)
    res.add_value("affine_R2", aff.r2, "1", basis=basis)
    # from the paper's two stated numbers only
    r1, r2 = p["stated_resistance_small"], p["stated_resistance_design"]
    s1, s2 = 2 * p["small_pitch"], 2 * p["design_pitch"]
    res.add_value("paper_design_over_small", r2 / r1 - 1.0, "1", description="98/59 - 1")
    res.add_value("proportional_model_ratio", s2 / s1, "1", description="r(design)/r(small) under r = C(w+g)")
    c_ls = (s1 * r1 + s2 * r2) / (s1 ** 2 + s2 ** 2)
    worst = max(abs(c_ls * s1 - r1) / r1, abs(c_ls * s2 - r2) / r2)
    res.add_value("proportional_best_worst_error", worst, "1",
                  description="worst relative miss of the least-squares C through the two stated values")
    c_two = (r2 - r1) / (s2 - s1)
    res.add_value("paper_affine_r0", r1 - c_two * s1, "ohm", description="r0 of r0 + C(w+g) through both stated values")
    res.add_value("paper_affine_C", c_two, "ohm/m")
    res.notes.append(
        f"Under r = C(w+g) doubling w and g doubles r, so 59 Ω at 0.1 mm would give {2 * r1:.0f} Ω at 0.2 mm; "
        f"the paper states {r2:g} Ω. The best single C misses one of them by {100 * worst:.1f} %. "
        f"r0 + C(w+g) through both gives r0 = {r1 - c_two * s1:.1f} Ω, C = {c_two * 1e-3:.0f} Ω/mm.")
    res.notes.append(f"Per-plate fits ({p['onset_method']}): R at w=g={p['small_pitch'] * 1e3:g} mm = "
                     f"{r_small:.1f} ± {se_small:.1f} Ω ({how_small}); at {p['design_pitch'] * 1e3:g} mm = "
                     f"{r_design:.1f} ± {se_design:.1f} Ω ({how_design}). Proportional R² = {prop.r2:.3f}, "
                     f"affine R² = {aff.r2:.3f}, r0 = {aff.values[0]:.1f} ± {aff.stderr[0]:.1f} Ω.")
    res.note_claim("s1-r59", f"fitted {r_small:.1f} ± {se_small:.1f} Ω ({how_small}).")
    res.note_claim("s1-r98", f"fitted {r_design:.1f} ± {se_design:.1f} Ω ({how_design}).")

    # ------------------------------------------------------------------ figures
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

    vmin = float(plates["resistance_ohm"].min())
    vmax = float(plates["resistance_ohm"].max())

    def fig_maps(result: Result):
        t = result.tables["plate_resistance"]
        fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.8, height=2.7)
        grid = _grid(t)
        ax = axes[0]
        if grid is not None:
            ws, gs, Z = grid
            m = ax.pcolormesh(_edges(ws), _edges(gs), Z, cmap="viridis", vmin=vmin, vmax=vmax, shading="flat")
        else:
            m = ax.scatter(t["width_mm"], t["gap_mm"], c=t["resistance_ohm"], cmap="viridis", vmin=vmin, vmax=vmax,
                           s=60)
        ax.plot(t["width_mm"], t["gap_mm"], "o", mfc="none", mec="red", ms=5, mew=0.9)
        ax.set_title("measured, o = plate" + (" (SYNTHETIC data)" if basis == "synthetic" else ""))
        figs.panel_label(ax, "G")
        ax2 = axes[1]
        xe = _edges(np.sort(t["width_mm"].unique()))
        ye = _edges(np.sort(t["gap_mm"].unique()))
        ax.set_xlim(xe[0], xe[-1])
        ax.set_ylim(ye[0], ye[-1])
        W, G = np.meshgrid(np.linspace(xe[0], xe[-1], 120), np.linspace(ye[0], ye[-1], 120))
        R = prop.values[0] * (W + G) * 1e-3
        ax2.contourf(W, G, R, levels=np.linspace(min(vmin, R.min()), max(vmax, R.max()), 21), cmap="viridis",
                     vmin=vmin, vmax=vmax)
        cs = ax2.contour(W, G, R, levels=6, colors="w", linewidths=0.5)
        ax2.clabel(cs, fontsize=5, fmt="%.0f")
        ax2.set_title(f"model r = C(w+g), C = {prop.values[0] * 1e-3:.0f} Ω/mm")
        figs.panel_label(ax2, "H")
        for a in axes:
            a.set_xlabel("finger width w (mm)")
            a.set_ylabel("gap g (mm)")
            a.set_aspect("equal")
        cb = fig.colorbar(m, ax=axes, shrink=0.9)
        cb.set_label("resistance (Ω)")
        return fig

    def fig_residuals(result: Result):
        t = result.tables["plate_resistance"]
        s = (t["width_mm"] + t["gap_mm"]).to_numpy()
        fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.8, height=2.4)
        ax = axes[0]
        ax.errorbar(s, t["resistance_ohm"], yerr=t["resistance_stderr_ohm"], fmt="o", color="k", ms=3,
                    label="plates")
        xs = np.linspace(0, s.max() * 1.05, 50)
        ax.plot(xs, prop.values[0] * xs * 1e-3, color="C0", label=f"C(w+g), R²={prop.r2:.3f}")
        ax.plot(xs, aff.values[0] + aff.values[1] * xs * 1e-3, color="C1", ls="--",
                label=f"r0+C(w+g), R²={aff.r2:.3f}")
        ax.plot([s1 * 1e3, s2 * 1e3], [r1, r2], "s", mfc="none", color="C3", ms=6, label="paper: 59, 98 Ω")
        ax.set_xlabel("w + g (mm)")
        ax.set_ylabel("resistance (Ω)")
        ax.set_xlim(0, None)
        ax.set_ylim(0, None)
        ax.legend(fontsize=6)
        ax = axes[1]
        ax.axhline(0, color="0.6", lw=0.7)
        ax.plot(s, prop.residuals, "o", color="C0", ms=3, label="proportional")
        ax.plot(s + 0.004, aff.residuals, "^", color="C1", ms=3, label="affine")
        ax.set_xlabel("w + g (mm)")
        ax.set_ylabel("residual (Ω)")
        ax.legend(fontsize=6)
        return fig

    def fig_iv(result: Result):
        fig, ax = figs.new(width=figs.SINGLE, height=2.5)
        t = result.tables["plate_resistance"].sort_values("resistance_ohm")
        pick = [t.iloc[0]["plate"], t.iloc[len(t) // 2]["plate"], t.iloc[-1]["plate"]]
        for k, plate in enumerate(pick):
            d = df[df["plate"] == plate]
            f = fits[plate]
            ax.plot(d["voltage_v"], d["current_a"] * 1e3, "o", ms=2.5, color=f"C{k}")
            vv = np.linspace(0, d["voltage_v"].max(), 200)
            if p["onset_method"] == "hinge":
                ii = iv_curve(vv, f.params["resistance"], f.params["onset_voltage"], f.params["leak_conductance"])
            else:
                ii = np.clip(vv - f.params["onset_voltage"], 0, None) / f.params["resistance"]
            ax.plot(vv, ii * 1e3, color=f"C{k}", lw=0.9,
                    label=f"plate {plate:g}: {f.params['resistance']:.0f} Ω, onset {f.params['onset_voltage']:.2f} V")
        ax.set_xlabel("voltage (V)")
        ax.set_ylabel("current (mA)")
        ax.legend(fontsize=6)
        return fig

    res.add_figure("fig_s1gh_resistance_maps", fig_maps)
    res.add_figure("plate_resistance_fit_residuals", fig_residuals)
    res.add_figure("plate_iv_examples", fig_iv)
    return res
