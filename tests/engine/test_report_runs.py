"""Values guarded by the baseline, and the paper's report holding only shipped runs."""
import pandas as pd
import pytest

import beerepro
from beerepro.engine.claims import baseline as report_mod


def _base(value, tol, verdict="reproduced"):
    return pd.DataFrame([{"experiment": "e", "claim_id": "c", "verdict": "reproduced", "basis": "paper",
                          "computed_value": value, "unit": "J", "value_tolerance": tol}])


def _now(value, verdict="reproduced"):
    return pd.DataFrame([{"experiment": "e", "claim_id": "c", "verdict": verdict, "basis": "paper",
                          "computed_value": value, "unit": "J"}])


def test_a_value_that_moves_beyond_its_tolerance_is_reported_with_old_and_new():
    assert report_mod.compare(_base("3.8", "rel 1e-07"), _now("3.8")) == []
    assert report_mod.compare(_base("3.8", "rel 1e-07"), _now("3.8000000001")) == []
    d = report_mod.compare(_base("3.8", "rel 1e-07"), _now(str(3.8 * 1.05)))
    assert len(d) == 1 and "e/c" in d[0] and "value 3.98999" in d[0] and "baseline 3.8" in d[0]
    # a solver output is allowed its resolution (each run within it of the truth)
    assert report_mod.compare(_base("1.0", "abs 0.001"), _now("1.0015")) == []
    assert report_mod.compare(_base("1.0", "abs 0.001"), _now("1.003")) != []
    assert report_mod.compare(_base("true", "exact"), _now("false", "discrepancy"))[0].startswith("e/c: verdict")
    assert report_mod.compare(_base("nan", "rel 1e-07"), _now("nan")) == []


def test_tolerance_kind_from_the_claim():
    assert report_mod.value_tolerance({"computed_value": "true", "resolution": ""}) == "exact"
    assert report_mod.value_tolerance({"computed_value": "2.5", "resolution": ""}) == "rel 1e-07"
    assert report_mod.value_tolerance({"computed_value": "2.5", "resolution": "0.0002"}) == "abs 0.0002"


def test_committed_baseline_holds_a_value_and_tolerance_for_every_claim():
    from beerepro.engine.store.layout import experiments_dir

    base = pd.read_csv(experiments_dir() / report_mod.BASELINE_NAME, keep_default_na=False, dtype=str)
    assert list(base.columns) == report_mod.BASELINE_COLUMNS
    assert (base["computed_value"] != "").all()
    assert base["value_tolerance"].str.match(r"^(exact|rel 1e-07|abs [0-9.e+-]+)$").all()
    from beerepro.engine.spec import spec as spec_mod

    n_claims = sum(len(s.claims) for s in (spec_mod.load(p)[0] for p in spec_mod.all_spec_paths()))
    assert len(base) == n_claims


@pytest.mark.slow
def test_overridden_and_user_spec_runs_stay_out_of_the_paper_report(tmp_path, results):
    out = beerepro.run("fig-s4", {"contact_angle": "89 deg"}, results=results)
    assert out.outdir.parent == results / "runs" and out.outdir.name.startswith("fig-s4-")
    assert not (results / "fig-s4").exists() and not (results / "REPORT.md").exists()
    again = beerepro.run("fig-s4", {"contact_angle": "89 deg"}, results=results)
    assert again.status == "up-to-date" and again.outdir == out.outdir
    from beerepro.engine.store.layout import experiments_dir

    mine = tmp_path / "mine.yaml"
    mine.write_text((experiments_dir() / "fig-s4.yaml").read_text())  # same id, not the shipped file
    own = beerepro.run(mine, results=results)
    assert own.outdir.parent == results / "runs" and own.outdir != out.outdir
    shipped = beerepro.run("fig-s4", results=results)
    assert shipped.outdir == results / "fig-s4"
    rep = beerepro.report(results)
    assert sorted(rep.skipped) == sorted(f"runs/{d.name}" for d in (results / "runs").iterdir()
                                         if not d.name.startswith("."))
    assert len(rep.skipped) == 2
    assert set(rep.claims["experiment"]) == {"fig-s4"}
    assert "Skipped 2 result folder(s)" in rep.path.read_text()


@pytest.mark.slow
def test_fit_stays_under_user_even_with_a_results_root(tmp_path, results):
    f = tmp_path / "mine.csv"
    f.write_text("component,quantity,mass_mg_low,mass_mg_high\nwing,2,10,10\n")
    out = beerepro.fit("table-s1", {"data": f}, results=results)
    assert out.outdir == results / "user" / "table-s1"
    assert beerepro.report(results).skipped == ["user/table-s1"]


def test_the_evidence_behind_a_yes_no_verdict_is_guarded():
    base = _base("true", "exact")
    base["evidence"] = ["mean_ascent_speed=-0.1259492469;max_abs_roll=5.9e-16;amp=0.3±1e-05"]
    now = _now("true")
    now["evidence"] = ["mean_ascent_speed=-0.1259492469;max_abs_roll=7.9e-16;amp=0.300015±1e-05"]
    assert report_mod.compare(base, now) == []  # rounding-size roll and a move within resolution
    now["evidence"] = ["mean_ascent_speed=-0.1216843488;max_abs_roll=7.9e-16;amp=0.3±1e-05"]
    (d,) = report_mod.compare(base, now)
    assert "evidence mean_ascent_speed = -0.1216843488, baseline -0.1259492469" in d
    now["evidence"] = ["mean_ascent_speed=-0.1259492469;max_abs_roll=7.9e-16;amp=0.30003±1e-05"]
    assert "evidence amp" in report_mod.compare(base, now)[0]
