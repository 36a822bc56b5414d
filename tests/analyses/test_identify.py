"""`beerepro identify swim` end to end with a tiny search: files, format, reproduction through `run swim`."""
import json

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from beerepro import api
from beerepro.api import SpecError
from beerepro.cli import main
from beerepro.engine.run import runner

from ..conftest import EXPERIMENTS, REPO

# short runs of a coarse model (the frequencies are raised so that the short runs hold whole periods)
RUN = {"duration": "0.1 s", "steady_periods": 1, "strips": 4, "samples_per_period": 10}
OBS = {"swim_frequency": "20 Hz", "low_frequency": "10 Hz", "high_frequency": "25 Hz", "flight_duration": "0.01 s"}
SEARCH = {"start_evaluations": 4, "popsize": 2, "pilot_samples": 8, "corner_dimensions": 1, "confirm_samples": 2,
          "front_sets": 1, "front_points": 2, "lift_runs": 3, "drive_target_speed": "1.5 cm/s",
          "front_low": "1 cm/s", "front_high": "2 cm/s", "refine_starts": 1, "refine_evaluations": 2}
FILES = ["swim_identified.csv", "swim_identified_samples.csv", "swim_identified_starts.csv",
         "swim_identified_front.csv", "swim_identified_pilot.csv"]


def _copy_of_experiments(d):
    import shutil

    shutil.copytree(EXPERIMENTS, d / "experiments")
    return d / "experiments"


@pytest.fixture(scope="module")
def searched(tmp_path_factory):
    """A small search into a copy of experiments/, without --commit: the identified sets go beside the
    results (ROOT/identified/), and the committed identification is left as it was."""
    from beerepro.engine.store.layout import EXPERIMENTS_DIR_ENV

    d = tmp_path_factory.mktemp("identify")
    exp = _copy_of_experiments(d)
    before = {f.name: f.read_bytes() for f in (exp / "data").glob("swim_identified*")}
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(EXPERIMENTS_DIR_ENV, str(exp))
        out, files, replaced = api.identify("swim", starts=3, seed=5, results=d / "results",
                                            params={**RUN, **OBS, **SEARCH})
    assert {f.name: f.read_bytes() for f in (exp / "data").glob("swim_identified*")} == before
    assert all(f.parent == d / "results" / "identified" for f in files) and replaced == {}
    (d / "data").symlink_to(d / "results" / "identified")
    return d, out, files


@pytest.mark.slow
@pytest.mark.figures
def test_identify_writes_the_committed_sets_format(searched):
    d, out, files = searched
    names = [f.name for f in files]
    assert names == FILES + ["swim_identified.json"]
    for f in FILES:
        shipped = (EXPERIMENTS / "data" / f).read_text(encoding="utf-8").splitlines()[0]
        assert (d / "data" / f).read_text(encoding="utf-8").splitlines()[0] == shipped, f
    meta = json.loads((d / "data" / "swim_identified.json").read_text())
    assert meta["seed"] == 5 and meta["starts"] == 3
    assert {"beerepro", "numpy", "scipy", "SALib", "cma"} <= set(meta["versions"])
    # the search is an overridden run (search: true), so its manifest does not call it the shipped default
    run_manifest = json.loads((d / "results" / "swim-identify" / "manifest.json").read_text())
    assert run_manifest["shipped_default"] is False and run_manifest["overrides"]["search"] is True
    for t in ("samples", "best", "starts", "feasible", "extent", "front", "observations", "sensitivity",
              "trajectories", "accuracy"):
        assert (d / "results" / "swim-identify" / "tables" / f"{t}.csv").is_file(), t
    for fig in ("identify_front", "identify_extents", "identify_trajectories"):
        assert (d / "results" / "swim-identify" / "figures" / f"{fig}.png").is_file(), fig


@pytest.mark.slow
def test_figures_name_units_as_a_reader_writes_them(searched):
    """The extents figure labels each unknown with its declared unit (µN·m, not the column slug 'unm'); the
    front figure marks the paper's observation."""
    from beerepro.engine.store.reader import Stored
    from beerepro.plots.text_s5_identify import _unit_text, identify_extents, identify_front

    d, _, _ = searched
    s = Stored.read(d / "results" / "swim-identify", runner.prepare("swim-identify").analysis.build_params)
    assert _unit_text("uN*m/rad") == "µN·m/rad" and _unit_text("mg*mm^2") == "mg·mm²" and _unit_text("mm") == "mm"
    fig = identify_extents(s)
    labels = [t.get_text() for t in fig.axes[0].get_yticklabels()]
    assert "actuator amplitude (µN·m)" in labels and "hinge stiffness (µN·m/rad)" in labels
    assert not any("unm" in t for t in labels)
    fig = identify_front(s)
    assert "Fig. S2" in fig._suptitle.get_text()


@pytest.mark.slow
def test_tables_have_the_columns_users_read(searched):
    _, out, _ = searched
    best, obs, smp = out.tables["best"], out.tables["observations"], out.tables["samples"]
    assert list(best.columns) == ["model", "parameter", "value", "unit", "range_low", "range_high"]
    assert list(obs.columns) == ["model", "observation", "value", "unit", "violation", "satisfied"]
    assert set(best["model"]) == {"paper", "added-mass"}
    u = best[best["parameter"] != "wing_added_mass"]
    assert np.all((u["value"] >= u["range_low"]) & (u["value"] <= u["range_high"]))
    assert "actuator_amplitude" in set(best["parameter"])  # the solved drive is part of the set
    assert set(smp["stage"]) == {"search", "reference"}
    assert "actuator_amplitude_unm" in smp.columns and "feasible" in smp.columns
    st = out.tables["starts"]
    assert {"model", "start", "objective", "feasible", "stop", "converged", "evaluations"} <= set(st.columns)
    assert len(st) == 8  # (3 starts + 1 refinement) x 2 models
    assert sorted(st["refines"].astype(int).tolist()).count(-1) == 6
    ext = out.tables["extent"]
    assert {"parameter", "unit", "range_low", "range_high", "feasible_min", "feasible_max", "pinned"} <= set(ext.columns)
    fr = out.tables["front"]
    assert {"target_ascent_speed_cm_s", "pitch_amplitude_deg", "actuator_amplitude_unm"} <= set(fr.columns)
    # the claims say whether a feasible set exists, per model, with the evidence in the note
    c = out.claims.set_index("claim_id")
    assert "starts of CMA-ES" in c.loc["identify-feasible-paper", "note"]
    # no feasible set in so small a search, and its starts stopped on their budget: undecided, not "none exists"
    if not out.values["feasible_paper"] == 1:
        assert np.isnan(out.values["feasible_paper"]) or out.values["starts_converged_paper"] == 3
        assert c.loc["identify-feasible-paper", "verdict"] != "reproduced"


@pytest.mark.slow
@pytest.mark.parametrize("model", ["paper", "added-mass"])
def test_best_set_reproduces_through_run_swim(searched, tmp_path, model):
    _, out, _ = searched
    # the set as written (tables/best.csv, 10 digits), what a reader passes: the table holds SI, and its
    # in-memory view in µN·m can differ from the written number in the last bit, which this run feels
    best = pd.read_csv(out.outdir / "tables" / "best.csv")
    sets = []
    for r in best[best["model"] == model].itertuples():
        sets += ["--set", f"{r.parameter}={r.value!r}" + ("" if r.unit == "1" else f" {r.unit}")]
    fast = [a for k, v in {**RUN, "frequency": OBS["swim_frequency"]}.items() for a in ("--set", f"{k}={v}")]
    res = CliRunner().invoke(main, ["run", "swim", "--results", str(tmp_path)] + fast + sets)
    assert res.exit_code == 0, res.output
    (folder,) = (tmp_path / "runs").glob("swim-*")  # a run with --set has its own folder
    summ = pd.read_csv(folder / "tables" / "summary.csv").iloc[0]
    o = out.tables["observations"]
    o = o[o["model"] == model].set_index("observation")["value"]
    assert summ["mean_ascent_speed_mps"] * 100 == pytest.approx(o["fig-s2a-ascent-2cm-s"], rel=1e-9, abs=1e-12)
    assert summ["pitch_amplitude_deg"] == pytest.approx(o["fig-s2b-pitch-under-5deg"], rel=1e-9, abs=1e-12)


@pytest.mark.slow
def test_check_mode_runs_the_committed_set_again(searched):
    d, out, _ = searched
    given = dict(zip(("identified", "samples", "starts", "front", "pilot"), (d / "data" / f for f in FILES)))
    r = runner.prepare("swim-identify", {**RUN, **OBS, **{k: v for k, v in SEARCH.items() if k.startswith("lift")}},
                       inputs=given)
    again = runner.execute(r, write=False)
    a = again.tables["observations"]["value"].to_numpy(float)
    b = out.tables["observations"]["value"].to_numpy(float)
    assert a == pytest.approx(b, rel=1e-9, nan_ok=True)
    for t in ("starts", "feasible", "extent"):
        assert again.tables[t].shape == out.tables[t].shape, t


def test_unknown_model_and_bad_sample_count_are_one_line_errors(tmp_path):
    with pytest.raises(SpecError, match="nothing to identify"):
        api.identify("fly", data_dir=tmp_path)
    r = CliRunner().invoke(main, ["identify", "swim", "--starts", "0", "--results", str(tmp_path)])
    assert r.exit_code == 2
    assert not any(tmp_path.iterdir())


def test_identify_refuses_an_output_folder_before_searching(monkeypatch):
    def no_search(*a, **k):
        raise AssertionError("searched before checking where the results go")

    monkeypatch.setattr(runner, "execute", no_search)
    for root in ("/proc/beerepro-x", "/sys/beerepro-x"):
        r = CliRunner().invoke(main, ["identify", "swim", "--starts", "1", "--results", root])
        assert r.exit_code == 2 and "cannot write results here" in r.output, r.output


@pytest.mark.slow
def test_sweep_runs_under_the_identified_set(searched):
    d, out, _ = searched
    r = runner.prepare("swim-sweep-identified", {**RUN, "model": "added-mass", "sweep.frequency": ["20 Hz", "25 Hz"],
                                                 "low_frequency": "20 Hz", "high_frequency": "25 Hz",
                                                 "resonant_frequency": "20 Hz"},
                       inputs={"identified": d / "data" / "swim_identified.csv"})
    sw = runner.execute(r, write=False)
    t = sw.tables["sweep"].set_index("frequency_hz")
    o = out.tables["observations"]
    o = o[o["model"] == "added-mass"].set_index("observation")["value"]
    # the 20 Hz point is the identification's swimming observation, run under the same set
    assert t.loc[20.0, "mean_ascent_speed_mps"] * 100 == pytest.approx(o["fig-s2a-ascent-2cm-s"], rel=1e-9)
    assert t.loc[25.0, "mean_ascent_speed_mps"] * 100 == pytest.approx(o["movie-s6-high-frequency-ascends"],
                                                                       rel=1e-9)
    stable = t.index[t["stable"].astype(bool)]
    low = sw.values["stable_band_low"]
    assert (np.isnan(low) and len(stable) == 0) or low == stable.min()
    # the identified set here is the test's own file given at run time: the engine ranks that as user data,
    # above the analysis's own "calibrated"
    assert sw.result.values["resonant_ascent_speed"].basis == "user-data"


@pytest.mark.slow
def test_reference_reruns_pair_with_screened_rows_and_give_the_identified_set(searched):
    _, out, _ = searched
    smp, best = out.tables["samples"], out.tables["best"]
    for model in ("paper", "added-mass"):
        d = smp[smp["model"] == model].set_index("sample")
        ref = d[d["stage"] == "reference"]
        assert len(ref) >= 1
        # each reference row reruns a search point of the same model with the same unknowns and drive
        scr = d.loc[ref["of_sample"]]
        assert set(scr["stage"]) == {"search"}
        cols = [c for c in d.columns if c.startswith("actuator_amplitude") or c.startswith("pivot_height")]
        assert np.allclose(ref[cols].to_numpy(float), scr[cols].to_numpy(float), rtol=1e-12)
        # the identified set is one of the reference rows
        b = best[(best["model"] == model) & (best["parameter"] == "pivot_height")]["value"].iloc[0]
        assert np.isclose(ref["pivot_height_mm"].to_numpy(float), b, rtol=1e-9).any()
    acc = out.tables["accuracy"]
    assert set(acc["model"]) == {"paper", "added-mass"} and (acc["pairs"] >= 1).all()
    assert list(acc.columns) == ["model", "quantity", "pairs", "max_abs_error", "median_abs_error", "unit",
                                 "verdict_flips"]


@pytest.mark.slow
def test_screening_error_is_zero_when_screening_runs_at_the_reference_settings(tmp_path, monkeypatch):
    """(Run with commit, into a copy of experiments/: the committed files are replaced, and each one
    replaced is named with the seed and starts of the identification it held.)"""
    from beerepro.engine.store.layout import EXPERIMENTS_DIR_ENV

    exp = _copy_of_experiments(tmp_path)
    monkeypatch.setenv(EXPERIMENTS_DIR_ENV, str(exp))
    old = json.loads((exp / "data" / "swim_identified.json").read_text())
    same = {"screen_rtol": 1e-4, "screen_paper_solver": "RK45", "paper_rtol": 1e-4, "rtol": 1e-4}
    out, files, replaced = api.identify("swim", starts=1, seed=3, results=tmp_path / "r", commit=True,
                                        params={**RUN, **OBS, **SEARCH, "confirm_samples": 1, **same})
    assert all(f.parent == exp / "data" for f in files)
    assert set(replaced) == {str(f) for f in files}
    assert set(replaced.values()) == {f"seed {old['seed']}, {old['starts']} starts"}
    assert json.loads((exp / "data" / "swim_identified.json").read_text())["seed"] == 3
    acc = out.tables["accuracy"]
    assert (acc["pairs"] >= 1).all()
    # the same runs again, up to the unit round trip of the table's columns
    assert np.nanmax(acc["max_abs_error"].to_numpy(float)) < 1e-6
    assert (acc["verdict_flips"] == 0).all()


@pytest.mark.slow
def test_the_lift_in_air_is_read_over_tiny_changes_of_the_drive():
    """Movie S1's observation under the committed paper set: the ratio of one run depends on the last digits
    of the drive (the hinge beats on its stop), so it is judged on the median of runs within 1e-9 of it; with
    no change at all, every run gives the same ratio."""
    from beerepro.analyses.text_s5_identify import IdentifyParams, identified_values, model_settings
    from beerepro.physics.identify import observations as ob

    r = runner.prepare("swim-identify")
    p = IdentifyParams(**{k: v for k, v in r.params.items() if k in IdentifyParams.__dataclass_fields__})
    best = pd.read_csv(EXPERIMENTS / "data" / "swim_identified.csv")
    job = (model_settings(p, 0.0), identified_values(best, "paper"), p)
    same = ob.lift_spread(job + ((0.0, 0.0, 0.0),))
    assert same["p05"] == same["median"] == same["p95"] and same["failed"] == 0
    spread = ob.lift_spread(job + (tuple(1e-9 * np.linspace(-1, 1, 5)),))
    assert spread["p05"] <= spread["median"] <= spread["p95"] and spread["runs"] == 5


@pytest.mark.slow
def test_a_fit_on_the_movies_searches_the_drive_and_predicts_fig_s2(tmp_path):
    """Issue 23, item 6: fitted to Movies S1, S5 and S6 alone, the drive is an unknown of the search (never
    solved), there is no 9 Hz front, the files carry the fit in their names, and the claims of Fig. S2, which
    the fit did not use, are predictions (fitted to nothing), while the fitted ones are round trips."""
    from beerepro.physics.identify.observations import FITS

    out, files, _ = api.identify("swim", starts=2, seed=5, results=tmp_path, params={**RUN, **OBS, **SEARCH},
                                 reading="movies")
    assert [f.name for f in files] == [f.replace("swim_identified", "swim_identified_movies") for f in FILES] + [
        "swim_identified_movies.json"]
    assert json.loads(files[-1].read_text())["fit_on"] == "movies"
    s = out.tables["samples"]
    search = s[s["stage"] == "search"]
    assert (search["drive_runs"] == 0).all()                     # never solved
    assert search["actuator_amplitude_unm"].nunique() > 1        # but searched
    assert out.tables["front"].empty
    for r in out.claims.itertuples():
        fitted = set(filter(None, str(r.fitted_to).replace("nan", "").split(";")))
        if "-predicts-" in r.claim_id:
            assert not fitted, r.claim_id
            assert r.verdict in ("reproduced", "discrepancy", "not-checkable")
        elif "-fits-" in r.claim_id:      # one observation the fit holds: a round trip on that one
            observed = r.claim_id.split("-fits-", 1)[1].rsplit("-paper", 1)[0].rsplit("-added-mass", 1)[0]
            assert fitted == {observed} and observed in FITS["movies"], r.claim_id
            assert r.verdict != "reproduced"
        else:                             # feasible: every observation the fit holds
            assert fitted == set(FITS["movies"]), r.claim_id
            assert r.verdict != "reproduced"


def test_a_search_does_not_need_the_files_it_writes(tmp_path):
    """The search of a reading that was never committed starts without its files; a check of it is refused
    in one line naming the missing file."""
    from beerepro.engine.store.layout import EXPERIMENTS_DIR_ENV

    exp = _copy_of_experiments(tmp_path)
    for f in (exp / "data").glob("swim_identified_movies*"):
        f.unlink()
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(EXPERIMENTS_DIR_ENV, str(exp))
        resolved = runner.prepare("swim-identify-movies", {"search": True}, reads_inputs=False)
        assert "identified" not in resolved.inputs
        with pytest.raises(SpecError, match="data file not found.*swim_identified_movies.csv"):
            runner.prepare("swim-identify-movies")


def test_the_readings_specs_are_what_their_generator_writes(tmp_path):
    """swim-identify-<reading>.yaml are written from swim-identify.yaml (tools/identify_holdout_specs.py): the
    committed ones must be what it writes now, so an edit of the box or the settings reaches every reading."""
    import shutil
    import subprocess
    import sys

    from ..conftest import REPO

    (tmp_path / "experiments").mkdir()
    shutil.copy(EXPERIMENTS / "swim-identify.yaml", tmp_path / "experiments")
    subprocess.run([sys.executable, str(REPO / "tools" / "identify_holdout_specs.py"), str(tmp_path)], check=True,
                   capture_output=True)
    written = sorted(p.name for p in (tmp_path / "experiments").glob("swim-identify-*.yaml"))
    assert written == sorted(p.name for p in EXPERIMENTS.glob("swim-identify-*.yaml"))
    for name in written:
        assert (tmp_path / "experiments" / name).read_bytes() == (EXPERIMENTS / name).read_bytes(), name


def test_the_body_variant_adds_flat_plate_inertia_in_water_only():
    """physics.dynamics.params.body_added_inertia by hand, and IdentifyParams.robot_params adding it to the
    pitch and roll inertia in proportion to the fluid's density (0 when the variant is off)."""
    import math
    from dataclasses import replace

    from beerepro.analyses.text_s5_identify import IdentifyParams
    from beerepro.physics.dynamics.params import body_added_inertia

    # a 20 mm body, 120 mm^2 sides, in water: pi * 1000 * 0.02^3 * 120e-6 / 128 = 2.356e-8 kg m^2, about 3x the
    # dry pitch inertia of 8e-9
    ixx, iyy = body_added_inertia(1000.0, 0.02, 120e-6, 150e-6)
    assert iyy == pytest.approx(math.pi * 1000 * 0.02 ** 3 * 120e-6 / 128, rel=1e-12)
    assert ixx == pytest.approx(iyy * 150 / 120, rel=1e-12)  # roll moves the side normal to y_b
    assert body_added_inertia(0.0, 0.02, 120e-6, 120e-6) == (0.0, 0.0)
    assert body_added_inertia(1000.0, 0.04, 120e-6, 120e-6)[1] == pytest.approx(8 * iyy * 120 / 120)  # L^3
    p = api.show("swim-identify").params
    base = IdentifyParams(**{k: v for k, v in p.items() if k in IdentifyParams.__dataclass_fields__})
    off = base.robot_params()
    on = replace(base, body_added_inertia=1.0).robot_params()
    add = body_added_inertia(base.fluid_density, base.body_length, base.body_area_x, base.body_area_y)
    assert on.body_inertia[1] == pytest.approx(off.body_inertia[1] + add[1], rel=1e-12)
    assert on.body_inertia[0] == pytest.approx(off.body_inertia[0] + add[0], rel=1e-12)
    assert on.body_inertia[2] == off.body_inertia[2]
    air = replace(base, body_added_inertia=1.0, fluid_density=1.2).robot_params()
    assert air.body_inertia[1] - off.body_inertia[1] == pytest.approx(add[1] * 1.2 / base.fluid_density, rel=1e-9)


@pytest.mark.slow
def test_a_search_of_one_model_leaves_the_other_models_claims_undecided(tmp_path):
    """models: paper on a spec whose claims name both models: the run completes after its search (it used to
    fail on the missing values then, losing the search), and the shipped model's claims are undecided."""
    out, _, _ = api.identify("swim", starts=2, seed=5, results=tmp_path, params={**RUN, **OBS, **SEARCH,
                                                                                 "models": "paper"})
    assert set(out.tables["samples"]["model"]) == {"paper"}
    c = out.claims.set_index("claim_id")
    assert (c.loc[[i for i in c.index if "added-mass" in i], "verdict"] == "not-checkable").all()
    assert np.isnan(out.values["feasible_added_mass"])


BOUND_INPUTS = ("\n  bound_identified:\n    path: data/swim_identified_pitch-bound.csv\n"
                "  bound_samples:\n    path: data/swim_identified_pitch-bound_samples.csv\n"
                "  bound_starts:\n    path: data/swim_identified_pitch-bound_starts.csv\n"
                "  bound_front:\n    path: data/swim_identified_pitch-bound_front.csv\n")


def _stated(text: str, values: dict) -> str:
    """A spec's text with each of ``values`` (name -> value as YAML writes it) stated as the parameter's value."""
    import re

    for k, v in values.items():
        text, n = re.subn(rf"(?m)^(  {k}: \{{value: )[^,}}]+", rf"\g<1>{v}", text)
        assert n == 1, k
    return text


@pytest.mark.slow
def test_a_converged_bound_decides_the_identification_and_only_for_its_own_box(tmp_path):
    """Issue 23, item 3: the bound (Fig. S2 alone, the drive solved below the band) run until every start
    plateaus, on a pitch limit no set can meet, decides its own conclusion (0) and, committed, swim-identify's:
    a search that found nothing and converged nowhere is then infeasible, with the bound named as the reason.
    Any other range of an unknown, or a changed physics parameter, and the bound no longer applies."""
    import subprocess
    import sys

    from beerepro.engine.store.layout import EXPERIMENTS_DIR_ENV

    exp = _copy_of_experiments(tmp_path)
    spec = exp / "swim-identify.yaml"
    # the short coarse runs and a pitch limit no set meets, stated in swim-identify.yaml itself, and the bound's
    # spec written from it as the shipped one is, so that the two share their physics and box
    text = _stated(spec.read_text(encoding="utf-8"), {**RUN, **OBS, "pitch_limit": "0.001 deg"})
    spec.write_text(text, encoding="utf-8")
    subprocess.run([sys.executable, str(REPO / "tools" / "identify_holdout_specs.py"), str(tmp_path)], check=True,
                   capture_output=True)
    budget = {k: v for k, v in SEARCH.items() if k not in ("drive_target_speed", "front_low", "front_high")}
    bound = {**budget, "models": "added-mass", "refine_starts": 0, "start_evaluations": 40,
             "drive_target_speed": "0.5 cm/s", "plateau_generations": 1, "plateau_tolerance": 1.0}
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(EXPERIMENTS_DIR_ENV, str(exp))
        out, _, _ = api.identify("swim", reading="pitch-bound", starts=2, seed=5, results=tmp_path / "r",
                                 params=bound, commit=True)
        assert set(out.tables["starts"]["stop"]) == {"plateau"}
        assert "drive_shortfall" in out.tables["samples"].columns
        assert out.values["starts_converged_added_mass"] == 2.0
        assert out.values["feasible_added_mass"] == 0.0, " ".join(out.result.notes)[-700:]
        c = out.claims.set_index("claim_id")
        assert c.loc["pitch-bound-feasible-added-mass", "verdict"] == "discrepancy"  # a fit that cannot reach it
        assert all(line.strip() in text for line in BOUND_INPUTS.splitlines())  # swim-identify reads the bound
        got = runner.execute(runner.prepare("swim-identify", {"models": "added-mass"}), write=False)
        assert got.values["feasible_added_mass"] == 0.0, got.result.notes
        assert "no set can meet Fig. S2" in " ".join(got.result.notes)
        c = got.claims.set_index("claim_id")
        assert c.loc["identify-feasible-added-mass", "verdict"] == "discrepancy"
        # a physics parameter changed: the bound was not made for it
        got = runner.execute(runner.prepare("swim-identify", {"models": "added-mass", "strips": 10}), write=False)
        assert np.isnan(got.values["feasible_added_mass"])
        assert "does not apply: strips changed" in " ".join(got.result.notes)
        # another box: this spec's pivot height runs over a range the bound did not search
        spec.write_text(spec.read_text(encoding="utf-8").replace("range: [7 mm, 12 mm]", "range: [7 mm, 11 mm]"),
                        encoding="utf-8")
        got = runner.execute(runner.prepare("swim-identify", {"models": "added-mass"}), write=False)
        assert np.isnan(got.values["feasible_added_mass"])
        assert "searched another range of pivot_height" in " ".join(got.result.notes)


@pytest.mark.slow
def test_a_bound_whose_drive_sits_inside_the_band_bounds_nothing(tmp_path):
    """The bound's premise: its points rise slower than the band's lower edge.  Solved for 1.5 cm/s, inside the
    band, the same converged search decides nothing, and says why."""
    bound = {**RUN, **OBS, **SEARCH, "models": "added-mass", "pitch_limit": "0.001 deg", "refine_starts": 0,
             "drive_target_speed": "1.5 cm/s", "speed_tolerance": "0.05 cm/s", "start_evaluations": 40,
             "plateau_generations": 1, "plateau_tolerance": 1.0}
    out, _, _ = api.identify("swim", reading="pitch-bound", starts=2, seed=5, results=tmp_path, params=bound)
    assert out.values["starts_converged_added_mass"] == 2.0
    assert np.isnan(out.values["feasible_added_mass"])
    assert "inside Fig. S2 A's band" in " ".join(out.result.notes)
