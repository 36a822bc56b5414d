"""Error kinds and bases computed by the engine from what each value was recorded to read."""
import pickle
from dataclasses import dataclass, replace

import pandas as pd
import pytest

import beerepro
from beerepro.engine.run import depends
from beerepro.errors import SpecError
from beerepro.plugin import Result, analysis  # as a plug-in author writes it
from beerepro.params import choice, quantity

from ..conftest import EXPERIMENTS


@dataclass(frozen=True)
class BP:
    stated: float = quantity("m", "a stated length", positive=True)
    guess: float = quantity("m", "an unstated length", min=0, max=10)
    model: str = choice("a", "b", doc="an unstated model")


@analysis("test-basis", params=BP)
def _basis(ctx):
    p = ctx.params
    res = Result()
    res.add_value("stated_only", 2 * p.stated, "m")
    res.add_value("with_guess", p.stated + p.guess, "m")
    res.add_value("with_model", p.stated * (2.0 if p.model == "a" else 3.0), "m")
    res.add_value("guess_positive", float(p.guess > 0), "1", derived_from=("with_guess",))
    res.add_value("fitted", p.stated, "m", basis="calibrated")
    res.add_value("bare_flag", float(p.guess > 0), "1")  # says nothing of what it came from
    res.add_value("printed_check", float(p.stated > 0), "1", derived_from=())  # its own nudge decides
    return res


SPEC = """id: basis-test
title: t
source: {section: x}
analysis: test-basis
params: {stated: 1 m}
assumptions:
  guess: {value: 0.5 m, range: [0 m, 1 m], source: nowhere}
  model: {value: a, source: nowhere}
claims:
  - {id: c-stated, claim: x, where: y, paper_value: 3, unit: m, computed: stated_only, tolerance: {abs: 0.1}}
  - {id: c-guess, claim: x, where: y, paper_value: 3, unit: m, computed: with_guess, tolerance: {abs: 0.1}}
  - {id: c-model, claim: x, where: y, paper_value: 3, unit: m, computed: with_model, tolerance: {abs: 0.1}}
  - {id: c-derived, claim: x, where: y, paper_value: false, computed: guess_positive}
  - {id: c-bare, claim: x, where: y, paper_value: false, computed: bare_flag}
  - {id: c-check, claim: x, where: y, paper_value: false, computed: printed_check}
  - {id: c-fitted, claim: x, where: y, paper_value: 3, unit: m, computed: fitted, tolerance: {abs: 0.1}}
"""


def _as_shipped(tmp_path, monkeypatch, text, sid="basis-test"):
    """Write ``text`` as the shipped spec ``sid`` of an experiments folder of its own: only a shipped
    spec's own run can call a mismatch an erratum of the paper."""
    monkeypatch.setenv("BEEREPRO_EXPERIMENTS", str(tmp_path))
    p = tmp_path / f"{sid}.yaml"
    p.write_text(text)
    return p


def _claims(tmp_path, monkeypatch, extra=""):
    p = _as_shipped(tmp_path, monkeypatch, SPEC + extra)
    return beerepro.run(p, write=False).claims.set_index("claim_id")


def test_kind_and_basis_follow_what_each_value_read(tmp_path, monkeypatch):
    c = _claims(tmp_path, monkeypatch)
    assert c.loc["c-stated", "verdict"] == "erratum" and c.loc["c-stated", "basis"] == "paper"
    assert c.loc["c-stated", "depends_on"] == ""
    assert c.loc["c-guess", "verdict"] == "discrepancy" and c.loc["c-guess", "basis"] == "assumed"
    assert c.loc["c-guess", "depends_on"] == "guess"
    assert c.loc["c-model", "depends_on"] == "model"  # a choice is nudged to another choice
    # a yes/no verdict the nudge cannot flip rests on the value it was derived from
    assert c.loc["c-derived", "depends_on"] == "guess" and c.loc["c-derived", "verdict"] == "discrepancy"
    # a yes/no that does not say what it came from rests on every assumption the run read
    assert c.loc["c-bare", "depends_on"] == "guess;model" and c.loc["c-bare", "verdict"] == "discrepancy"
    assert c.loc["c-check", "verdict"] == "erratum" and c.loc["c-check", "depends_on"] == ""
    assert c.loc["c-fitted", "basis"] == "calibrated" and c.loc["c-fitted", "verdict"] == "discrepancy"


def test_a_mismatch_assertion_the_engine_disagrees_with_is_an_error(tmp_path, monkeypatch):
    spec = SPEC.replace("computed: with_guess, tolerance: {abs: 0.1}}",
                        "computed: with_guess, tolerance: {abs: 0.1}, mismatch: erratum}")
    p = _as_shipped(tmp_path, monkeypatch, spec)
    with pytest.raises(SpecError, match="asserts erratum.*assumed.*guess.*discrepancy"):
        beerepro.run(p, write=False)
    ok = SPEC.replace("computed: stated_only, tolerance: {abs: 0.1}}",
                      "computed: stated_only, tolerance: {abs: 0.1}, mismatch: erratum, basis: paper}")
    p.write_text(ok)
    assert beerepro.run(p, write=False).claims.set_index("claim_id").loc["c-stated", "verdict"] == "erratum"


def test_recording_params_log_reads_and_pickle_plain():
    log = set()
    r = depends.recording(BP(1.0, 0.5, "a"), log)
    assert r.stated == 1.0 and log == {"stated"}
    assert isinstance(r, BP) and replace(r, guess=0.2).guess == 0.2
    back = pickle.loads(pickle.dumps(r))
    assert type(back) is BP and back == BP(1.0, 0.5, "a")


def test_nudge_stays_inside_bounds():
    decl = beerepro.engine.spec.registry.get("test-basis").params["guess"]
    assert 0 < depends.nudged(10.0, decl) < 10.0
    assert depends.nudged(0.0, decl) > 0
    assert depends.derive_basis("paper", {"x"}, ["synthetic"]) == "synthetic"
    assert depends.derive_basis("calibrated", set(), ["synthetic"]) == "synthetic"
    assert depends.derive_basis("paper", set(), ["paper"]) == "paper"


def test_user_table_s1_file_gives_discrepancy_with_its_own_sum(tmp_path, shipped_run):
    f = tmp_path / "mine.csv"
    f.write_text("component,quantity,mass_mg_low,mass_mg_high\nwing,2,10,10\nbody,1,87.5,87.5\n")
    out = beerepro.fit("table-s1", {"data": f}, write=False).claims.set_index("claim_id")
    row = out.loc["ts1-sum-175mg"]
    assert row["verdict"] == "discrepancy" and row["basis"] == "user-data"
    assert "107.5–107.5 mg" in row["note"] and "163.5" not in row["note"]
    shipped = shipped_run("table-s1").claims.set_index("claim_id").loc["ts1-sum-175mg"]
    assert shipped["verdict"] == "erratum" and shipped["basis"] == "paper"  # the paper's own table


def test_no_shipped_spec_declares_kind_basis_or_dependencies():
    for p in EXPERIMENTS.glob("*.yaml"):
        text = p.read_text()
        for key in ("mismatch:", "depends_on:", "basis:"):
            assert key not in text, (p.name, key)


def test_pressure_on_synthetic_traces_is_synthetic_not_calibrated(shipped_run):
    c = shipped_run("pressure").claims
    assert set(c["basis"]) == {"synthetic"}
    assert all("input:data" in d for d in c["depends_on"])


def test_a_value_that_comes_out_nan_is_not_checkable_and_says_why(tmp_path, monkeypatch):
    # guess = 0 m is inside its range; with_guess / guess is then 0/0
    spec = SPEC.replace("  guess: {value: 0.5 m,", "  guess: {value: 0 m,").replace(
        "computed: with_guess, tolerance", "computed: ratio_nan, tolerance")

    @analysis("test-basis-nan", params=BP)
    def _nan(ctx):
        res = _basis(ctx)
        g = ctx.params.guess
        res.add_value("ratio_nan", (ctx.params.stated * g / g) if g else float("nan"), "m")
        return res

    p = _as_shipped(tmp_path, monkeypatch, spec.replace("analysis: test-basis", "analysis: test-basis-nan"))
    c = beerepro.run(p, write=False).claims.set_index("claim_id")
    assert c.loc["c-guess", "verdict"] == "not-checkable"
    assert c.loc["c-guess", "note"].startswith("not computed from these inputs")
    assert str(c.loc["c-guess", "computed_value"]) == "nan"
    assert c.loc["c-stated", "verdict"] == "erratum"  # the other claims are untouched
    # the same spec as a user's file (not the shipped spec of its id): no erratum of the paper
    monkeypatch.delenv("BEEREPRO_EXPERIMENTS")
    c = beerepro.run(p, write=False).claims.set_index("claim_id")
    assert c.loc["c-stated", "verdict"] == "discrepancy" and c.loc["c-stated", "basis"] == "paper"


def test_a_users_own_spec_and_data_never_give_erratum(tmp_path):
    # review F8: a copy of table-s1.yaml under the user's id, on the user's own file
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "mine.csv").write_text(
        "component,quantity,mass_mg_low,mass_mg_high\nwing,2,10,10\nbody,1,87.5,87.5\n")
    text = (EXPERIMENTS / "table-s1.yaml").read_text().replace("id: table-s1", "id: my-mass").replace(
        "path: data/table_s1_components.csv", "path: data/mine.csv")
    (tmp_path / "my-mass.yaml").write_text(text)
    c = beerepro.run(tmp_path / "my-mass.yaml", write=False).claims.set_index("claim_id")
    assert "erratum" not in set(c["verdict"])
    assert c.loc["ts1-sum-175mg", "basis"] == "user-data"
    assert c.loc["ts1-sum-175mg", "verdict"] == "discrepancy"
    # the same spec on the shipped transcription: the basis is the paper's, but it is not the shipped
    # spec's own run, so no erratum is called and the note says why
    (tmp_path / "shipped-copy.yaml").write_text(
        (EXPERIMENTS / "table-s1.yaml").read_text().replace("id: table-s1", "id: shipped-copy").replace(
            "path: data/table_s1_components.csv", f"path: {EXPERIMENTS / 'data' / 'table_s1_components.csv'}"))
    c = beerepro.run(tmp_path / "shipped-copy.yaml", write=False).claims.set_index("claim_id")
    row = c.loc["ts1-sum-175mg"]
    assert row["basis"] == "paper" and row["verdict"] == "discrepancy"
    assert "not the shipped spec's own run" in row["note"]


def test_an_overridden_stated_parameter_is_not_the_papers_number(shipped_run):
    # review F9: --set of a value the spec lists as stated
    c = beerepro.run("fig-s4", {"stated_max_radius": "2000 um"}, write=False).claims.set_index("claim_id")
    row = c.loc["s2-r500-possible"]
    assert row["basis"] != "paper" and "stated_max_radius" in row["depends_on"]
    assert row["verdict"] != "erratum"
    shipped = shipped_run("fig-s4").claims.set_index("claim_id").loc["s2-r500-possible"]
    assert "stated_max_radius" not in shipped["depends_on"]


@dataclass(frozen=True)
class JP:
    a: float = quantity("m", "an unstated length", min=0, max=1)
    b: float = quantity("m", "another", min=0, max=1)


@analysis("test-joint", params=JP)
def _joint(ctx):
    res = Result()
    # moves only when both move: (a - 0.5)(b - 0.5) is 0 under either nudge alone
    res.add_value("joint", 1.0 + 1e3 * (ctx.params.a - 0.5) * (ctx.params.b - 0.5), "m")
    return res


def test_a_value_moved_only_by_a_joint_nudge_rests_on_all_of_them(tmp_path):
    # review F10
    p = tmp_path / "j.yaml"
    p.write_text("id: joint-test\ntitle: t\nsource: {section: x}\nanalysis: test-joint\nparams: {}\n"
                 "assumptions:\n  a: {value: 0.5 m, source: nowhere}\n  b: {value: 0.5 m, source: nowhere}\n"
                 "claims:\n  - {id: c, claim: x, where: y, paper_value: 3, unit: m, computed: joint, "
                 "tolerance: {abs: 0.1}}\n")
    row = beerepro.run(p, write=False).claims.set_index("claim_id").loc["c"]
    assert row["depends_on"] == "a;b" and row["basis"] == "assumed" and row["verdict"] == "discrepancy"


def test_an_overridden_assumption_keeps_the_erratum_of_values_that_do_not_read_it(tmp_path, monkeypatch):
    # a fragility sample is a run with assumptions overridden: a value resting on stated numbers only
    # stays an erratum there, while a stated number overridden is the user's and never gives one
    p = _as_shipped(tmp_path, monkeypatch, SPEC)
    c = beerepro.run(p, {"guess": "0.7 m"}, write=False).claims.set_index("claim_id")
    assert c.loc["c-stated", "verdict"] == "erratum" and c.loc["c-stated", "depends_on"] == ""
    assert c.loc["c-guess", "verdict"] == "discrepancy"
    c = beerepro.run(p, {"stated": "1.1 m"}, write=False).claims.set_index("claim_id")
    assert c.loc["c-stated", "verdict"] == "discrepancy" and "stated" in c.loc["c-stated", "depends_on"]


def test_a_fit_on_a_copy_of_the_shipped_synthetic_file_is_still_a_round_trip(tmp_path):
    # review F16: the 59 and 98 ohm are the generator's targets; a byte copy must not make them evidence
    f = tmp_path / "p.csv"
    f.write_bytes((EXPERIMENTS / "data" / "plate_resistance_synthetic.csv").read_bytes())
    c = beerepro.fit("plate-resistance", {"data": f}, write=False).claims.set_index("claim_id")
    assert c.loc["s1-r59", "verdict"] == "not-checkable" and c.loc["s1-r59", "basis"] == "synthetic"
    # one byte changed: the user's data, and the claim is checked
    f.write_bytes(f.read_bytes() + b"\n")
    c = beerepro.fit("plate-resistance", {"data": f}, write=False).claims.set_index("claim_id")
    assert c.loc["s1-r59", "basis"] == "user-data" and c.loc["s1-r59", "verdict"] != "not-checkable"


def test_every_basis_the_counts_use_is_in_the_legend():
    """REPORT.md's legend once left out `assumed`, which its counts table has: the legend is built from the
    same list as the counts."""
    from beerepro.engine.claims.claims import BASIS_MEANING, BASIS_ORDER, basis_legend
    from beerepro.engine.store.result import BASES

    assert set(BASIS_MEANING) == set(BASIS_ORDER) == set(BASES)
    text = basis_legend()
    assert all(f"`{b}`" in text for b in BASIS_ORDER)
