"""Text S1 / Fig. S1 G/H: plate resistance from I–V sweeps, and the r = C (w + g) model
(experiment ``plate-resistance``)."""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..engine.errors import SpecError
from ..engine.registry import Input, analysis
from ..engine.result import Result
from ..physics import plates as pl
from ..plots import text_s1_plates as _figures  # noqa: F401  (registers the figures)

COLUMNS = ("plate", "width_mm", "gap_mm", "voltage_v", "current_a")
IV_POINTS = 200  # points on each example's fitted I–V curve


def _sweeps(df: pd.DataFrame) -> pl.Sweeps:
    return pl.Sweeps(df["plate"].to_numpy(), df["width_mm"].to_numpy() * 1e-3, df["gap_mm"].to_numpy() * 1e-3,
                     df["voltage_v"].to_numpy(), df["current_a"].to_numpy())


def _model_rows(name: str, f) -> list[dict]:
    rows = []
    for pn, v, se, u in zip(f.names, f.values, f.stderr, f.units):
        scale = 1e-3 if u == "ohm/m" else 1.0  # report C in ohm/mm
        rows.append({"model": name, "parameter": pn, "value": v * scale, "stderr": se * scale,
                     "unit": "ohm/mm" if u == "ohm/m" else u})
    rows.append({"model": name, "parameter": "R2", "value": f.r2, "stderr": float("nan"), "unit": "1"})
    return rows


def _tables(res: Result, sol: pl.PlateResult) -> None:
    res.add_table("plate_resistance", pd.DataFrame([{
        "plate": f.plate, "width_mm": f.width * 1e3, "gap_mm": f.gap * 1e3, "resistance_ohm": f.resistance,
        "resistance_stderr_ohm": f.resistance_stderr, "onset_voltage_v": f.onset_voltage,
        "onset_stderr_v": f.onset_stderr, "n_points": f.fit.n, "r2": f.fit.r2} for f in sol.plates]))
    res.add_table("model_fit", pd.DataFrame(_model_rows("proportional", sol.proportional)
                                            + _model_rows("affine", sol.affine)))
    res.add_table("model_residuals", pd.DataFrame({
        "plate": [f.plate for f in sol.plates],
        "pitch_sum_mm": [(f.width + f.gap) * 1e3 for f in sol.plates],
        "residual_proportional_ohm": sol.proportional.residuals, "residual_affine_ohm": sol.affine.residuals}))
    points, curves = [], []
    for f in sol.examples():
        points.append(pd.DataFrame({"plate": f.plate, "voltage_v": f.voltage, "current_a": f.current}))
        vv = np.linspace(0, f.voltage.max(), IV_POINTS)
        curves.append(pd.DataFrame({"plate": f.plate, "voltage_v": vv, "current_a": f.model_current(vv)}))
    res.add_table("iv_examples", pd.concat(points))
    res.add_table("iv_example_fits", pd.concat(curves))


@analysis("plate-resistance", params=pl.PlateParams, inputs={"data": Input(COLUMNS)})
def plate_resistance(ctx) -> Result:
    """Per-plate resistance (ohmic part, onset handled), then r = C(w+g) and r = r0 + C(w+g)."""
    p: pl.PlateParams = ctx.params
    basis = ctx.basis("data")
    try:
        sol = pl.solve(p, _sweeps(ctx.data["data"]))
    except pl.PlateDataError as exc:
        raise SpecError(str(exc), where=str(ctx.input_path("data")), key=exc.column) from None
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
        f"r0 + C(w+g) through both gives r0 = {st.affine_r0:.1f} Ω, C = {st.affine_C * 1e-3:.0f} Ω/mm.")
    res.notes.append(f"Per-plate fits ({p.onset_method}): R at w=g={p.small_pitch * 1e3:g} mm = "
                     f"{small.resistance:.1f} ± {small.stderr:.1f} Ω ({small.how}); at {p.design_pitch * 1e3:g} mm = "
                     f"{design.resistance:.1f} ± {design.stderr:.1f} Ω ({design.how}). Proportional R² = "
                     f"{prop.r2:.3f}, affine R² = {aff.r2:.3f}, r0 = {aff.values[0]:.1f} ± {aff.stderr[0]:.1f} Ω.")
    res.note_claim("s1-r59", f"fitted {small.resistance:.1f} ± {small.stderr:.1f} Ω ({small.how}).")
    res.note_claim("s1-r98", f"fitted {design.resistance:.1f} ± {design.stderr:.1f} Ω ({design.how}).")
    return res
