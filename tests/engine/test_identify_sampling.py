"""beerepro.engine.fragility.sampling as the identification uses it: Latin hypercube, unit cube, coverage, RBD-FAST."""
import numpy as np
import pytest

from beerepro.engine.fragility import sampling as smp

RANGES = [smp.Range("a", 2.0, 4.0, 3.0), smp.Range("b", -1.0, 1.0, 0.0), smp.Range("c", 10.0, 10.5, 10.0)]


def test_lhs_puts_one_point_in_every_stratum_of_every_range():
    n = 16
    x = smp.latin_hypercube(RANGES, n, seed=3)
    assert x.shape == (n, 3)
    u = smp.to_unit(x, RANGES)
    assert np.all((u >= 0) & (u < 1))
    for j in range(3):
        assert sorted(np.floor(u[:, j] * n).astype(int)) == list(range(n))


def test_lhs_is_seeded():
    assert np.array_equal(smp.latin_hypercube(RANGES, 8, 1), smp.latin_hypercube(RANGES, 8, 1))
    assert not np.array_equal(smp.latin_hypercube(RANGES, 8, 1), smp.latin_hypercube(RANGES, 8, 2))


def test_unit_round_trip_and_bad_ranges():
    x = smp.latin_hypercube(RANGES, 5, 0)
    assert np.allclose(smp.from_unit(smp.to_unit(x, RANGES), RANGES), x)
    with pytest.raises(ValueError):
        smp.Range("a", 1.0, 0.0, 0.5)
    with pytest.raises(ValueError):
        smp.Range("a", 0.0, float("inf"), 0.0)


def test_largest_gap_by_hand():
    # points 0.2 and 0.5 leave [0, 0.2], [0.2, 0.5], [0.5, 1]: the widest is 0.5
    assert smp.largest_gap(np.array([[0.2], [0.5]])) == pytest.approx(0.5)
    # the worst column counts
    assert smp.largest_gap(np.array([[0.5, 0.1], [0.5, 0.2]])) == pytest.approx(0.8)
    # a Latin hypercube of n points leaves no gap wider than 2/n
    assert smp.largest_gap(smp.to_unit(smp.latin_hypercube(RANGES, 50, 4), RANGES)) <= 2 / 50


def _linear(x):
    # y = 4 a' + b' on the unit-scaled inputs: Var shares 16/17 and 1/17, c has none
    u = smp.to_unit(x, RANGES)
    return 4 * u[:, 0] + u[:, 1]


def test_rbd_fast_on_a_linear_model_from_lhs_samples():
    x = smp.latin_hypercube(RANGES, 600, 5)
    s = smp.rbd_fast_indices(RANGES, x, _linear(x), seed=1)
    assert s["S1"][0] == pytest.approx(16 / 17, abs=0.06)
    assert s["S1"][1] == pytest.approx(1 / 17, abs=0.04)
    assert abs(s["S1"][2]) < 0.04


def test_rbd_fast_with_too_few_finite_rows_gives_nan():
    x = smp.latin_hypercube(RANGES, 4, 5)
    y = np.array([1.0, np.nan, np.nan, 2.0])
    assert np.all(np.isnan(smp.rbd_fast_indices(RANGES, x, y, seed=1)["S1"]))


def test_rbd_fast_refuses_samples_too_small_for_its_harmonics():
    x = smp.latin_hypercube(RANGES, 20, 5)  # 20 rows <= 2 x 10 harmonics: the estimate would say 1 for everything
    assert np.all(np.isnan(smp.rbd_fast_indices(RANGES, x, _linear(x), seed=1)["S1"]))
    x = smp.latin_hypercube(RANGES, 60, 5)
    assert np.all(np.isfinite(smp.rbd_fast_indices(RANGES, x, _linear(x), seed=1)["S1"]))
