"""Numerical resolution of the simulator and free-fall solver outputs: every
solver value carries an error estimate from a tighter rerun, and a check whose margin is within it
is flat (supports neither side), never decided by the sign of noise."""
import math

import numpy as np
import pandas as pd
import pytest

import beerepro
from beerepro.analyses import resolution as rz
from beerepro.analyses.text_s5_sweep import SweepParams, _trends
from beerepro.engine.claims.claims import within_resolution
from beerepro.engine.spec.schema import ClaimEntry
from beerepro.physics.stability import freefall as ff


def _row(pitch=10.0, roll=0.0, speed=0.02, amp=5.0, bias=0.1, f=9.0, status="ok"):
    """A summary row as the physics gives it (SI), its angles given here in degrees."""
    r = math.radians
    return {"frequency_hz": f, "max_abs_pitch": r(pitch), "max_abs_roll": r(roll), "pitch_amplitude": r(amp),
            "pitch_bias": r(bias), "mean_ascent_speed_mps": speed, "status": status}


def test_error_and_margin_by_hand():
    assert rz.error(1.0, 1.1, 1e-5) == pytest.approx(0.1 + 1.1e-5)
    assert math.isnan(rz.error(float("nan"), 1.0, 1e-5))
    assert rz.margin(1.0, 0.0, 0.5) == "above" and rz.margin(-1.0, 0.0, 0.5) == "below"
    assert rz.margin(0.3, 0.0, 0.5) == "flat"
    assert rz.margin(1.0, 0.0, float("nan")) == "flat"  # no estimate: nothing is settled


def test_a_plunge_needs_both_parts():
    res = {"max_abs_pitch": math.radians(0.01), "max_abs_roll": 1e-17, "mean_ascent_speed_mps": 1e-4}
    sinks_upright = rz.conditions(_row(speed=-0.1), res, True)
    assert rz.plunges(sinks_upright)[0] == 0.0
    tipped_and_sinking = rz.conditions(_row(pitch=95.0, speed=-0.1), res, True)
    assert rz.plunges(tipped_and_sinking)[0] == 1.0
    assert rz.plunges(rz.conditions(_row(pitch=95.0, speed=0.1), res, True))[0] == 0.0  # tips but rises
    stopped = rz.conditions(_row(pitch=90.0, speed=-0.1), res, False)
    assert rz.plunges(stopped, tipped_over=True)[0] == 1.0  # the run stopped because it tipped over
    assert math.isnan(rz.plunges(rz.conditions(_row(pitch=95.0, speed=-5e-5), res, True))[0])  # sinking flat


def test_conditions_flat_when_the_ascent_is_within_resolution():
    res = {"max_abs_pitch": math.radians(0.01), "max_abs_roll": 1e-17, "mean_ascent_speed_mps": 1e-4}
    c = rz.conditions(_row(speed=5e-5), res, True)
    assert (c.upright, c.rising, c.stable) == ("holds", "flat", "flat")
    assert rz.flat_sentence(c).startswith("Flat")
    # the same speed with a tighter resolution rises, and a clearly sinking run fails
    assert rz.conditions(_row(speed=5e-5), {**res, "mean_ascent_speed_mps": 1e-5}, True).stable == "holds"
    assert rz.conditions(_row(speed=-0.1), res, True).stable == "fails"
    # a max pitch within resolution of 90° is flat, not upright
    assert rz.conditions(_row(pitch=89.995), res, True).upright == "flat"
    assert rz.conditions(_row(), res, False).stable == "fails"  # an incomplete run is not stable


def _sweep(amps, speeds):
    f = np.arange(3.0, 3.0 + len(amps))
    return pd.DataFrame([_row(amp=a, speed=v, f=fi) for a, v, fi in zip(amps, speeds, f)])


def test_sweep_trends_flat_steps_do_not_fall():
    p = SweepParams.__new__(SweepParams)  # only the three frequencies are read
    object.__setattr__(p, "low_frequency", 5.0)
    object.__setattr__(p, "high_frequency", 7.0)
    object.__setattr__(p, "resonant_frequency", 6.0)
    amps = [10.0, 9.0, 8.999, 7.0, 6.0]  # one step of 1e-3°, below the 0.01° resolution
    t = _sweep(amps, [0.01, 0.01, -0.1, 1e-6, 0.04])  # at 3, 4, 5, 6, 7 Hz
    res = {"max_abs_pitch": math.radians(0.01), "max_abs_roll": 1e-17, "pitch_amplitude": math.radians(0.01),
           "pitch_bias": math.radians(0.001), "mean_ascent_speed_mps": 1e-5}
    fine = {f: res for f in (5.0, 6.0, 7.0)}
    values, notes = _trends(t, p, fine)
    assert values["amplitude_falls_with_frequency"][0] == 0.0
    assert "1 are flat" in notes["amplitude_falls_with_frequency"]
    # 6 Hz rises by 1e-6 m/s, within its 1e-5 m/s resolution: flat, so neither stable nor settled unstable
    assert values["resonant_stable"][0] == 0.0 and "Flat" in notes["resonant_stable"]
    # 5 Hz sinks at 10 cm/s but stays upright: half of Movie S5's plunge, so no plunge
    assert values["low_frequency_plunges"][0] == 0.0 and "tips over: no; sinks: yes" in notes["low_frequency_plunges"]
    assert values["high_frequency_stable"][0] == 1.0
    assert values["resonant_pitch_amplitude"][2] == pytest.approx(math.radians(0.01))
    # with no resolution (the engine's nudged reruns) the same table reads as before
    zero = {f: dict.fromkeys(res, 0.0) for f in fine}
    v0, _ = _trends(t, p, zero)
    assert v0["amplitude_falls_with_frequency"][0] == 1.0 and v0["resonant_stable"][0] == 1.0


def test_engine_flat_against_a_bound():
    c = ClaimEntry(id="c", claim="x", where="y", paper_value=[0, 5], computed="v", unit="deg",
                   tolerance={"abs": 0})
    assert within_resolution(c, 4.99, 0.05) and within_resolution(c, 5.01, 0.05)
    assert not within_resolution(c, 4.0, 0.05) and not within_resolution(c, 10.8, 0.02)
    assert not within_resolution(c, 4.99, "")  # no estimate: the plain check decides


def test_hover_resolution_is_positive_and_small(shipped_run):
    out = shipped_run("hover")
    v = out.result.values
    for name in ("stroke_amplitude", "hinge_pitch_amplitude", "mean_lift", "lift_to_weight"):
        r = v[name].resolution
        assert 0 < r < 1e-2 * abs(v[name].value), name
    c = out.claims.set_index("claim_id").loc["movie-s1-lift-carries-weight"]
    assert "±" in c["note"] and c["evidence"].startswith("mean_lift=")


@pytest.mark.slow
def test_freefall_resolution_is_positive_small_and_bounds_the_checks():
    p = ff.FreefallParams(inertia=8e-9, drag_coefficient=1.2e-4, moment_arm=5e-3, rotational_damping=3e-10,
                          descent_speed=4.8, gravity=9.8, initial_pitch=math.radians(10),
                          initial_pitch_rate=math.radians(1000), duration=1.5, eq57_decay_times=0.5, n_points=200)
    sol = ff.solve(p)
    r = ff.resolve(p, sol)
    assert 0 < r.decay_rate_fitted < 1e-3 * sol.decay_rate_fitted
    assert 0 < r.attenuation_in_window < 1e-6 * sol.attenuation_in_window
    assert 0 < r.eq57_max_error < 1e-6 and 0 < r.eq56_relative_error
    V = sol.traces.lyapunov
    assert r.lyapunov.shape == V.shape and np.all(r.lyapunov > 0) and r.lyapunov.max() < 1e-8 * V.max()
    # a rise of V smaller than its resolution is flat; one larger rises
    steps = r.steps("lyapunov")
    assert rz.classify([0.5 * steps[0], 2 * steps[0]], [steps[0], steps[0]]) == ["flat", "rises"]


def test_stability_map_borderline_points_are_its_resolution():
    grid = {"sweep.frequency": [4, 9], "sweep.stroke_amplitude": ["20 deg", "40 deg"]}
    out = beerepro.run("stability-map", grid, write=False)
    assert out.result.values["stable_fraction"].resolution == 0  # every point far from 90°
    t = out.tables["stability_map"]  # as written: max |θ| in degrees, rounded to 1e-7°
    edge = float(t["max_abs_pitch_deg"].iloc[0])  # put the criterion on one point's max |θ|
    out2 = beerepro.run("stability-map", {**grid, "max_pitch": f"{edge} deg"}, write=False)
    assert out2.result.values["stable_fraction"].resolution == pytest.approx(1 / len(t))
    assert any("not resolved" in n for n in out2.result.notes)


def test_a_runs_spread_under_a_tiny_drive_change_is_part_of_its_resolution():
    """Where the motion is chaotic, the last digits of the drive move a number by more than the solver's
    error: the resolution is the larger of the two, and a number that cannot be rerun is not known."""
    coarse, fine = {"pitch_amplitude": 0.1, "mean_ascent_speed_mps": 0.02}, {"pitch_amplitude": 0.1001,
                                                                            "mean_ascent_speed_mps": 0.02}
    calm = {"pitch_amplitude": 0.1000001, "mean_ascent_speed_mps": 0.02}
    wild = {"pitch_amplitude": 0.13, "mean_ascent_speed_mps": float("nan")}
    step = rz.row_resolution(coarse, fine, 1e-5)
    assert rz.row_resolution(coarse, fine, 1e-5, calm) == step  # a calm run: the solver's error decides
    r = rz.row_resolution(coarse, fine, 1e-5, wild)
    assert r["pitch_amplitude"] == pytest.approx(0.03) and math.isnan(r["mean_ascent_speed_mps"])
    from beerepro.physics.dynamics import RobotParams

    P = RobotParams()
    assert rz.perturbed(P).actuator_amplitude == P.actuator_amplitude * (1 + rz.PERTURBATION)
