"""scenarios.py: the experiments' runs from RobotParams + RunSettings (short, numpy route)."""
import numpy as np
import pytest

from beerepro.physics.dynamics import RobotParams, scenarios
from beerepro.physics.dynamics.scenarios import RunSettings

P = RobotParams(frequency=20.0, strips=4, wing_added_mass=1.0)
S = RunSettings(duration=0.1, steady_periods=2, samples_per_period=20, backend="numpy")


@pytest.mark.slow
def test_run_starts_from_the_initial_attitude():
    sim = scenarios.run(P, RunSettings(duration=0.02, initial_pitch=0.1, initial_roll=-0.05, backend="numpy"))
    assert sim.q[0, 3] == pytest.approx(-0.05) and sim.q[0, 4] == pytest.approx(0.1)
    assert sim.method == "RK45"


@pytest.mark.slow
def test_sweep_point_row_follows_the_trajectory():
    row = scenarios.sweep_point(P, S)
    sim = scenarios.run(P, S)
    m = sim.t >= sim.t_end - 2 / 20 - 1e-12
    assert row["frequency_hz"] == 20.0 and row["status"] == "ok"
    assert row["stroke_amplitude"] == pytest.approx(0.5 * np.ptp(sim.q[m, 6]))  # SI: rad
    assert row["rhs_evaluations"] == sim.nfev


@pytest.mark.slow
def test_hover_reports_an_incomplete_run():
    h = scenarios.hover(RobotParams(fluid_density=1.2, frequency=265.0, strips=4),
                   RunSettings(duration=1.5 / 265, steady_periods=2, samples_per_period=20, backend="numpy"))
    assert not h.complete and np.isnan(h.mean_lift)
    assert h.weight == pytest.approx(175e-6 * 9.8, rel=1e-3)


@pytest.mark.slow
def test_swim_net_weight_and_printed_checks():
    r = scenarios.swim(P, S, np.random.default_rng(6))
    assert r.net_weight == pytest.approx((P.total_mass - 1000.0 * P.displaced_volume) * 9.8)
    assert r.wing_force.shape == (r.sim.t.size, 3)
    assert r.mean_wing_vertical_force is not None
    assert r.printed["eq12_corrected_skew"] and not r.printed["eq12_printed_skew"]
