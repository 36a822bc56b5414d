"""The freefall, fig-s12 and stability-map experiments end to end (small, fast settings)."""
import dataclasses
import math

import pandas as pd
import pytest

import beerepro

FAST_S12 = {"sweep.frequency": [5, 10], "calibration_grid": 2, "trace_duration": "0.5 s", "fixed_duration": "0.5 s",
            "stroke_amplitude_max": "30 deg", "wing_span_max": "12 mm"}


@pytest.fixture(scope="module")
def s12(tmp_path_factory):
    return beerepro.run("fig-s12", FAST_S12, results=tmp_path_factory.mktemp("s12"))


def _verdict(out, cid):
    c = out.claims.set_index("claim_id")
    return c.loc[cid, "verdict"], c.loc[cid, "computed_value"]


@pytest.mark.slow
def test_fig_s12_table_and_claims(s12):
    t = s12.tables["pitch_vs_frequency"]
    for col in ("frequency_hz", "pitch_amplitude_deg", "pitch_bias_deg", "status"):
        assert col in t
    assert list(t["frequency_hz"]) == [5, 10]
    assert list(t["status"]) == ["periodic", "periodic"]
    # the model as printed: amplitude nearly independent of f, bias about asin(-τo / F l) ≈ -14.5°
    assert t["pitch_amplitude_deg"].iloc[0] == pytest.approx(17.71, abs=0.02)
    assert t["pitch_bias_deg"].iloc[1] == pytest.approx(-15.0, abs=0.1)
    v, x = _verdict(s12, "s7-factor-three")
    assert v == "discrepancy" and x == pytest.approx(1.0, abs=0.01)
    v, x = _verdict(s12, "s7-buoyancy-fraction")
    assert v == "erratum" and x == pytest.approx(0.2e-3 / (175e-6 * 9.8), rel=1e-4)
    assert _verdict(s12, "s7-factor-three-calibrated")[0] == "discrepancy"
    c = s12.claims.set_index("claim_id")
    assert c.loc["s7-factor-three-calibrated", "basis"] == "calibrated"
    assert c.loc["s7-factor-three", "basis"] == "assumed"  # it rests on the unstated R, R', α0
    assert set(c.loc["s7-factor-three", "depends_on"].split(";")) == {"wing_span", "mean_chord", "stroke_amplitude"}
    assert c.loc["s7-buoyancy-fraction", "basis"] == "paper"
    assert _verdict(s12, "s7-bias-nonzero")[0] == "reproduced"
    # text and caption contradict each other: at most one of them can hold (neither when the difference is flat)
    assert s12.values["text_direction_holds"] + s12.values["caption_direction_holds"] <= 1


@pytest.mark.slow
def test_fig_s12_torque_limited_sweep(s12):
    t = s12.tables["pitch_vs_frequency_torque_limited"]
    assert list(t["stroke_amplitude_deg"]) == pytest.approx([60, 30])
    a = t["pitch_amplitude_deg"].to_numpy()
    assert a[0] / a[1] == pytest.approx(2.0, rel=0.02)


@pytest.mark.slow
def test_fig_s12_readings(s12):
    r = s12.tables["factor_of_three_readings"].set_index("reading")
    tl = [k for k in r.index if k.startswith("steady state, torque-limited")][0]
    assert r.loc[tl, "ratio"] == pytest.approx(2.0, rel=0.02)
    assert s12.values["torque_limited_ratio"] == pytest.approx(2.0, rel=0.02)


@pytest.mark.slow
@pytest.mark.figures
def test_freefall_claims_and_errata(tmp_path):
    out = beerepro.run("freefall", {"n_points": 300, "eq57_decay_times": 0.5, "duration": "0.5 s"}, results=tmp_path)
    c = out.claims.set_index("claim_id")
    for cid in ("s7-lyapunov-decreasing", "s7-eq56", "s7-nonlinear-energy", "s7-eq57-closed-form"):
        assert c.loc[cid, "verdict"] == "reproduced", cid
    errata = [i for i in c.index if i.startswith("s7-eq58")]
    assert len(errata) == 6 and set(c.loc[errata, "verdict"]) == {"erratum"}
    assert out.values["eq57_max_error"] < 1e-9
    assert out.values["decay_rate"] == pytest.approx(out.values["alpha2"] / (2 * 8e-9), rel=1e-6)


@pytest.mark.slow
@pytest.mark.figures
def test_stability_map_marks_a_failing_point_and_keeps_the_rest(tmp_path):
    # τ_o = 2e-6 N·m exceeds F_b,b l = 4e-7 N·m: that point has no orbit and tumbles
    out = beerepro.run("stability-map", {"sweep.frequency": [5, 10], "sweep.stroke_amplitude": ["30 deg"],
                                         "sweep.bias_torque": ["1e-7 N*m", "2e-6 N*m"]}, results=tmp_path)
    t = out.tables["stability_map"]
    assert len(t) == 4
    assert list(t["status"]) == ["periodic", "tumbling", "periodic", "tumbling"]
    assert list(t["upright_stable"]) == [True, False, True, False]
    assert math.isnan(t["pitch_amplitude_deg"].iloc[1])
    assert t["pitch_amplitude_deg"].iloc[2] == pytest.approx(17.73, abs=0.02)
    assert any("tumbling" in n for n in out.result.notes)
    assert out.outdir.parent == tmp_path / "runs"  # an overridden run stays out of results/stability-map/
    csv = pd.read_csv(out.outdir / "tables" / "stability_map.csv")
    assert list(csv["status"]) == list(t["status"])
    assert (out.outdir / "figures" / "stability_map.png").is_file()


def test_a_point_that_raises_is_marked_failed_and_the_batch_survives():
    from beerepro.analyses.text_s7_sweep import solve_batch
    from beerepro.physics.stability import PitchModel, ShootingOptions

    good = PitchModel(A0=1e-9, A1=2e-4, A2=5e-8, buoyancy_force=0.2e-3, buoyancy_arm=2e-3, bias_torque=1e-7,
                      wing_span=12e-3, mean_chord=4.41e-3, stroke_amplitude=math.radians(30), frequency=10.0)
    bad = dataclasses.replace(good, A0="not a number")
    rows = solve_batch(([good, bad], ShootingOptions(steps_per_period=200, tolerance=1e-9, warmup_periods=20)))
    assert [r["status"] for r in rows] == ["periodic", "failed"]
    # the rows hold SI (the table declares the column's unit, the writer converts it)
    assert rows[0]["pitch_amplitude_deg"] == pytest.approx(math.radians(17.73), abs=math.radians(0.01))


def test_rounding_in_the_written_unit_is_what_the_writer_writes():
    import numpy as np

    from beerepro.analyses.text_s7_sweep import rounded_in
    from beerepro.engine.store.quantities import in_unit
    from beerepro.engine.store.writer import CSV_KW

    x = np.random.default_rng(3).uniform(-3.2, 3.2, 20000)
    for decimals in (6, 9):
        shown = np.round(np.degrees(x), decimals)  # what the table showed when it held degrees
        written = in_unit(rounded_in(x, "deg", decimals), "deg")
        assert np.abs(written - shown).max() <= np.spacing(np.abs(shown)).max()  # a float at most
        fmt = CSV_KW["float_format"]
        assert [fmt % v for v in written] == [fmt % v for v in shown]
    assert np.isnan(rounded_in(np.array([np.nan]), "deg", 7)).all()
    # a length in mm: 1.23456789 mm rounded to 3 places is 1.235 mm
    assert in_unit(rounded_in(np.array([1.23456789e-3]), "mm", 3), "mm")[0] == pytest.approx(1.235, abs=1e-12)


def test_batches_are_sized_as_points_over_workers():
    from beerepro.analyses.text_s7_sweep import batch_size, executor_workers
    from beerepro.engine.run.sweep import get_executor

    assert executor_workers(get_executor("serial")) == 1
    assert executor_workers(get_executor("process", workers=3)) == 3
    assert batch_size(360, 1) == 360 and batch_size(360, 2) == 180 and batch_size(25, 2) == 13
    assert batch_size(360, 2, limit=64) == 64 and batch_size(3, 8) == 1


@pytest.mark.slow
def test_stability_map_table_is_the_same_for_serial_and_process_executors():
    from beerepro.engine.store.writer import CSV_KW

    small = {"sweep.frequency": [3, 8, 14], "sweep.stroke_amplitude": ["10 deg", "60 deg", "115 deg"],
             "batch_size": 0}
    serial = beerepro.run("stability-map", small, write=False, executor="serial")
    process = beerepro.run("stability-map", small, write=False, executor="process", workers=2)
    one = beerepro.run("stability-map", dict(small, batch_size=1), write=False)
    ref = serial.tables["stability_map"].to_csv(**CSV_KW)
    assert process.tables["stability_map"].to_csv(**CSV_KW) == ref
    assert one.tables["stability_map"].to_csv(**CSV_KW) == ref
