"""What `fragility` and `calibrate` add to a results folder survives a rerun of the same spec and source,
and is dropped when stale (review F1, F5, F6)."""
from __future__ import annotations

import json

import pandas as pd
import pytest
from click.testing import CliRunner

import beerepro
import beerepro.api as api
from beerepro.cli import main


def _claims(folder):
    return pd.read_csv(folder / "claims.csv", keep_default_na=False, dtype=str)


@pytest.mark.slow
def test_fragility_survives_a_forced_rerun_and_goes_when_stale(results):
    api.fragility("text-s1", samples=4, seed=1, results=results)
    d = results / "text-s1"
    before = _claims(d)["robustness"].tolist()
    assert any(before)
    beerepro.run("text-s1", results=results, force=True)
    assert (d / "fragility" / "tables" / "fragility.csv").is_file()
    assert _claims(d)["robustness"].tolist() == before
    # made from another package source: stale, so the next run drops it with its column
    m = json.loads((d / "fragility" / "manifest.json").read_text())
    m["source_hash"] = "0" * 16
    (d / "fragility" / "manifest.json").write_text(json.dumps(m))
    beerepro.run("text-s1", results=results, force=True)
    assert not (d / "fragility").exists()
    assert "robustness" not in _claims(d).columns


@pytest.mark.slow
def test_calibrate_before_run_leaves_a_folder_run_can_replace(results):
    runner = CliRunner()
    r = runner.invoke(main, ["calibrate", "fig-s12", "--grid", "3", "--results", str(results)])
    assert r.exit_code == 0, r.output
    assert (results / "fig-s12" / "calibration" / "summary.json").is_file()
    r = runner.invoke(main, ["run", "fig-s12", "--results", str(results)])
    assert r.exit_code == 0, r.output
    assert (results / "fig-s12" / "manifest.json").is_file()
    assert (results / "fig-s12" / "calibration" / "summary.json").is_file()  # same spec and source: kept


def test_an_overridden_calibration_never_touches_the_shipped_folder(results):
    r = CliRunner().invoke(main, ["calibrate", "fig-s12", "--grid", "3", "--set", "robot_mass=180 mg",
                                  "--results", str(results)])
    assert r.exit_code == 0, r.output
    assert not (results / "fig-s12").exists()
    (made,) = list((results / "runs").glob("fig-s12-*/calibration/summary.json"))
    assert made.is_file()


def test_calibrate_into_an_unwritable_place_is_one_line_before_the_search(monkeypatch):
    import beerepro.analyses.text_s7_eq62 as eq62

    searched = []
    monkeypatch.setattr(eq62, "calibration_report", lambda *a, **k: searched.append(1) or ("", {}))
    r = CliRunner().invoke(main, ["calibrate", "fig-s12", "--grid", "3", "--results", "/proc/x"])
    assert r.exit_code == 2
    assert "Traceback" not in r.output and len(r.output.strip().splitlines()) == 1, r.output
    assert not searched, "the search ran before the results folder was checked"
