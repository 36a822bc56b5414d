"""Text S1 plate resistance (physics.plates) worked by hand."""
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
