"""Text S1 / Fig. S1 G/H: plate resistance from I–V sweeps, and the r = C (w + g) model
(experiment ``plate-resistance``)."""
from __future__ import annotations

import numpy as np
import pandas as pd

from beerepro.engine.spec.data import header_lines
from beerepro.errors import SpecError
from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.quantities import fmt_q, si_of
from beerepro.engine.store.result import Result
from ..physics import plates as pl
from ..plots import text_s1_plates as _figures  # noqa: F401  (registers the figures)

COLUMNS = ("plate", "width_mm", "gap_mm", "voltage_v", "current_a")
#: plausible ranges of a plate sweep: millimetre-scale electrodes, a bench supply's volts and amperes
RANGES = {"width_mm": (0.0, 1e3, "mm"), "gap_mm": (0.0, 1e3, "mm"), "voltage_v": (-1e3, 1e3, "V"),
          "current_a": (-1e2, 1e2, "A")}
IV_POINTS = 200  # points on each example's fitted I–V curve


def _sweeps(df: pd.DataFrame) -> pl.Sweeps:
    # plate ids are labels, kept as written ("A", "02", "7")
    return pl.Sweeps(df["plate"].astype(str).str.strip().to_numpy(), si_of(df["width_mm"].to_numpy(), "mm"),
                     si_of(df["gap_mm"].to_numpy(), "mm"), df["voltage_v"].to_numpy(), df["current_a"].to_numpy())


def _model_rows(name: str, f, fw) -> list[dict]:
    """One row per parameter: the unweighted fit (``value``, ``stderr``: from the scatter about the
    line) and the fit weighted by each plate's standard error (``value_weighted``, ``stderr_weighted``)."""
    rows = []
    for pn, v, se, vw, sew, u in zip(f.names, f.values, f.stderr, fw.values, fw.stderr, f.units):
        rows.append({"model": name, "parameter": pn, "value": v, "stderr": se,
                     "unit": "ohm/mm" if u == "ohm/m" else u, "value_weighted": vw,  # C written in ohm/mm
                     "stderr_weighted": sew})
    rows.append({"model": name, "parameter": "R2", "value": f.r2, "stderr": float("nan"), "unit": "1",
                 "value_weighted": fw.r2, "stderr_weighted": float("nan")})
    rows.append({"model": name, "parameter": "chi2_reduced", "value": float("nan"), "stderr": float("nan"),
                 "unit": "1", "value_weighted": pl.chi2_reduced(fw), "stderr_weighted": float("nan")})
    return rows


def _tables(res: Result, sol: pl.PlateResult) -> None:
    res.add_table("plate_resistance", pd.DataFrame([{
        "plate": f.plate, "width_mm": f.width, "gap_mm": f.gap, "resistance_ohm": f.resistance,
        "resistance_stderr_ohm": f.resistance_stderr, "onset_voltage_v": f.onset_voltage,
        "onset_stderr_v": f.onset_stderr, "n_points": f.fit.n, "r2": f.fit.r2} for f in sol.plates]),
        units={"width_mm": "mm", "gap_mm": "mm"})
    res.add_table("model_fit", pd.DataFrame(_model_rows("proportional", sol.proportional, sol.proportional_weighted)
                                            + _model_rows("affine", sol.affine, sol.affine_weighted)),
                  row_units={c: "unit" for c in ("value", "stderr", "value_weighted", "stderr_weighted")})
    res.add_table("model_residuals", pd.DataFrame({
        "plate": [f.plate for f in sol.plates],
        "pitch_sum_mm": [f.width + f.gap for f in sol.plates],
        "residual_proportional_ohm": sol.proportional.residuals, "residual_affine_ohm": sol.affine.residuals}),
        units={"pitch_sum_mm": "mm"})
    points, curves = [], []
    for f in sol.examples():
        points.append(pd.DataFrame({"plate": f.plate, "voltage_v": f.voltage, "current_a": f.current}))
        vv = np.linspace(0, f.voltage.max(), IV_POINTS)
        curves.append(pd.DataFrame({"plate": f.plate, "voltage_v": vv, "current_a": f.model_current(vv)}))
    res.add_table("iv_examples", pd.concat(points))
    res.add_table("iv_example_fits", pd.concat(curves))


def _data_error(ctx, exc: pl.PlateDataError) -> SpecError:
    """The physics' complaint located at file:line (the reading at fault) and its column."""
    path = ctx.input_path("data")
    where = str(path)
    if exc.row is not None:
        where += f":{len(header_lines(path)) + 2 + exc.row}"
    return SpecError(str(exc), where=where, key=exc.column)


@analysis("plate-resistance", params=pl.PlateParams, inputs={"data": Input(COLUMNS, text=("plate",), ranges=RANGES)})
def plate_resistance(ctx) -> Result:
    """Per-plate resistance (ohmic part, onset handled), then r = C(w+g) and r = r0 + C(w+g)."""
    p: pl.PlateParams = ctx.params
    basis = ctx.basis("data")
    bars = []

    def progress(total):  # a bar (after two seconds, as every sweep's) for a file of thousands of plates
        bars.append(ctx.progress(total, "fit plates"))
        return bars[-1].update

    try:
        sol = pl.solve(p, _sweeps(ctx.data["data"]), None if ctx.nudged else progress)
    except pl.PlateDataError as exc:
        raise _data_error(ctx, exc) from None
    finally:
        for b in bars:
            b.close()
    prop, aff, st, small, design = sol.proportional, sol.affine, sol.stated, sol.small, sol.design
    res = Result()
    _tables(res, sol)
    res.add_text("fit report: proportional", prop.report())
    res.add_text("fit report: affine", aff.report())
    res.add_value("resistance_small", small.resistance, "ohm", basis=basis)
    res.add_value("resistance_small_stderr", small.stderr, "ohm", basis=basis)
    res.add_value("resistance_design", design.resistance, "ohm", basis=basis)
    res.add_value("resistance_design_stderr", design.stderr, "ohm", basis=basis)
    res.add_value("design_over_small", design.resistance / small.resistance - 1.0, "1", basis=basis)
    res.add_value("proportional_C", prop.values[0], "ohm/m", basis=basis)
    res.add_value("proportional_R2", prop.r2, "1", basis=basis)
    res.add_value("affine_r0", aff.values[0], "ohm", basis=basis)
    res.add_value("affine_r0_stderr", aff.stderr[0], "ohm", basis=basis)
    res.add_value("affine_C", aff.values[1], "ohm/m", basis=basis)
    res.add_value("affine_R2", aff.r2, "1", basis=basis)
    res.add_value("proportional_C_stderr", prop.stderr[0], "ohm/m", basis=basis)
    res.add_value("affine_C_stderr", aff.stderr[1], "ohm/m", basis=basis)
    pw, aw = sol.proportional_weighted, sol.affine_weighted
    for name, f, k in (("proportional_C", pw, 0), ("affine_r0", aw, 0), ("affine_C", aw, 1)):
        unit = f.units[k]
        res.add_value(f"{name}_weighted", f.values[k], unit, basis=basis,
                      description="weighted by each plate's standard error")
        res.add_value(f"{name}_weighted_stderr", f.stderr[k], unit, basis=basis,
                      description="from the plates' standard errors, not rescaled by the scatter")
    res.add_value("proportional_chi2_reduced", pl.chi2_reduced(pw), "1", basis=basis,
                  description="chi²/dof of the weighted r = C(w+g): near 1 if it fits within the plates' errors")
    res.add_value("affine_chi2_reduced", pl.chi2_reduced(aw), "1", basis=basis,
                  description="chi²/dof of the weighted r = r0 + C(w+g)")
    # from the paper's two stated numbers only
    res.add_value("paper_design_over_small", st.design_over_small, "1", description="98/59 - 1")
    res.add_value("proportional_model_ratio", st.proportional_ratio, "1",
                  description="r(design)/r(small) under r = C(w+g)")
    res.add_value("proportional_best_worst_error", st.proportional_worst_error, "1",
                  description="worst relative miss of the least-squares C through the two stated values")
    res.add_value("paper_affine_r0", st.affine_r0, "ohm", description="r0 of r0 + C(w+g) through both stated values")
    res.add_value("paper_affine_C", st.affine_C, "ohm/m")
    r1, r2 = p.stated_resistance_small, p.stated_resistance_design
    res.notes.append(
        f"Under r = C(w+g) doubling w and g doubles r, so 59 Ω at 0.1 mm would give {2 * r1:.0f} Ω at 0.2 mm; "
        f"the paper states {r2:g} Ω. The best single C misses one of them by "
        f"{100 * st.proportional_worst_error:.1f} %. "
        f"r0 + C(w+g) through both gives r0 = {st.affine_r0:.1f} Ω, C = {fmt_q(st.affine_C, 'ohm/mm', '.0f')}.")
    res.notes.append(f"Per-plate fits ({p.onset_method}): R at w=g={fmt_q(p.small_pitch, 'mm')} = "
                     f"{small.resistance:.1f} ± {small.stderr:.1f} Ω ({small.how}); at {fmt_q(p.design_pitch, 'mm')} = "
                     f"{design.resistance:.1f} ± {design.stderr:.1f} Ω ({design.how}). Proportional R² = "
                     f"{prop.r2:.3f}, affine R² = {aff.r2:.3f}, r0 = {aff.values[0]:.1f} ± {aff.stderr[0]:.1f} Ω "
                     f"(unweighted: errors from the scatter about the line). Weighted by each plate's standard "
                     f"error: r0 = {aw.values[0]:.1f} ± {aw.stderr[0]:.1f} Ω, C = {fmt_q(aw.values[1], 'ohm/mm', '.0f', bare=True)} ± "
                     f"{fmt_q(aw.stderr[1], 'ohm/mm', '.0f')}, χ²/dof = {pl.chi2_reduced(aw):.2f} (affine) and "
                     f"{pl.chi2_reduced(pw):.1f} (proportional).")
    res.explain("resistance_small", f"fitted {small.resistance:.1f} ± {small.stderr:.1f} Ω ({small.how}).")
    res.explain("resistance_design", f"fitted {design.resistance:.1f} ± {design.stderr:.1f} Ω ({design.how}).")
    return res
