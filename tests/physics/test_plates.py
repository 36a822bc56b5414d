"""Text S1 plate resistance (physics.plates) worked by hand."""
import dataclasses
import math

import numpy as np
import pytest

from beerepro.physics import plates as pl
from beerepro.physics.electrolysis import iv_curve


def _params(**kw):
    base = dict(onset_method="hinge", ohmic_min_voltage=3.0, stated_resistance_small=59.0,
                stated_resistance_design=98.0, small_pitch=0.1e-3, design_pitch=0.2e-3)
    base.update(kw)
    return pl.PlateParams(**base)


def test_stated_pair_by_hand():
    st = pl.stated_models(_params())
    assert st.design_over_small == pytest.approx(98 / 59 - 1)
    assert st.proportional_ratio == pytest.approx(2.0)  # r = C(w+g) doubles with the pitch
    # the line through (0.2 mm, 59) and (0.4 mm, 98): C = 39 / 0.2 mm = 195 Ω/mm, r0 = 59 - 39 = 20 Ω
    assert st.affine_C == pytest.approx(195e3)
    assert st.affine_r0 == pytest.approx(20.0)
    c = (0.2e-3 * 59 + 0.4e-3 * 98) / (0.2e-3 ** 2 + 0.4e-3 ** 2)
    assert st.proportional_best_C == pytest.approx(c)
    assert st.proportional_worst_error == pytest.approx(max(abs(c * 0.2e-3 - 59) / 59, abs(c * 0.4e-3 - 98) / 98))


def _sweeps(pitches, r0=20.0, c=195e3, onset=1.8):
    v = np.arange(0.0, 10.01, 0.5)
    rows = []
    for k, (w, g) in enumerate(pitches, start=1):
        r = r0 + c * (w + g)
        rows += [(k, w, g, vi, ii) for vi, ii in zip(v, iv_curve(v, r, onset, 1e-5))]
    a = np.array(rows, dtype=float)
    return pl.Sweeps(a[:, 0].astype(int), a[:, 1], a[:, 2], a[:, 3], a[:, 4])


def test_solve_recovers_an_exact_affine_law():
    data = _sweeps([(0.1e-3, 0.1e-3), (0.2e-3, 0.2e-3), (0.3e-3, 0.1e-3), (0.1e-3, 0.3e-3)])
    sol = pl.solve(_params(), data)
    assert [f.plate for f in sol.plates] == [1, 2, 3, 4]
    assert [f.resistance for f in sol.plates] == pytest.approx([59.0, 98.0, 98.0, 98.0], rel=1e-6)
    assert sol.affine.values == pytest.approx([20.0, 195e3], rel=1e-5)
    assert sol.small.how == "measured plate"
    assert sol.small.resistance == pytest.approx(59.0, rel=1e-6)
    assert sol.small.stderr == sol.plates[0].resistance_stderr
    assert sol.design.how == "measured plate"
    lo, mid, hi = sol.examples()
    assert lo.plate == 1 and hi.resistance == max(f.resistance for f in sol.plates)
    v = np.linspace(0, 10, 11)
    assert lo.model_current(v) == pytest.approx(iv_curve(v, 59.0, 1.8, 1e-5), rel=1e-5, abs=1e-9)


def test_a_pitch_without_a_plate_uses_the_affine_model():
    data = _sweeps([(0.15e-3, 0.15e-3), (0.2e-3, 0.2e-3), (0.3e-3, 0.1e-3)])
    sol = pl.solve(_params(), data)
    assert sol.small.how == "affine model" and math.isnan(sol.small.stderr)
    assert sol.small.resistance == pytest.approx(20.0 + 195e3 * 0.2e-3, rel=1e-5)


def test_linear_above_fits_only_the_ohmic_part():
    data = _sweeps([(0.1e-3, 0.1e-3), (0.2e-3, 0.2e-3), (0.3e-3, 0.3e-3)], onset=1.8)
    sol = pl.solve(_params(onset_method="linear-above"), data)
    # the 10 µS leak tilts the line a little; the ohmic slope dominates
    assert sol.small.resistance == pytest.approx(59.0, rel=2e-3)


def test_bad_sweeps_name_the_column():
    data = _sweeps([(0.1e-3, 0.1e-3), (0.2e-3, 0.2e-3)])
    with pytest.raises(pl.PlateDataError, match="at least 3 plates") as e:
        pl.solve(_params(), data)
    assert e.value.column == "plate"
    flat = pl.Sweeps(np.ones(5, int), np.full(5, 1e-4), np.full(5, 1e-4), np.arange(5.0), np.zeros(5))
    with pytest.raises(pl.PlateDataError, match="plate 1") as e:
        pl.solve(_params(), flat)
    assert e.value.column == "current_a"
    mixed = pl.Sweeps(np.ones(4, int), np.array([1e-4, 1e-4, 2e-4, 2e-4]), np.full(4, 1e-4), np.arange(4.0),
                      np.arange(4.0))
    with pytest.raises(pl.PlateDataError, match="more than one width") as e:
        pl.solve(_params(), mixed)
    assert e.value.column == "plate"


def test_weighted_fit_by_hand():
    # a weighted mean: y = (1, 3) with σ = (1, 2): β = (1/1 + 3/4) / (1 + 1/4) = 1.4, SE = 1/√1.25
    f = pl.weighted_lstsq(np.ones((2, 1)), np.array([1.0, 3.0]), np.array([1.0, 2.0]), ["m"], "mean")
    assert f.values[0] == pytest.approx(1.4)
    assert f.stderr[0] == pytest.approx(1 / math.sqrt(1.25))
    assert f.rss == pytest.approx(0.4 ** 2 + (1.6 / 2) ** 2)  # χ²
    assert pl.chi2_reduced(f) == pytest.approx(0.8)
    # equal errors: the ordinary least-squares line, with SE = σ √diag((XᵀX)⁻¹) whatever the scatter
    x = np.array([0.0, 1.0, 2.0, 3.0])
    X, y = np.column_stack([np.ones(4), x]), np.array([1.0, 2.9, 5.2, 6.8])
    ols = pl.fitting.linear_lstsq(X, y, ["a", "b"], "ols")
    w = pl.weighted_lstsq(X, y, np.full(4, 0.5), ["a", "b"], "wls")
    assert w.values == pytest.approx(ols.values)
    assert w.stderr == pytest.approx(0.5 * np.sqrt(np.diag(np.linalg.inv(X.T @ X))))
    assert w.r2 == pytest.approx(ols.r2)


def test_solve_reports_weighted_and_unweighted_models():
    data = _sweeps([(0.1e-3, 0.1e-3), (0.2e-3, 0.2e-3), (0.3e-3, 0.1e-3), (0.1e-3, 0.3e-3), (0.3e-3, 0.3e-3)])
    sol = pl.solve(_params(), data)
    assert sol.affine_weighted.values == pytest.approx([20.0, 195e3], rel=1e-5)
    assert sol.proportional_weighted.names == ["C"] and sol.affine_weighted.units == ["ohm", "ohm/m"]
    # a precise plate pulls the weighted line onto it: plate 5 reads 10 Ω high with a 1 mΩ error, the others ±1 Ω
    fits = []
    for k, f in enumerate(sol.plates):
        values, stderr = f.fit.values.copy(), np.ones(3)
        if k == 4:
            values[0] += 10.0
            stderr[0] = 1e-3
        fits.append(pl.PlateFit(f.plate, f.width, f.gap, dataclasses.replace(f.fit, values=values, stderr=stderr),
                                f.voltage, f.current))
    _, aff, _, aff_w = pl.fit_models(tuple(fits))
    s5, r5 = 0.6e-3, fits[4].resistance
    assert abs(aff_w.values[0] + aff_w.values[1] * s5 - r5) < 0.01
    assert abs(aff.values[0] + aff.values[1] * s5 - r5) > 1.0


def test_bad_geometry_and_sweeps_name_column_and_row():
    good = _sweeps([(0.1e-3, 0.1e-3), (0.2e-3, 0.2e-3), (0.3e-3, 0.1e-3)])
    n = len(good.voltage) // 3
    gap = good.gap.copy()
    gap[n:2 * n] = 0.0
    with pytest.raises(pl.PlateDataError, match="positive") as e:
        pl.solve(_params(), pl.Sweeps(good.plate, good.width, gap, good.voltage, good.current))
    assert (e.value.column, e.value.row) == ("gap_mm", n)
    same = np.full_like(good.width, 0.1e-3)
    with pytest.raises(pl.PlateDataError, match="two different w"):
        pl.solve(_params(), pl.Sweeps(good.plate, same, same, good.voltage, good.current))
    v = good.voltage.copy()
    v[2 * n:] = 4.0
    with pytest.raises(pl.PlateDataError, match="plate 3: 1 distinct voltage") as e:
        pl.solve(_params(), pl.Sweeps(good.plate, good.width, good.gap, v, good.current))
    assert (e.value.column, e.value.row) == ("voltage_v", 2 * n)


def test_plate_labels_are_kept_in_order_of_appearance():
    d = _sweeps([(0.1e-3, 0.1e-3), (0.2e-3, 0.2e-3), (0.3e-3, 0.1e-3)])
    labels = np.array(["b", "10", "2"])[d.plate - 1]
    sol = pl.solve(_params(), pl.Sweeps(labels, d.width, d.gap, d.voltage, d.current))
    assert [f.plate for f in sol.plates] == ["b", "10", "2"]


def test_rows_are_grouped_by_plate_in_first_appearance_and_file_order():
    from beerepro.physics.plates import _rows_by_label

    got = _rows_by_label(np.array(["b", "a", "b", "c", "a"], dtype=object))
    assert [(k, list(r)) for k, r in got] == [("b", [0, 2]), ("a", [1, 4]), ("c", [3])]
    got = _rows_by_label(np.array([3, 3, 1, 2, 1, 3]))
    assert [(int(k), list(r)) for k, r in got] == [(3, [0, 1, 5]), (1, [2, 4]), (2, [3])]
