"""Claim notes are templates filled from the run, so they stay true on a user's data and parameters."""
from __future__ import annotations

import re

import pandas as pd
import pytest
import yaml

import beerepro
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS


def _note(out, claim_id):
    return out.claims.set_index("claim_id").loc[claim_id, "note"]


def test_note_fields_follow_the_computed_values(shipped_run):
    a = shipped_run("fig-s4")
    b = beerepro.run("fig-s4", {"surface_tension": "30 mN/m"}, write=False)
    for out in (a, b):
        deg = out.values["backsolved_contact_angle_soapy"] * 180 / 3.141592653589793
        assert f"{deg:.1f}° soapy" in _note(out, "s2-r500")
    assert _note(a, "s2-r500") != _note(b, "s2-r500")


def test_a_user_table_s1_gets_its_own_sum_and_no_shipped_sentences(tmp_path):
    df = pd.read_csv(EXPERIMENTS / "data" / "table_s1_components.csv", comment="#")
    df.loc[0, ["mass_mg_low", "mass_mg_high"]] += 10
    f = tmp_path / "mine.csv"
    df.to_csv(f, index=False)
    out = beerepro.fit("table-s1", {"data": f}, write=False)
    lo, hi = out.values["total_mass_low"] * 1e6, out.values["total_mass_high"] * 1e6
    assert f"sum to {lo:.1f}–{hi:.1f} mg" in _note(out, "ts1-sum-175mg")


def test_sentences_about_shipped_synthetic_data_only_when_it_was_used(shipped_run):
    shipped = shipped_run("pose")
    assert "SYNTHETIC" in _note(shipped, "fig-s2b-pitch-below-5deg")
    labels = EXPERIMENTS / "data" / "pose_labels_synthetic.csv"
    mine = beerepro.fit("pose", {"labels": labels}, write=False)
    assert "SYNTHETIC" not in _note(mine, "fig-s2b-pitch-below-5deg")
    assert "s6-synthetic-pitch-amplitude" not in set(mine.claims["claim_id"])  # shipped_only: not on user data


def test_a_note_naming_nothing_the_run_has_is_an_error_at_its_line(tmp_path):
    text = (EXPERIMENTS / "fig-s4.yaml").read_text().replace(
        "Holds for any θc below {largest_contact_angle_for_opening|deg:.1f}°", "Holds below {no_such_value:.1f}")
    p = tmp_path / "x.yaml"
    p.write_text(text)
    with pytest.raises(SpecError, match=r"x\.yaml:\d+: claims\.2\.note: note names 'no_such_value'"):
        beerepro.run(p, write=False)


def _outside_fields(text: str) -> str:
    return re.sub(r"\{[^{}]*\}", "", text)


def test_no_shipped_note_carries_a_typed_in_decimal():
    """Numbers the code computes are filled in; a decimal typed into a note would go stale."""
    bad = []
    for spec in sorted(EXPERIMENTS.glob("*.yaml")):
        for c in yaml.safe_load(spec.read_text()).get("claims", []):
            for key in ("note", "note_shipped"):
                text = _outside_fields(str(c.get(key, "")))
                if re.search(r"\d\.\d", text):
                    bad.append(f"{spec.name}: {c['id']}.{key}")
    assert bad == []
