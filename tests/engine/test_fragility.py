"""beerepro fragility: each sample is an ordinary run of the engine, independent of its batch-mates;
the tables, the robustness column, the committed samples and the summary the report reads."""
from __future__ import annotations

import json
import shutil

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

import beerepro.api as api
from beerepro.cli import main
from beerepro.engine.fragility import design as frag
from beerepro.engine.fragility import io as fio
from beerepro.engine.store.committed import committed_paths
from beerepro.engine.run import runner
from beerepro.engine.store.layout import EXPERIMENTS_DIR_ENV
from beerepro.engine.run.sweep import ProcessExecutor, SerialExecutor

from ..conftest import EXPERIMENTS


#: the gas state of Text S1 read as the span of STP's definitions (0-25 °C, 1 bar-1 atm), as a user may: the
#: shipped spec states STP, so only this copy has a numeric assumption that moves the ideal energy
RANGED_GAS = """assumptions:
  gas_temperature: {value: 273.15 K, range: [273.15 K, 298.15 K], source: "STP read as 0-25 °C"}
  gas_pressure: {value: 101325 Pa, range: [100000 Pa, 101325 Pa], source: "STP read as 1 bar - 1 atm"}
"""


def _ranged_text_s1(folder) -> None:
    spec = folder / "text-s1.yaml"
    text = spec.read_text()
    for name in ("gas_temperature", "gas_pressure"):
        text = "\n".join(ln for ln in text.split("\n") if not ln.startswith(f"  {name}:"))
    assert "assumptions:\n" in text
    spec.write_text(text.replace("assumptions:\n", RANGED_GAS, 1))


@pytest.fixture(autouse=True)
def experiments(tmp_path, monkeypatch):
    """A copy of experiments/ in which text-s1 samples its gas state; commits land in the copy."""
    d = tmp_path / "experiments"
    shutil.copytree(EXPERIMENTS, d)
    _ranged_text_s1(d)
    monkeypatch.setenv(EXPERIMENTS_DIR_ENV, str(d))
    return d


def test_the_shipped_spec_states_the_gas_state_and_the_copy_samples_it(experiments):
    assert "gas_temperature" in api.show(EXPERIMENTS / "text-s1.yaml").spec.params
    assert not api.show(EXPERIMENTS / "text-s1.yaml").spec.assumptions.get("gas_temperature")
    assert api.show("text-s1").spec.assumptions["gas_temperature"].range


def test_a_sample_is_the_run_with_those_values():
    """A sample's verdicts are those of `run` with the sampled values given as overrides."""
    p = frag.plan("text-s1", samples=3, seed=5)
    job = frag.jobs(p)[2]  # the second drawn sample
    got = frag.evaluate_sample(job)
    ref = runner.execute(runner.prepare("text-s1", job[1]), write=False).result.claims
    assert [(c, v) for c, v, _ in got] == list(zip(ref["claim_id"], ref["verdict"]))
    assert job[1]["gas_temperature"] != p.resolved.params["gas_temperature"]  # it really was moved


@pytest.mark.slow
def test_sample_verdicts_do_not_depend_on_their_batch_mates(shipped_run):
    """fig-s12 solves its sweep in vectorised batches: a sample run alone, in a serial batch and on a
    process pool beside other samples gives the same verdicts and values, bit for bit.  The samples take
    the default run's dependency map, as `fragility` hands it to them (each tracing its own would cost
    two thirds of every run and test nothing of the batches)."""
    from beerepro.engine.run import runner

    p = frag.plan("fig-s12", samples=3, seed=11)
    js = frag.jobs(p, runner.dependency_map(shipped_run("fig-s12").result))
    alone = frag.evaluate_sample(js[2])
    serial = SerialExecutor().map(frag.evaluate_sample, js[1:])
    pool = ProcessExecutor(2).map(frag.evaluate_sample, [js[3], js[2], js[1]])
    def same(rows):  # NaN (an undecided value) equals NaN here: bit for bit, not IEEE comparison
        return [(c, v, "nan" if x != x else x) for c, v, x in rows]

    assert same(serial[1]) == same(alone)
    assert same(pool[1]) == same(alone)
    assert same(serial[2]) == same(pool[0]) and same(serial[0]) == same(pool[2])
    assert len({str(x) for x in serial}) == 3  # three different samples: the comparison can fail


@pytest.mark.slow
def test_fragility_tables_and_robustness(results):
    out, = api.fragility("text-s1", samples=12, seed=2, results=results)
    d = results / "text-s1" / "fragility"
    table = pd.read_csv(d / "tables" / "fragility.csv", keep_default_na=False)
    assert list(table.columns) == frag.FRAGILITY_COLUMNS
    sens = pd.read_csv(d / "tables" / "sensitivity.csv")
    assert list(sens.columns) == ["claim_id", "assumption", "s1", "st"]
    assert set(sens["assumption"]) == {"gas_temperature", "gas_pressure", "onset_voltage"}
    assert ((sens["s1"] >= 0) & (sens["s1"] <= sens["st"] + 1e-12) & (sens["st"] <= 1)).all()
    samples = pd.read_csv(d / "tables" / "samples.csv", keep_default_na=False)
    claims = pd.read_csv(results / "text-s1" / "claims.csv", keep_default_na=False)
    assert list(claims["verdict"]) == list(table["verdict_default"])
    m = json.loads((d / "manifest.json").read_text())
    for row in table.itertuples():
        s = samples[(samples["claim_id"] == row.claim_id) & (samples["sample"] >= 0)]
        assert len(s) == 12
        agree = float((s["verdict"] == row.verdict_default).mean())
        got = float(claims.set_index("claim_id").loc[row.claim_id, "robustness"])
        assert got == pytest.approx(agree)
        shares = row.share_reproduced + row.share_discrepancy + row.share_erratum
        assert shares == pytest.approx(1.0) or row.verdict_default == "not-checkable"
        vals = s["computed_value"].astype(float)
        assert vals.min() <= row.computed_p05 <= row.computed_p50 <= row.computed_p95 <= vals.max()
        assert (row.claim_id in m["flips"]) == (agree < 1)
        if not frag.moves(vals) and agree == 1:  # unmoved but for rounding: nothing is influential
            assert row.most_influential == "" and (sens[sens["claim_id"] == row.claim_id][["s1", "st"]] == 0).all().all()
    # the ideal energy n R T / ... rises with the gas temperature: its values move, and it is named
    ideal = table.set_index("claim_id").loc["s1-ideal-3.8j"]
    assert ideal.computed_p95 > ideal.computed_p05
    assert ideal.most_influential == "gas_temperature"
    assert (d / "figures" / "tornado.png").is_file()
    assert m["estimator"].startswith("Latin hypercube") and m["evaluations"] == 12 and m["seed"] == 2


@pytest.mark.slow
def test_same_inputs_same_bytes(results, tmp_path):
    other = tmp_path / "again"
    api.fragility("fig-s4", samples=6, seed=1, results=results)
    api.fragility("fig-s4", samples=6, seed=1, results=other)
    for name in ("fragility", "sensitivity", "samples", "design", "ranges"):
        a = (results / "fig-s4" / "fragility" / "tables" / f"{name}.csv").read_bytes()
        assert a == (other / "fig-s4" / "fragility" / "tables" / f"{name}.csv").read_bytes(), name


@pytest.mark.slow
def test_summary_names_the_fragile_verdicts_and_what_flips_them(results):
    assert api.fragility_summary(results, "text-s1") is None  # nothing run yet
    api.fragility("text-s1", samples=12, seed=2, results=results)
    s = api.fragility_summary(results, "text-s1")
    assert s["sampled"]["kind"] == "sampled" and s["sampled"]["evaluations"] == 12
    assert "sampled on" in s["sampled"]["text"]
    fragile = {c: e for c, e in s["claims"].items() if e["fragile"]}
    assert fragile, "the text-s1 energy claims move with the gas temperature of 0-25 °C"
    for c, e in fragile.items():
        assert e["robustness"] < 1 and e["flipped_by"] in {"gas_temperature", "gas_pressure", "onset_voltage"}
        assert e["text"].startswith("fragile") and e["flipped_by"] in e["text"]
    for e in s["claims"].values():
        if not e["fragile"]:
            assert e["robustness"] == 1 and e["flipped_by"] is None


@pytest.mark.slow
def test_sobol_method(results):
    out, = api.fragility("text-s1", samples=8, method="sobol", results=results)
    m = out.manifest
    assert m["evaluations"] == 8 * (3 + 2) and m["estimator"].startswith("Saltelli")
    sens = pd.read_csv(results / "text-s1" / "fragility" / "tables" / "sensitivity.csv")
    assert np.isfinite(sens[["s1", "st"]].to_numpy()).all()


@pytest.mark.slow
def test_committed_samples_round_trip(experiments, results, tmp_path):
    live, = api.fragility("text-s1", samples=6, seed=4, results=results, commit=True)
    paths = committed_paths("text-s1")
    assert all(p.is_file() for p in paths.values()) and paths["manifest"].parent == experiments / "data"
    back = tmp_path / "back"
    read, = api.fragility("text-s1", results=back, committed=True)
    assert read.manifest["origin"]["kind"] == "committed"
    for name in ("fragility", "sensitivity", "samples", "design"):
        a = (results / "text-s1" / "fragility" / "tables" / f"{name}.csv").read_bytes()
        assert a == (back / "text-s1" / "fragility" / "tables" / f"{name}.csv").read_bytes(), name
    s = api.fragility_summary(back, "text-s1")
    m = json.loads(paths["manifest"].read_text())
    assert s["sampled"]["kind"] == "committed" and s["sampled"]["date"] == m["date_of_sampling"]
    assert f"committed samples of {m['date_of_sampling']}" in s["sampled"]["text"]
    # a range that changed since makes the committed samples stale: refused, in one line
    spec = experiments / "text-s1.yaml"
    spec.write_text(spec.read_text().replace("range: [1.23 V, 2.0 V]", "range: [1.23 V, 2.5 V]"))
    with pytest.raises(api.SpecError, match="changed since"):
        api.fragility("text-s1", results=back, committed=True)


@pytest.mark.parametrize("args, says", [
    (["fragility", "table-s1"], "no assumption with a range"),
    (["fragility", "fig-s4", "--samples", "1"], "--samples"),
    (["fragility", "fig-s4", "--method", "sobol", "--samples", "6"], "power of 2"),
    (["fragility", "fig-s4", "--seed", "-1"], "--seed"),
    (["fragility", "fig-s4", "--committed"], "--committed"),
])
def test_bad_requests_exit_2_in_one_line_and_write_nothing(results, args, says, experiments):
    r = CliRunner().invoke(main, args + ["--results", str(results)])
    assert r.exit_code == 2, r.output
    err = r.stderr if hasattr(r, "stderr") else r.output
    assert err.count("\n") == 1 and says in err and "Traceback" not in err
    assert list(results.iterdir()) == []


def _synthetic(n=40):
    """A design over a in [0, 1] and b in [10, 20] and three claims worked by hand:
    c-a flips to reproduced where a > 0.7, c-all is reproduced only at the default point and its value
    rises with b, c-still never moves."""
    from beerepro.engine.fragility.sampling import Range, latin_hypercube

    ranges = [Range("a", 0.0, 1.0, 0.2), Range("b", 10.0, 20.0, 15.0)]
    x = latin_hypercube(ranges, n, seed=0)
    rows = [(-1, "c-a", "discrepancy", 0.2), (-1, "c-all", "reproduced", 15.0), (-1, "c-still", "erratum", 1.0)]
    for k, (a, b) in enumerate(x):
        rows += [(k, "c-a", "reproduced" if a > 0.7 else "discrepancy", a),
                 (k, "c-all", "discrepancy", b), (k, "c-still", "erratum", 1.0)]
    samples = pd.DataFrame(rows, columns=frag.SAMPLE_COLUMNS)
    design = pd.DataFrame({"sample": np.arange(n), "a": x[:, 0], "b": x[:, 1]})
    return ranges, x, samples, design


def test_summarise_hand_worked():
    ranges, x, samples, design = _synthetic()
    table, sens, flips = frag.summarise(samples, design, ranges, "lhs", {"c-a": "1", "c-all": "mm", "c-still": "1"})
    t = table.set_index("claim_id")
    above = float((x[:, 0] > 0.7).mean())
    assert t.loc["c-a", "share_reproduced"] == pytest.approx(above)
    assert t.loc["c-a", "_robustness"] == pytest.approx(1 - above)
    assert flips["c-a"]["assumption"] == "a" and flips["c-a"]["low"] > 0.7 and flips["c-a"]["samples"] == round(
        above * len(x))
    assert t.loc["c-a", "most_influential"] == "a"
    assert t.loc["c-all", "_robustness"] == 0 and flips["c-all"]["samples"] == len(x)
    assert flips["c-all"]["assumption"] == "b"  # flips everywhere: named by what moves its value
    assert t.loc["c-all", "computed_p50"] == pytest.approx(np.percentile(x[:, 1], 50))
    assert t.loc["c-all", "unit"] == "mm"
    assert "c-still" not in flips and t.loc["c-still", "most_influential"] == ""
    assert t.loc["c-still", "share_erratum"] == 1 and t.loc["c-still", "_robustness"] == 1
    s = sens.set_index(["claim_id", "assumption"])
    assert s.loc[("c-all", "b"), "s1"] > 0.95 and s.loc[("c-all", "a"), "s1"] < 0.05
    assert s.loc[("c-still", "a"), "st"] == 0


@pytest.mark.slow
def test_summary_from_committed_samples_without_a_run(experiments, results, tmp_path):
    api.fragility("text-s1", samples=6, seed=4, results=results, commit=True)
    fresh = tmp_path / "fresh"
    s = api.fragility_summary(fresh, "text-s1")  # nothing run in `fresh`: read from experiments/data/
    live = api.fragility_summary(results, "text-s1")
    assert s["sampled"]["kind"] == "committed" and s["sampled"]["evaluations"] == 6
    robust = {c: e["robustness"] for c, e in s["claims"].items()}
    assert robust == {c: e["robustness"] for c, e in live["claims"].items()}
    assert not list(fresh.glob("*"))  # and nothing written


@pytest.mark.slow
def test_stale_committed_samples_are_refused(experiments, results, tmp_path):
    api.fragility("text-s1", samples=6, seed=4, results=results, commit=True)
    path = committed_paths("text-s1")["samples"]
    df = pd.read_csv(path, keep_default_na=False)
    i = df.index[(df["sample"] == -1)][0]
    df.loc[i, "verdict"] = "erratum" if df.loc[i, "verdict"] != "erratum" else "reproduced"
    df.to_csv(path, index=False)
    with pytest.raises(api.SpecError, match="stale"):
        api.fragility("text-s1", results=tmp_path / "r2", committed=True)
    s = api.fragility_summary(results.parent / "none", "text-s1")
    assert s["sampled"]["stale"] == {}  # no run to compare with there
    # against the live run's claims.csv, the doctored claim is reported stale
    (results / "text-s1" / "fragility" / "manifest.json").unlink()
    s = api.fragility_summary(results, "text-s1")
    assert list(s["sampled"]["stale"]) == [df.loc[i, "claim_id"]]


@pytest.mark.slow
@pytest.mark.parametrize("eid", ["text-s1", "fig-s4"])
def test_samples_given_the_default_dependency_map_give_the_traced_verdicts(eid):
    """A sample that takes the default run's dependency map (no perturbation pass of its own) gets the
    verdicts and bases a run of its own would give."""
    p = frag.plan(eid, samples=4, seed=3)
    deps = runner.dependency_map(runner.execute(p.resolved, write=False).result)
    for fast, slow in zip(frag.jobs(p, deps), frag.jobs(p)):
        assert frag.evaluate_sample(fast) == frag.evaluate_sample(slow)
    r = runner.execute(runner.prepare(eid, frag.jobs(p, deps)[1][1]), write=False, dependencies=deps)
    assert r.result.dependency_pass == "given"


@pytest.mark.slow
def test_an_up_to_date_default_run_lends_its_stored_dependency_map(results, monkeypatch):
    """The default run's manifest keeps each value's traced dependencies, so fragility on an up-to-date
    run reruns nothing to trace them again, and its tables are those of a run that traced afresh."""
    api.fragility("fig-s4", samples=4, seed=2, results=results)
    first = (results / "fig-s4" / "fragility" / "tables" / "fragility.csv").read_bytes()
    stored = json.loads((results / "fig-s4" / "manifest.json").read_text())["value_depends_on"]
    traced = runner.dependency_map(runner.execute(runner.prepare("fig-s4"), write=False).result)
    assert stored == {k: list(v) for k, v in traced.items()} and any(stored.values())
    calls = []
    real = runner.execute
    monkeypatch.setattr(runner, "execute", lambda *a, **k: calls.append(k) or real(*a, **k))
    api.fragility("fig-s4", samples=4, seed=2, results=results, force=True)  # sampled again, on the stored map
    assert (results / "fig-s4" / "fragility" / "tables" / "fragility.csv").read_bytes() == first
    # the default run (found up to date) and the samples: none without write=False and dependencies=None
    assert not [k for k in calls if k.get("write") is False and k.get("dependencies") is None]


@pytest.mark.slow
def test_an_unchanged_experiment_is_not_sampled_again(results, monkeypatch):
    """Fragility runs are keyed as runs are (issue 24, item 22): the same default run and design find the stored
    samples up to date, with nothing rerun or rewritten; --force, another design, or a changed spec sample again."""
    first = api.fragility("fig-s4", samples=4, seed=2, results=results)[0]
    assert first.status == "ran"
    d = results / "fig-s4" / "fragility"
    before = {p: (p.read_bytes(), p.stat().st_mtime_ns) for p in d.rglob("*") if p.is_file()}
    claims = (results / "fig-s4" / "claims.csv").read_bytes()
    calls = []
    real = runner.execute
    monkeypatch.setattr(runner, "execute", lambda *a, **k: calls.append(k) or real(*a, **k))
    again = api.fragility("fig-s4", samples=4, seed=2, results=results)[0]
    assert again.status == "up-to-date" and not calls  # the quick check of the default run, no run, no sample
    assert again.manifest["flips"] == first.manifest["flips"] and len(again.table) == len(first.table)
    assert {p: (p.read_bytes(), p.stat().st_mtime_ns) for p in d.rglob("*") if p.is_file()} == before
    assert (results / "fig-s4" / "claims.csv").read_bytes() == claims  # its robustness column kept
    assert api.fragility("fig-s4", samples=4, seed=2, results=results, force=True)[0].status == "ran"
    assert api.fragility("fig-s4", samples=4, seed=3, results=results)[0].status == "ran"
    assert api.fragility("fig-s4", samples=4, seed=3, results=results)[0].status == "up-to-date"
    (d / "tables" / "samples.csv").unlink()  # a stored run with a file missing is not up to date
    assert api.fragility("fig-s4", samples=4, seed=3, results=results)[0].status == "ran"
    spec = runner.prepare("fig-s4").path
    text = spec.read_text()
    spec.write_text(text.replace("claims:", "# a comment\nclaims:", 1))  # the same resolved spec: still up to date
    assert api.fragility("fig-s4", samples=4, seed=3, results=results)[0].status == "up-to-date"
    spec.write_text(text.replace("n_points: 200", "n_points: 201", 1))  # another spec: the default run reruns
    assert api.fragility("fig-s4", samples=4, seed=3, results=results)[0].status == "ran"


def test_the_cheap_sampling_check_never_rules_out_a_samplable_spec(experiments):
    """fragility --all reads a spec's claims and ranged assumptions off the file (no analysis imported) before
    it resolves it: that reading may say "maybe" for a spec that is not samplable, never "no" for one that is."""
    ids = [p.stem for p in sorted(experiments.glob("*.yaml"))]
    answers = {i: (frag.may_sample(i), frag.samplable(runner.prepare(i))) for i in ids}
    assert not [i for i, (cheap, full) in answers.items() if full and not cheap]
    assert any(not cheap for cheap, _ in answers.values())  # it does rule some out (stability-map: no claims)
