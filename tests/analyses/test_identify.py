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

from ..conftest import EXPERIMENTS

# short runs of a coarse model (the frequencies are raised so that the short runs hold whole periods)
RUN = {"duration": "0.1 s", "steady_periods": 1, "strips": 4, "samples_per_period": 10}
OBS = {"swim_frequency": "20 Hz", "low_frequency": "10 Hz", "high_frequency": "25 Hz", "flight_duration": "0.01 s"}
SEARCH = {"refine_starts": 1, "refine_evaluations": 2, "refine_dimensions": 1}


@pytest.fixture(scope="module")
def searched(tmp_path_factory):
    d = tmp_path_factory.mktemp("identify")
    out, files = api.identify("swim", samples=3, seed=5, results=d / "results", data_dir=d / "data",
                              params={**RUN, **OBS, **SEARCH})
    return d, out, files


@pytest.mark.slow
@pytest.mark.figures
def test_identify_writes_the_committed_sets_format(searched):
    d, out, files = searched
    names = [f.name for f in files]
    assert names == ["swim_identified.csv", "swim_identified_samples.csv", "swim_identified.json"]
    for f in names[:2]:
        shipped = (EXPERIMENTS / "data" / f).read_text(encoding="utf-8").splitlines()[0]
        assert (d / "data" / f).read_text(encoding="utf-8").splitlines()[0] == shipped, f
    meta = json.loads((d / "data" / "swim_identified.json").read_text())
    assert meta["seed"] == 5 and meta["samples"] == 3
    assert {"beerepro", "numpy", "scipy", "SALib"} <= set(meta["versions"])
    # the search is an overridden run (search: true), so its manifest does not call it the shipped default
    run_manifest = json.loads((d / "results" / "swim-identify" / "manifest.json").read_text())
    assert run_manifest["shipped_default"] is False and run_manifest["overrides"]["search"] is True
    for t in ("samples", "best", "observations", "sensitivity", "trajectories", "accuracy"):
        assert (d / "results" / "swim-identify" / "tables" / f"{t}.csv").is_file(), t
    for fig in ("identify_pairs", "identify_pareto", "identify_trajectories"):
        assert (d / "results" / "swim-identify" / "figures" / f"{fig}.png").is_file(), fig


@pytest.mark.slow
def test_figures_name_units_as_a_reader_writes_them_and_keep_keys_off_the_points(searched):
    """The pairwise scatter labels each unknown with its declared unit (µN·m, not the column slug 'unm') and
    shows each unknown's distribution on the diagonal (bars, not the x = x line); the Pareto figure's axes say
    they are residuals and its key is in the title line, so no legend sits on a panel's points."""
    from beerepro.engine.store.reader import Stored
    from beerepro.params import declarations
    from beerepro.plots.text_s5_identify import _unit_text, identify_pairs, identify_pareto

    d, _, _ = searched
    s = Stored.read(d / "results" / "swim-identify", runner.prepare("swim-identify").analysis.build_params)
    assert _unit_text("uN*m/rad") == "µN·m/rad" and _unit_text("mg*mm^2") == "mg·mm²" and _unit_text("mm") == "mm"
    decl = declarations(type(s.params))
    fig = identify_pairs(s)
    labels = [t.replace("\n", " ") for ax in fig.axes for t in (ax.get_xlabel(), ax.get_ylabel()) if t and t != "runs"]
    assert labels
    for flat in labels:
        name = max((n for n in decl if flat.startswith(n.replace("_", " "))), key=len, default=None)
        assert name is not None, flat
        unit = decl[name].unit
        assert flat == name.replace("_", " ") + ("" if unit == "1" else f" ({_unit_text(unit)})"), flat
    diagonal = [ax for ax in fig.axes if ax.patches]
    assert diagonal and all(not ax.get_lines() for ax in diagonal)
    fig = identify_pareto(s)
    assert not fig.legends and all(ax.get_legend() is None for ax in fig.axes)
    assert all(ax.get_ylabel().startswith("residual") for ax in fig.axes if ax.get_ylabel())


@pytest.mark.slow
def test_tables_have_the_columns_users_read(searched):
    _, out, _ = searched
    best, obs, smp = out.tables["best"], out.tables["observations"], out.tables["samples"]
    assert list(best.columns) == ["model", "parameter", "value", "unit", "range_low", "range_high"]
    assert list(obs.columns) == ["model", "observation", "target", "tolerance", "best_value", "unit", "satisfied"]
    assert set(best["model"]) == {"paper", "added-mass"}
    u = best[best["parameter"] != "wing_added_mass"]
    assert np.all((u["value"] >= u["range_low"]) & (u["value"] <= u["range_high"]))
    assert (smp["stage"] == "lhs").sum() == 6  # 3 samples x 2 models
    assert "actuator_amplitude_unm" in smp.columns and "feasible" in smp.columns
    # the claims say whether a feasible set exists, per model, with the evidence in the note
    c = out.claims.set_index("claim_id")
    assert "Latin-hypercube samples" in c.loc["identify-feasible-paper", "note"]


@pytest.mark.slow
@pytest.mark.parametrize("model", ["paper", "added-mass"])
def test_best_set_reproduces_through_run_swim(searched, tmp_path, model):
    _, out, _ = searched
    best = out.tables["best"]
    sets = []
    for r in best[best["model"] == model].itertuples():
        sets += ["--set", f"{r.parameter}={r.value!r}" + ("" if r.unit == "1" else f" {r.unit}")]
    fast = [a for k, v in {**RUN, "frequency": OBS["swim_frequency"]}.items() for a in ("--set", f"{k}={v}")]
    res = CliRunner().invoke(main, ["run", "swim", "--results", str(tmp_path)] + fast + sets)
    assert res.exit_code == 0, res.output
    (folder,) = (tmp_path / "runs").glob("swim-*")  # a run with --set has its own folder
    summ = pd.read_csv(folder / "tables" / "summary.csv").iloc[0]
    o = out.tables["observations"]
    o = o[o["model"] == model].set_index("observation")["best_value"]
    assert summ["mean_ascent_speed_mps"] * 100 == pytest.approx(o["fig-s2a-ascent-2cm-s"], rel=1e-9, abs=1e-12)
    assert summ["pitch_amplitude_deg"] == pytest.approx(o["fig-s2b-pitch-under-5deg"], rel=1e-9, abs=1e-12)


@pytest.mark.slow
def test_check_mode_runs_the_committed_set_again(searched):
    d, out, _ = searched
    r = runner.prepare("swim-identify", {**RUN, **OBS}, inputs={"identified": d / "data" / "swim_identified.csv",
                                                                "samples": d / "data" / "swim_identified_samples.csv"})
    again = runner.execute(r, write=False)
    a = again.tables["observations"]["best_value"].to_numpy(float)
    b = out.tables["observations"]["best_value"].to_numpy(float)
    assert a == pytest.approx(b, rel=1e-9, nan_ok=True)


def test_unknown_model_and_bad_sample_count_are_one_line_errors(tmp_path):
    with pytest.raises(SpecError, match="nothing to identify"):
        api.identify("fly", data_dir=tmp_path)
    r = CliRunner().invoke(main, ["identify", "swim", "--samples", "1", "--results", str(tmp_path)])
    assert r.exit_code == 2
    assert not any(tmp_path.iterdir())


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
    o = o[o["model"] == "added-mass"].set_index("observation")["best_value"]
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
        # each reference row reruns a screened row of the same model with the same unknowns
        scr = d.loc[ref["of_sample"]]
        assert set(scr["stage"]) <= {"lhs"} | {s for s in scr["stage"] if s.startswith("refine-")}
        cols = [c for c in d.columns if c.startswith("actuator_amplitude") or c.startswith("pivot_height")]
        assert np.allclose(ref[cols].to_numpy(float), scr[cols].to_numpy(float), rtol=1e-12)
        # the identified set is one of the reference rows
        b = best[(best["model"] == model) & (best["parameter"] == "pivot_height")]["value"].iloc[0]
        assert np.isclose(ref["pivot_height_mm"].to_numpy(float), b, rtol=1e-9).any()
    acc = out.tables["accuracy"]
    assert set(acc["model"]) == {"paper", "added-mass"} and (acc["pairs"] >= 1).all()
    assert list(acc.columns) == ["model", "observation", "pairs", "max_abs_error", "median_abs_error", "unit",
                                 "scale", "max_error_over_scale", "verdict_flips"]


@pytest.mark.slow
def test_screening_error_is_zero_when_screening_runs_at_the_reference_settings(tmp_path):
    same = {"screen_rtol": 1e-4, "screen_paper_solver": "RK45", "paper_rtol": 1e-4, "rtol": 1e-4,
            "confirm_samples": 1, "accuracy_samples": 1}
    out, _ = api.identify("swim", samples=2, seed=3, results=tmp_path / "r", data_dir=tmp_path / "d",
                          params={**RUN, **OBS, **SEARCH, "refine_starts": 0, **same})
    acc = out.tables["accuracy"]
    assert (acc["pairs"] >= 1).all()
    # the same runs again, up to the unit round trip of the table's columns
    assert np.nanmax(acc["max_error_over_scale"].to_numpy(float)) < 1e-5
    assert (acc["verdict_flips"] == 0).all()


def _committed_air_run(model, *, rtol, nudge=0.0):
    """Lift-to-weight of the committed identified set of ``model`` in the clamped run in air."""
    from dataclasses import replace

    from beerepro.analyses.text_s5_identify import IdentifyParams, identified_values
    from beerepro.physics.dynamics import runs

    r = runner.prepare("swim-identify")
    p = IdentifyParams(**{k: v for k, v in r.params.items() if k in IdentifyParams.__dataclass_fields__})
    best = pd.read_csv(EXPERIMENTS / "data" / "swim_identified.csv")
    s = replace(p, **identified_values(best, model))
    P = s.robot_params()
    air = replace(P, frequency=p.flight_frequency, fluid_density=p.air_density,
                  actuator_amplitude=P.actuator_amplitude * (1.0 + nudge))
    return runs.hover(air, replace(s, duration=p.flight_duration, solver="RK45", rtol=rtol),
                      clamp_body=True).lift_to_weight


@pytest.mark.slow
def test_finding_the_paper_models_air_run_is_sensitive_to_its_inputs():
    """docs/dynamics.md: a 1e-13 change of the drive moves the paper model's lift in air by a sizeable
    fraction of the weight, at any tolerance; the shipped model's converges as the tolerance tightens."""
    for rtol in (1e-4, 1e-8):
        a, b = _committed_air_run("paper", rtol=rtol), _committed_air_run("paper", rtol=rtol, nudge=1e-13)
        assert abs(a - b) > 0.05, (rtol, a, b)
        assert min(a, b) >= 1.0  # the verdict (lift >= weight) holds over the spread
    a, b = _committed_air_run("added-mass", rtol=1e-8), _committed_air_run("added-mass", rtol=1e-8, nudge=1e-13)
    assert abs(a - b) < 1e-3
