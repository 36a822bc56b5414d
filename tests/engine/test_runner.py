"""Runner and store: cache, atomic writes, determinism, manifest, executors, user fits."""
import json
import shutil

import pandas as pd
import pytest

import beerepro
from beerepro.engine.run import runner
from beerepro.errors import SpecError
from dataclasses import dataclass

from beerepro.plugin import Result, analysis, figure  # as a plug-in author writes it
from beerepro.params import quantity, text
from beerepro.engine.run.sweep import ProcessExecutor, SerialExecutor, get_executor

from ..conftest import EXPERIMENTS


@dataclass(frozen=True)
class ExplodeParams:
    x: float = quantity("m", "a length")
    where: float = quantity("1", "0: in analysis, 1: in figure")


@analysis("test-explode", params=ExplodeParams)
def _explode(ctx):
    res = Result()
    res.add_table("t", pd.DataFrame({"x_m": [ctx.params.x]}))
    res.add_value("x", ctx.params.x, "m")
    if ctx.params.where == 0:
        raise RuntimeError("boom in analysis")
    return res


@figure("test-explode")
def f(stored):
    raise RuntimeError("boom in figure")


def _explode_spec(tmp_path, where):
    p = tmp_path / "explode.yaml"
    p.write_text(f"id: surface-tension\ntitle: t\nsource: {{section: x}}\nanalysis: test-explode\n"
                 f"params: {{x: 1 m, where: {where}}}\n")
    return p


@pytest.mark.slow
def test_cache_hit_miss_and_force(results):
    a = beerepro.run("fig-s4", results=results)
    assert a.status == "ran"
    b = beerepro.run("fig-s4", results=results)
    assert b.status == "up-to-date"
    assert b.tables["capillary_limit"].shape == a.tables["capillary_limit"].shape
    c = beerepro.run("fig-s4", {"contact_angle": "10 deg"}, results=results)
    assert c.status == "ran"
    assert beerepro.run("fig-s4", {"contact_angle": "10 deg"}, results=results).status == "up-to-date"
    assert beerepro.run("fig-s4", {"contact_angle": "10 deg"}, results=results, force=True).status == "ran"


@pytest.mark.slow
def test_cache_miss_when_input_bytes_change(results, tmp_path):
    exp = tmp_path / "exp"
    (exp / "data").mkdir(parents=True)
    shutil.copy(EXPERIMENTS / "table-s1.yaml", exp / "table-s1.yaml")
    shutil.copy(EXPERIMENTS / "data" / "table_s1_components.csv", exp / "data" / "table_s1_components.csv")
    spec = exp / "table-s1.yaml"
    assert beerepro.run(spec, results=results).status == "ran"
    assert beerepro.run(spec, results=results).status == "up-to-date"
    f = exp / "data" / "table_s1_components.csv"
    f.write_text(f.read_text().replace("adhesive,1,8,15", "adhesive,1,8,16"))
    out = beerepro.run(spec, results=results)
    assert out.status == "ran"
    assert out.values["total_mass_high"] == pytest.approx(171.5e-6)


@pytest.mark.slow
def test_byte_identical_csvs(tmp_path):
    r1, r2 = tmp_path / "a", tmp_path / "b"
    for root in (r1, r2):
        beerepro.run("plate-resistance", results=root)
        beerepro.run("surface-tension", results=root)
    for exp in ("plate-resistance", "surface-tension"):
        for f in sorted((r1 / exp).rglob("*.csv")):
            rel = f.relative_to(r1)
            assert f.read_bytes() == (r2 / rel).read_bytes(), rel


@pytest.mark.slow
def test_simulator_csvs_hold_no_clock_time(tmp_path):
    """swim and swim-sweep once wrote wall times into sweep.csv (wall_s) and values.csv: the same inputs
    must give the same bytes, and the clock measurements live in the manifest's timings only."""
    small = {"sweep.frequency": {"start": "9 Hz", "stop": "11 Hz", "num": 2}}
    roots = (tmp_path / "a", tmp_path / "b")
    for root in roots:
        beerepro.run("swim", results=root)
        beerepro.run("swim-sweep", small, results=root)
    csvs = sorted(roots[0].rglob("*.csv"))
    assert any("swim-sweep" in str(f) and f.name == "sweep.csv" for f in csvs) and \
        any(f.parent.name == "swim" and f.name == "values.csv" for f in csvs)
    for f in csvs:
        rel = f.relative_to(roots[0])
        assert f.read_bytes() == (roots[1] / rel).read_bytes(), rel
        head = f.read_text(encoding="utf-8").splitlines()[0].lower()
        names = head if f.name != "values.csv" else " ".join(r.split(",")[0] for r in f.read_text().splitlines())
        assert "wall" not in names and "cpu" not in names, rel
    timings = [json.loads(m.read_text())["timings"] for m in roots[0].rglob("manifest.json")]
    assert any("wall_time_per_simulated_second" in t for t in timings)
    assert any("sweep_wall_s" in t for t in timings)


@pytest.mark.slow
def test_manifest_contents(results):
    out = beerepro.run("text-s1", results=results)
    m = json.loads((out.outdir / "manifest.json").read_text())
    for key in ("params_si", "spec_hash", "cache_key", "versions", "git", "seed", "started_utc", "wall_time_s",
                "outputs"):
        assert key in m
    assert m["params_si"]["chamber_volume"]["value"] == pytest.approx(4.5e-7)
    assert m["params_si"]["chamber_volume"]["unit"] == "m^3"
    assert m["versions"]["beerepro"] == beerepro.__version__
    assert {"commit", "dirty"} <= set(m["git"])
    assert "values.csv" in m["outputs"] and "claims.csv" in m["outputs"]


@pytest.mark.slow
@pytest.mark.figures  # where=1 fails in drawing a figure
@pytest.mark.parametrize("where", [0, 1])
def test_failed_run_leaves_previous_results_untouched(tmp_path, results, where):
    beerepro.run("surface-tension", results=results)
    before = {p: p.read_bytes() for p in (results / "surface-tension").rglob("*") if p.is_file()}
    with pytest.raises(RuntimeError, match="boom"):
        beerepro.run(_explode_spec(tmp_path, where), results=results)
    after = {p: p.read_bytes() for p in (results / "surface-tension").rglob("*") if p.is_file()}
    assert after == before
    # no temp folders left behind (the hidden lock file of the folder stays)
    # (a user's spec with a shipped id runs under runs/, which holds no folder after the failure)
    assert sorted(p.name for p in results.iterdir() if not p.name.endswith(".lock")) in (
        ["surface-tension"], ["runs", "surface-tension"])
    assert not [p for p in (results / "runs").glob("*") if not p.name.endswith(".lock")]


def test_user_error_writes_nothing(results):
    with pytest.raises(SpecError):
        beerepro.run("fig-s4", {"surface_tension": "3 m"}, results=results)
    assert list(results.iterdir()) == []


@pytest.mark.slow
def test_executors_give_the_same_table():
    r = runner.prepare("surface-tension")
    a = runner.execute(r, executor=SerialExecutor(), write=False)
    b = runner.execute(r, executor=ProcessExecutor(2), write=False)
    pd.testing.assert_frame_equal(a.tables["surface_budget"], b.tables["surface_budget"])
    assert len(a.tables["surface_budget"]) == 12


def test_get_executor_errors():
    with pytest.raises(SpecError):
        get_executor("nope")
    with pytest.raises(SpecError):
        get_executor("serial", scheduler="tcp://x:1")


@pytest.mark.slow
def test_user_fit_goes_to_user_folder_with_user_basis(tmp_path, monkeypatch):
    monkeypatch.setattr(runner, "default_results_root", lambda: tmp_path / "res")
    data = tmp_path / "mine.csv"  # the user's own file (not a byte copy of the shipped one: see F16)
    data.write_bytes((EXPERIMENTS / "data" / "plate_resistance_synthetic.csv").read_bytes() + b"\n")
    out = beerepro.fit("plate-resistance", {"data": data})
    assert out.outdir == tmp_path / "res" / "user" / "plate-resistance"
    c = out.claims.set_index("claim_id")
    assert c.loc["s1-r59", "basis"] == "user-data"
    assert c.loc["s1-r59", "verdict"] == "reproduced"  # a user's data are not a generator's target
    assert c.loc["s1-66pct", "basis"] == "paper"
    assert not (tmp_path / "res" / "plate-resistance").exists()


@pytest.mark.slow
def test_leftovers_of_a_killed_run_are_tidied(results):
    from beerepro.engine.store import writer

    beerepro.run("table-s1", results=results)
    dead = results / ".table-s1.tmp-999999999-dead"
    dead.mkdir()
    (dead / "half.csv").write_text("x")
    # an interrupted swap: the old folder moved aside, the new one never arrived
    (results / "table-s1").rename(results / ".table-s1.old-1234")
    writer.recover(results / "table-s1")
    assert (results / "table-s1" / "claims.csv").is_file()
    assert not dead.exists()
    assert sorted(p.name for p in results.iterdir() if not p.name.endswith(".lock")) == ["table-s1"]


def test_text_params_and_shipped_only_claims(tmp_path):
    @dataclass(frozen=True)
    class P:
        name: str = text("a point name")

    @analysis("test-text", params=P)
    def _t(ctx):
        res = Result()
        res.add_value("n", float(len(ctx.params.name)), "1")
        return res

    p = tmp_path / "t.yaml"
    p.write_text("id: t\ntitle: t\nsource: {section: x}\nanalysis: test-text\nparams: {name: 42}\n"
                 "claims:\n  - {id: c, claim: x, where: y, paper_value: 2, computed: n, shipped_only: true}\n")
    out = beerepro.run(p, write=False)
    assert out.values["n"] == 2.0  # 42 kept as the text "42"
    assert list(out.claims["claim_id"]) == ["c"]
    with pytest.raises(SpecError, match="empty"):
        beerepro.run(p, {"name": ""}, write=False)
    r = runner.prepare(p, user_fit=False)
    r.user_fit = True
    assert len(runner.execute(r, write=False).claims) == 0  # skipped on a user's fit


def test_extra_files_read_by_an_analysis_invalidate_the_cache(tmp_path, results):
    side = tmp_path / "side.txt"
    side.write_text("one")

    @dataclass(frozen=True)
    class P:
        path: str = text("f")

    @analysis("test-extra-file", params=P)
    def _t(ctx):
        res = Result()
        res.add_value("n", float(len(ctx.depends_on_file(ctx.params.path).read_text())), "1")
        return res

    p = tmp_path / "x.yaml"
    p.write_text(f"id: x\ntitle: t\nsource: {{section: s}}\nanalysis: test-extra-file\nparams: {{path: '{side}'}}\n")
    assert beerepro.run(p, results=results).status == "ran"
    assert beerepro.run(p, results=results).status == "up-to-date"
    side.write_text("three")
    out = beerepro.run(p, results=results)
    assert out.status == "ran" and out.values["n"] == 5.0
