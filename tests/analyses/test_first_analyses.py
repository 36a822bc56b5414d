"""The Text S1–S3 and Table S1 experiments: values against hand-worked numbers,
verdicts, and the synthetic round trip."""
import math

import numpy as np
import pytest

import beerepro
from beerepro.synthetic import plate_resistance as gen

from ..conftest import EXPERIMENTS


def _claims(out):
    return out.claims.set_index("claim_id")


def test_text_s1_chain_and_verdicts(shipped_run):
    out = shipped_run("text-s1")
    v = out.values
    assert v["water_moles"] == pytest.approx(1.3385e-5, rel=1e-3)
    assert v["ideal_energy"] == pytest.approx(3.828, rel=1e-3)
    # Faraday current: 2.583 C / 120 s = 21.5 mA -> 7.5 V * 2.583 C = 19.37 J
    assert v["faraday_current"] == pytest.approx(0.021524, rel=1e-3)
    assert v["measured_energy"] == pytest.approx(19.37, rel=1e-3)
    assert v["ohmic_current"] == pytest.approx(7.5 / 98, rel=1e-9)
    # the paper's 16 J at 7.5 V and 120 s is 17.8 mA: Faradaic efficiency 121 %
    assert v["paper_energy_implied_current"] == pytest.approx(16 / 900)
    assert v["paper_energy_faradaic_efficiency"] == pytest.approx(2.5829 / (16 / 7.5), rel=1e-3)
    c = _claims(out)
    # the gas state is the paper's stated STP: the moles and the ideal energy rest on stated numbers only
    assert c.loc["s1-moles", "verdict"] == "reproduced" and c.loc["s1-moles", "basis"] == "paper"
    assert c.loc["s1-ideal-3.8j", "verdict"] == "reproduced" and c.loc["s1-ideal-3.8j", "basis"] == "paper"
    # 16 J rests on the unstated current model: a discrepancy, not the paper's own slip
    assert c.loc["s1-energy-16j", "verdict"] == "discrepancy"
    assert c.loc["s1-energy-16j", "depends_on"] == "current_model"
    # the chain after the energy is judged on the paper's own 16 J (53 s, 8.9 mg), as the paper computes it;
    # the recomputed energy's readings stand beside as ...-corrected
    assert c.loc["s1-flight-40-60s", "verdict"] == "reproduced" and c.loc["s1-flight-40-60s", "basis"] == "paper"
    assert float(c.loc["s1-flight-40-60s", "computed_value"]) == pytest.approx(16 / 0.3)
    assert float(c.loc["s1-battery-10mg", "computed_value"]) == pytest.approx(16 / 1.8)
    assert c.loc["s1-flight-corrected", "verdict"] == "discrepancy"
    assert set(c["basis"]) == {"paper", "assumed"}
    table = out.tables["current_models"].set_index("current_model")
    assert table.loc["ohmic", "energy_j"] == pytest.approx(7.5 ** 2 / 98 * 120)


def test_text_s1_warm_gas_misses_the_moles():
    out = beerepro.run("text-s1", {"gas_temperature": "25 degC"}, write=False)
    assert out.values["water_moles"] == pytest.approx(1.3385e-5 * 273.15 / 298.15, rel=1e-3)
    assert _claims(out).loc["s1-moles", "verdict"] == "discrepancy"


def test_text_s1_ohmic_reading_changes_verdicts():
    out = beerepro.run("text-s1", {"current_model": "ohmic"}, write=False)
    assert out.values["measured_energy"] == pytest.approx(68.88, rel=1e-3)
    assert _claims(out).loc["s1-battery-corrected", "verdict"] == "discrepancy"
    assert _claims(out).loc["s1-battery-10mg", "verdict"] == "reproduced"  # the paper's own 16 J: no current read


def test_fig_s4_back_solve_and_verdicts(shipped_run):
    out = shipped_run("fig-s4")
    v = out.values
    assert math.degrees(v["backsolved_contact_angle_soapy"]) == pytest.approx(54.566, abs=0.01)
    assert math.degrees(v["backsolved_contact_angle_clean"]) == pytest.approx(78.84, abs=0.02)
    # θc = 0: r_max = 2*0.0243/(1000*9.8*5.75e-3) = 862.5 µm
    assert v["max_radius"] == pytest.approx(862.46e-6, rel=1e-4)
    c = _claims(out)
    assert c.loc["s2-r500", "verdict"] == "not-checkable"  # θc came from this claim
    assert c.loc["s2-r500-possible", "verdict"] == "reproduced"
    assert c.loc["s2-34um-ok", "verdict"] == "reproduced"
    t = out.tables["capillary_limit"]
    assert list(t.columns[:2]) == ["radius_um", "max_height_mm"]
    assert np.all(np.diff(t["max_height_mm"]) < 0)


def test_fig_s4_a_poorly_wetting_plate_fails_the_34um_check():
    out = beerepro.run("fig-s4", {"contact_angle": "89 deg"}, write=False)
    assert _claims(out).loc["s2-34um-ok", "verdict"] == "discrepancy"


def test_surface_tension_readings(shipped_run):
    out = shipped_run("surface-tension")
    v = out.values
    w = 175e-6 * 9.8
    assert v["eq6_surface_force"] == pytest.approx(0.972e-3)
    assert v["eq6_lift_to_weight"] == pytest.approx(0.972e-3 / 2.1 / w)
    assert v["four_beam_lift_to_weight"] == pytest.approx(3.888e-3 / 2.1 / w)
    c = _claims(out)
    assert c.loc["s3-eq6-lift-carries", "verdict"] == "discrepancy"
    assert c.loc["s3-four-beams-carries", "verdict"] == "reproduced"
    t = out.tables["surface_budget"]
    assert len(t) == 12 and t["can_hover"].sum() == 4  # 4×2 soapy; 2×2, 4×1, 4×2 clean


def test_table_s1_sums(shipped_run):
    out = shipped_run("table-s1")
    assert out.values["total_mass_low"] == pytest.approx(163.5e-6)
    assert out.values["total_mass_high"] == pytest.approx(170.5e-6)
    c = _claims(out)
    assert c.loc["ts1-sum-175mg", "verdict"] == "erratum"
    assert c.loc["ts1-sum-170mg", "verdict"] == "reproduced"


def test_plate_generator_is_deterministic_and_matches_shipped_file(tmp_path):
    p = tmp_path / "plates.csv"
    gen.write(p, gen.SEED)
    assert p.read_bytes() == (EXPERIMENTS / "data" / "plate_resistance_synthetic.csv").read_bytes()
    head = p.read_text().splitlines()[0]
    assert "SYNTHETIC" in head


def test_plate_generator_anchors():
    assert gen.true_resistance(0.1, 0.1) == pytest.approx(59.0)
    assert gen.true_resistance(0.2, 0.2) == pytest.approx(98.0)


def test_plate_round_trip_recovers_truth_within_errors(shipped_run):
    out = shipped_run("plate-resistance")
    fitted = out.tables["plate_resistance"].set_index("plate")
    _, truth = gen.make(gen.SEED)
    truth = truth.assign(plate=truth["plate"].astype(str)).set_index("plate")  # plate ids are labels
    z = (fitted["resistance_ohm"] - truth["true_resistance_ohm"]) / fitted["resistance_stderr_ohm"]
    assert len(z) == 25
    assert np.all(np.abs(z) < 4)
    assert 0.3 < np.std(z) < 2.0  # standard errors are honest, neither tiny nor huge
    c = _claims(out)
    assert c.loc["s1-r59", "verdict"] == "not-checkable" and c.loc["s1-r59", "basis"] == "synthetic"
    assert "round trip holds" in c.loc["s1-r59", "note"]
    assert c.loc["s1-66pct", "verdict"] == "reproduced"
    # r = C(w + g) on the stated geometry gives exactly 2 against the paper's 98/59: the paper's own numbers
    assert c.loc["s1-proportional-both", "verdict"] == "erratum" and c.loc["s1-proportional-both", "basis"] == "paper"
    mf = out.tables["model_fit"]
    aff = mf[(mf.model == "affine") & (mf.parameter == "r0")].iloc[0]
    assert abs(aff["value"] - 20.0) < 4 * aff["stderr"]  # the generator's true r0
    assert abs(aff["value_weighted"] - 20.0) < 4 * aff["stderr_weighted"]  # weighted by the plates' errors too
    chi2 = mf[(mf.model == "affine") & (mf.parameter == "chi2_reduced")].iloc[0]["value_weighted"]
    chi2_prop = mf[(mf.model == "proportional") & (mf.parameter == "chi2_reduced")].iloc[0]["value_weighted"]
    assert chi2 < 3 < chi2_prop  # the generator is affine: r = C(w+g) misses beyond the plates' errors
    assert list(out.tables["plate_resistance"].columns[:5]) == ["plate", "width_mm", "gap_mm", "resistance_ohm",
                                                                "resistance_stderr_ohm"]


def test_plate_linear_above_method_agrees(shipped_run):
    a = shipped_run("plate-resistance").values["resistance_design"]
    b = beerepro.run("plate-resistance", {"onset_method": "linear-above"}, write=False).values["resistance_design"]
    assert a == pytest.approx(b, rel=0.05)
