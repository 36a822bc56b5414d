"""Least-squares helpers against closed forms and known answers."""
import numpy as np
import pytest

from beerepro.physics import fitting
from beerepro.physics.electrolysis import iv_curve


def test_linear_lstsq_exact_line_and_stderr_formula():
    x = np.array([0.0, 1.0, 2.0, 3.0])
    y = np.array([1.0, 3.1, 4.9, 7.0])
    f = fitting.linear_lstsq(np.column_stack([np.ones(4), x]), y, ["a", "b"], "line")
    # hand: xbar=1.5, Sxx=5, Sxy = sum (x-1.5)(y-ybar); ybar=4; Sxy = (-1.5)(-3)+(-.5)(-.9)+(.5)(.9)+(1.5)(3)=9.9
    assert f.params["b"] == pytest.approx(9.9 / 5)
    assert f.params["a"] == pytest.approx(4.0 - 1.98 * 1.5)
    resid = y - (f.params["a"] + f.params["b"] * x)
    s2 = resid @ resid / 2
    assert f.stderr_of("b") == pytest.approx(np.sqrt(s2 / 5))
    assert 0.99 < f.r2 <= 1.0
    assert "R-squared" in f.report() and f.summary()["dof"] == 2


def test_proportional_r2_can_be_negative():
    # data with a big intercept: a line through the origin does worse than the mean
    x = np.array([1.0, 2.0, 3.0])
    y = np.array([10.0, 10.5, 11.0])
    f = fitting.linear_lstsq(x[:, None], y, ["C"], "prop")
    assert f.r2 < 0.5


def test_hinge_fit_recovers_resistance_and_onset():
    rng = np.random.default_rng(3)
    v = np.arange(0, 10.01, 0.5)
    i = iv_curve(v, 98.0, 1.8, 1e-5) + rng.normal(0, 2e-4, v.size)
    f = fitting.fit_iv_hinge(v, i)
    r, se = f.params["resistance"], f.stderr_of("resistance")
    assert abs(r - 98.0) < 4 * se
    assert se < 3.0
    assert abs(f.params["onset_voltage"] - 1.8) < 0.2


def test_hinge_beats_naive_line_through_all_points():
    v = np.arange(0, 10.01, 0.5)
    i = iv_curve(v, 60.0, 2.0)
    naive = 1.0 / np.polyfit(v, i, 1)[0]
    assert naive > 64  # a line through the flat part is too shallow
    assert fitting.fit_iv_hinge(v, i).params["resistance"] == pytest.approx(60.0, rel=1e-6)


def test_linear_above_on_exact_data():
    v = np.arange(0, 10.01, 0.5)
    i = iv_curve(v, 59.0, 1.6)
    f = fitting.fit_iv_linear_above(v, i, 3.0)
    assert f.params["resistance"] == pytest.approx(59.0)
    assert f.params["onset_voltage"] == pytest.approx(1.6)


def test_bad_sweeps_raise():
    with pytest.raises(ValueError):
        fitting.fit_iv_hinge([0, 1, 2], [0, 0, 0])
    with pytest.raises(ValueError, match="does not rise"):
        fitting.fit_iv_hinge(np.arange(8.0), -np.arange(8.0))
    with pytest.raises(ValueError, match="fewer than 3"):
        fitting.fit_iv_linear_above(np.arange(5.0), np.arange(5.0), 3.5)
