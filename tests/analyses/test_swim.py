"""The swim, swim-sweep and hover analyses on short runs (the full 2 s run lives in the benchmark)."""
import numpy as np
import pytest

import beerepro
from beerepro.physics.dynamics.scenarios import run_point
from beerepro.errors import SpecError

FAST = {"duration": "0.1 s", "frequency": "20 Hz", "strips": 4, "steady_periods": 2, "samples_per_period": 20,
        "backend": "numpy"}
#: the written columns (the physics returns the angles in rad, named without _deg; the tables write degrees)
SUMMARY_COLUMNS = ["max_abs_pitch_deg", "max_abs_roll_deg", "pitch_amplitude_deg", "pitch_bias_deg",
                   "mean_ascent_speed_mps", "stable"]
TRAJ = ["t_s", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg", "stroke_right_deg", "pitch_right_deg",
        "stroke_left_deg", "pitch_left_deg"]


@pytest.mark.slow
def test_swim_tables_values_and_claims():
    out = beerepro.run("swim", params=FAST, write=False)
    tr, sm = out.tables["trajectory"], out.tables["summary"]
    assert list(tr.columns) == TRAJ
    assert list(sm.columns) == SUMMARY_COLUMNS
    assert tr["t_s"].iloc[-1] == pytest.approx(0.1)
    assert np.all(np.isfinite(tr.to_numpy(float)))
    # symmetric robot, symmetric drive: no roll, no yaw, no sideways drift; mirrored wings
    assert np.abs(tr[["roll_deg", "yaw_deg"]].to_numpy()).max() < 1e-8
    assert np.abs(tr["y_m"]).max() < 1e-12
    assert np.allclose(tr["stroke_left_deg"], -tr["stroke_right_deg"], atol=1e-8)
    # summary follows its definitions on the trajectory
    last = tr[tr["t_s"] >= 0.1 - 2 / 20 - 1e-12]
    assert sm["pitch_amplitude_deg"][0] == pytest.approx(0.5 * np.ptp(last["pitch_deg"]), rel=1e-9)
    assert sm["pitch_bias_deg"][0] == pytest.approx(last["pitch_deg"].mean(), rel=1e-9)
    v = sm["mean_ascent_speed_mps"][0]
    assert v == pytest.approx((last["z_m"].iloc[-1] - last["z_m"].iloc[0]) / (2 / 20), rel=1e-6)
    assert bool(sm["stable"][0]) == (v > 0 and sm["max_abs_pitch_deg"][0] < 90)
    c = out.claims.set_index("claim_id")
    # FAST overrides the stated frequency: not the paper's own run, so no erratum is called
    for cid in ("s5-eq12-misprint", "s5-eq22-misprint", "s5-eq25-misprint"):
        assert c.loc[cid, "verdict"] == "discrepancy" and "frequency" in c.loc[cid, "depends_on"].split(";")
    assert c.loc["s5-eq23-ok", "verdict"] == "reproduced"
    # numerical settings only (no stated number changed): the misprints are errata of the paper
    settings = {k: v for k, v in FAST.items() if k not in ("frequency", "backend")}
    c = beerepro.run("swim", params=settings, write=False).claims.set_index("claim_id")
    for cid in ("s5-eq12-misprint", "s5-eq22-misprint", "s5-eq25-misprint"):
        assert c.loc[cid, "verdict"] == "erratum", cid


@pytest.mark.slow
def test_no_fluid_no_drive_is_free_fall():
    out = beerepro.run("swim", params=dict(FAST, fluid_density="0 kg/m^3", actuator_amplitude="0 uN*m",
                                           gravity="9.8 m/s^2"), write=False)
    tr = out.tables["trajectory"]
    assert np.allclose(tr["z_m"], -0.5 * 9.8 * tr["t_s"] ** 2, rtol=1e-5, atol=1e-9)
    assert out.tables["summary"]["stable"][0] == False  # noqa: E712 - it falls


@pytest.mark.slow
def test_initial_attitude_is_applied():
    out = beerepro.run("swim", params=dict(FAST, initial_pitch="10 deg", duration="0.05 s"), write=False)
    assert out.tables["trajectory"]["pitch_deg"].iloc[0] == pytest.approx(10.0)


@pytest.mark.parametrize("key,value,frag", [
    ("fluid_density", "-1 kg/m^3", "must be >= 0"),
    ("frequency", "0 Hz", "must be > 0"),
    ("wing_inertia_stroke", "1 mg*mm^2", "wing_inertia_stroke must be >= "),
    ("wing_inertia_pitch", "1e-6 mg*mm^2", "wing_inertia_pitch must be >= "),
])
def test_bad_values_are_one_line_errors(key, value, frag):
    with pytest.raises(SpecError, match=frag):
        beerepro.run("swim", params=dict(FAST, **{key: value}), write=False)


@pytest.mark.slow
def test_sweep_point_is_executor_independent():
    from beerepro.engine.run import runner

    from dataclasses import replace

    resolved = runner.prepare("swim-sweep", dict(FAST, **{"sweep.frequency": ["20 Hz"]}))
    p = replace(resolved.analysis.build_params(resolved.points()[0]), duration=0.05)
    job = (p.robot_params(), p)
    a = run_point(job)
    assert a["status"] == "ok" and a["simulated_s"] == pytest.approx(0.05)
    assert a["frequency_hz"] == 20.0 and a["stroke_amplitude"] > np.radians(1)  # SI: rad
    import pickle

    assert pickle.loads(pickle.dumps(job)) == job  # what an executor ships


@pytest.mark.slow
def test_sweep_two_points_and_eq62_column():
    out = beerepro.run("swim-sweep", params=dict(FAST, calibrate_drive=False,
                                                 **{"sweep.frequency": ["18 Hz", "20 Hz"]}), write=False)
    t = out.tables["sweep"]
    assert list(t["frequency_hz"]) == [18.0, 20.0]
    for col in ("pitch_amplitude_deg", "pitch_bias_deg", "mean_ascent_speed_mps", "stable", "status"):
        assert col in t
    assert "eq62_pitch_amplitude_deg" in t  # the simplified model of Text S7.2 beside it
    assert set(out.claims["verdict"]) <= {"reproduced", "discrepancy", "not-checkable", "erratum"}


@pytest.mark.slow
def test_sweep_calibrated_path_runs():
    # without gravity the wings' lift makes the robot rise, so the first drive already meets a tiny target
    out = beerepro.run("swim-sweep", params=dict(FAST, gravity="0 m/s^2", target_ascent_speed="0.001 cm/s",
                                                 resonant_frequency="20 Hz", **{"sweep.frequency": ["20 Hz"]}),
                       write=False)
    assert "sweep_calibrated" in out.tables and len(out.tables["calibration"]) >= 1
    assert out.values["calibrated_actuator_amplitude"] == pytest.approx(28e-6)
    c = out.claims.set_index("claim_id")
    # fitted to 0.001 cm/s, not to Fig. S2 A's 2 cm/s: the claim of 2 cm/s is a prediction here, and misses
    assert c.loc["fig-s2-speed-calibrated", "fitted_to"] == ""
    assert c.loc["fig-s2-speed-calibrated", "verdict"] == "discrepancy"
    assert c.loc["fig-s2-pitch-under-5deg-calibrated", "basis"] == "calibrated"


@pytest.mark.slow
def test_hover_in_air_clamped_body():
    out = beerepro.run("hover", params={"duration": "0.0189 s", "strips": 4, "steady_periods": 2, "backend": "numpy",
                                        "samples_per_period": 20}, write=False)
    lift = out.tables["lift"]
    assert lift["weight_mn"][0] == pytest.approx(0.175e-3 * 9.8 * 1e3, rel=1e-9)
    assert lift["mean_lift_mn"][0] > 0          # lift points up in air at 265 Hz
    assert 5 < lift["stroke_amplitude_deg"][0] < 120
    k = out.tables["kinematics"]
    assert 0 <= k["phase"].iloc[0] < 0.1 and k["phase"].iloc[-1] == pytest.approx(1.0)
    # the wing's scale was chosen so that it carries the weight: a round trip, which holds or fails
    c = out.claims.set_index("claim_id").loc["movie-s1-lift-carries-weight"]
    assert c["fitted_to"] == "movie-s1-lift-carries-weight" and c["note"].startswith("round trip")
    assert c["verdict"] == ("not-checkable" if c["note"].startswith("round trip holds") else "discrepancy")


def test_calibration_finds_the_target():
    from beerepro.physics.dynamics import RobotParams
    from beerepro.physics.dynamics.scenarios import RunSettings, calibrate_amplitude

    def fake(P):  # ascent speed rises with the drive: v = 0.5 (A/1e-5) - 1 (m/s), zero at A = 2e-5
        return {"mean_ascent_speed_mps": 0.5e5 * P.actuator_amplitude - 1.0, "status": "ok"}

    s = RunSettings()
    cal = calibrate_amplitude(RobotParams(actuator_amplitude=1e-5, frequency=9.0), s, 0.02, rel_tol=1e-3,
                              evaluate=fake)
    assert cal.amplitude == pytest.approx((1.02) / 0.5e5, rel=1e-3)
    assert cal.row["mean_ascent_speed_mps"] == pytest.approx(0.02, rel=2e-3)
    assert [a for a, _ in cal.tried[:3]] == [1e-5, 2e-5, 4e-5]  # doubled until the target is bracketed
    assert len(cal.tried) < 10  # Brent's method, not 12 bisections
    assert len({a for a, _ in cal.tried}) == len(cal.tried)  # no point run twice
    cal2 = calibrate_amplitude(RobotParams(actuator_amplitude=1e-7), s, 0.02, max_factor=8.0, evaluate=fake)
    assert np.isnan(cal2.amplitude)  # the target is out of reach within 8x the start
    assert [a for a, _ in cal2.tried] == [1e-7, 2e-7, 4e-7, 8e-7]
    failed = calibrate_amplitude(RobotParams(actuator_amplitude=1e-5), s, 0.02, rel_tol=1e-3,
                                 evaluate=lambda P: dict(fake(P), status="ok" if P.actuator_amplitude > 1.5e-5
                                                         else "tipped-over"))
    assert failed.tried[0] == (1e-5, -np.inf)  # a failed run counts as too slow
    assert failed.amplitude == pytest.approx(2.04e-5, rel=1e-3)


def test_declarations_come_from_the_physics_dataclasses():
    from beerepro.engine.spec import registry
    from beerepro.params import declarations
    from beerepro.physics.dynamics.params import ModelConstants, RobotSpec
    from beerepro.physics.dynamics.scenarios import RunSettings

    swim = registry.get("swim")
    assert set(swim.params) == set(declarations(RobotSpec)) | set(declarations(RunSettings))
    assert set(declarations(ModelConstants)) < set(swim.params)
    assert swim.params["robot_mass"].unit == "mg" and swim.params["frequency"].max == 2000.0
    assert set(registry.get("hover").params) - set(swim.params) == {"clamp_body"}
    assert set(registry.get("swim-sweep").params) - set(swim.params) == {
        "low_frequency", "high_frequency", "resonant_frequency", "compare_eq62", "calibrate_drive",
        "target_ascent_speed"}


def test_robot_spec_builds_robot_params():
    from beerepro.physics.dynamics.params import RobotParams, RobotSpec

    spec = RobotSpec(robot_mass=175e-6, wing_mass=1e-6, body_inertia_xx=1e-9, body_inertia_yy=2e-9,
                     body_inertia_zz=3e-9, body_area_x=1e-6, body_area_y=2e-6, body_area_z=3e-6, frequency=9.0)
    P = spec.robot_params()
    assert isinstance(P, RobotParams) and P.frequency == 9.0
    assert P.body_mass == pytest.approx(173e-6) and P.total_mass == pytest.approx(175e-6)
    assert P.body_inertia == (1e-9, 2e-9, 3e-9) and P.body_areas == (1e-6, 2e-6, 3e-6)
    assert RobotSpec().robot_params() == RobotParams(body_mass=RobotSpec().robot_mass - 2e-6)  # same defaults
    with pytest.raises(ValueError, match="^robot_mass must exceed"):
        RobotSpec(robot_mass=2e-6).robot_params()
