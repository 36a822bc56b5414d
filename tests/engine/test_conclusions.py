"""The ledger of conclusions: each re-decided on the paper's numbers, the recomputed values and the corrected
readings, so that a mismatching claim says whether it changes what the paper concludes."""
from __future__ import annotations

import pandas as pd
import pytest
import yaml

from beerepro.engine.claims import conclusions as cc
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS

LEDGER = EXPERIMENTS / cc.LEDGER


def _claims(*rows):
    cols = ["experiment", "claim_id", "paper_value", "computed_value", "unit", "verdict", "robustness"]
    return pd.DataFrame([dict(zip(cols, r)) for r in rows], columns=cols)


VALUES = pd.DataFrame([{"experiment": "st", "name": "pull", "value": "0.00097", "unit": "N"},
                       {"experiment": "st", "name": "pull_four", "value": "0.0039", "unit": "N"},
                       {"experiment": "hv", "name": "lift", "value": "0.00139", "unit": "N"}])
CLAIMS = _claims(("e", "flight", "40-60", "53.3", "s", "reproduced", ""),
                 ("e", "flight-corrected", "40-60", "64.6", "s", "discrepancy", ""),
                 ("e", "yes", "true", "true", "1", "reproduced", "0.75"),
                 ("e", "no", "true", "false", "1", "discrepancy", ""),
                 ("e", "unknown", "true", "nan", "1", "not-checkable", ""),
                 ("e", "r59", "59", "59.1", "ohm", "reproduced", ""),
                 ("e", "r98", "98", "97.2", "ohm", "reproduced", ""),
                 ("e", "speed", "2", "2.1", "cm/s", "reproduced", ""))


def _ledger(tmp_path, entries):
    p = tmp_path / "conclusions.yaml"
    p.write_text(yaml.safe_dump({"conclusions": entries}, allow_unicode=True))
    return cc.load(p)


def _one(tmp_path, **rule):
    entry = {"id": "c", "conclusion": "x", "where": "Text S1", **rule}
    return cc.decide(_ledger(tmp_path, [entry]), CLAIMS, VALUES).iloc[0]


def test_holds_reads_the_claims_verdicts(tmp_path):
    assert _one(tmp_path, holds=["e/yes"])["status"] == "holds"
    r = _one(tmp_path, holds=["e/yes", "e/no"])
    assert (r["paper"], r["recomputed"], r["status"]) == ("holds", "fails", "changes")
    assert _one(tmp_path, holds=["e/unknown"])["status"] == "undecided"


def test_compare_and_within_in_si_on_both_readings(tmp_path):
    assert _one(tmp_path, compare=["e/r59", "<", "e/r98"])["status"] == "holds"
    r = _one(tmp_path, compare=["e/r59", ">", "e/r98"])
    assert (r["paper"], r["recomputed"], r["status"]) == ("fails", "fails", "undecided")  # wrong in both
    assert _one(tmp_path, within=["e/flight", "40 s", "1 min"])["status"] == "holds"
    assert _one(tmp_path, within=["e/speed", "1 cm/s", "3 cm/s"])["recomputed"] == "holds"  # 2.1 cm/s in SI
    assert _one(tmp_path, within=["e/speed", "0.025 m/s", "3 cm/s"])["recomputed"] == "fails"


def test_values_have_no_paper_number_so_their_paper_reading_is_as_stated(tmp_path):
    r = _one(tmp_path, compare=["st/value:pull", ">", "hv/value:lift"])
    assert (r["paper"], r["recomputed"], r["status"]) == ("as stated", "fails", "changes")
    r = _one(tmp_path, compare=["st/value:pull", ">", "hv/value:lift"], corrected={"st/value:pull": "st/value:pull_four"})
    assert (r["recomputed"], r["corrected"], r["status"]) == ("fails", "holds", "holds")


def test_a_corrected_reading_decides_and_a_wrong_number_can_flip_a_conclusion(tmp_path):
    r = _one(tmp_path, within=["e/flight", "40 s", "60 s"], corrected={"e/flight": "e/flight-corrected"})
    assert (r["paper"], r["recomputed"], r["corrected"], r["status"]) == ("holds", "holds", "fails", "changes")
    assert r["rests_on"] == "e/flight; e/flight-corrected"
    assert cc.feeds(pd.DataFrame([r]))["e/flight-corrected"] == ["c (changes)"]


def test_fragile_names_the_claims_that_flip_and_a_missing_claim_is_undecided(tmp_path):
    assert _one(tmp_path, holds=["e/yes", "e/no"])["fragile"] == "e/yes"
    r = _one(tmp_path, holds=["e/gone"])
    assert r["status"] == "undecided" and "e/gone not computed" in r["recomputed"]


@pytest.mark.parametrize("entry,says", [
    ({"id": "c", "conclusion": "x", "where": "w"}, "exactly one rule"),
    ({"id": "c", "conclusion": "x", "where": "w", "holds": ["e/yes"], "within": ["e/flight", 1, 2]}, "exactly one rule"),
    ({"id": "c", "conclusion": "x", "where": "w", "compare": ["e/a", "=", "e/b"]}, "OP one of"),
    ({"id": "c", "conclusion": "", "where": "w", "holds": ["e/yes"]}, "needs conclusion"),
    ({"id": "c", "conclusion": "x", "where": "w", "holds": ["yes"]}, "EXPERIMENT/CLAIM"),
    ({"id": "c", "conclusion": "x", "where": "w", "holds": ["e/yes"], "rule": 1}, "unknown key"),
])
def test_a_bad_ledger_entry_is_refused_at_its_line(tmp_path, entry, says):
    good = {"id": "first", "conclusion": "x", "where": "w", "holds": ["e/yes"]}
    with pytest.raises(SpecError, match=says) as e:
        _ledger(tmp_path, [good, entry])
    assert e.value.where.startswith(str(tmp_path / "conclusions.yaml") + ":") and e.value.key.startswith("conclusions.1")


def test_the_guard_sees_a_moved_decision():
    base = pd.DataFrame([{"conclusion_id": "a", "status": "holds", "fragile": ""},
                         {"conclusion_id": "b", "status": "changes", "fragile": ""}])
    now = base.copy()
    assert cc.compare(base, now) == []
    now.loc[0, "status"] = "changes"
    assert cc.compare(base, now) == ["conclusion a: status holds -> changes"]
    assert cc.compare(base, now.iloc[:1]) == ["conclusion a: status holds -> changes", "conclusion removed: b"]


def test_the_shipped_ledger_names_only_shipped_claims_and_values():
    ledger = cc.load(LEDGER)
    claims = {}
    for path in EXPERIMENTS.glob("*.yaml"):
        data = yaml.safe_load(path.read_text())
        claims |= {f"{data['id']}/{c['id']}": c for c in data.get("claims") or []}
    assert len(ledger) >= 8
    for c in ledger:
        for name in c.claims() + [v for v in c.corrected.values() if "/value:" not in v]:
            assert name in claims, f"{c.id}: {name} is no shipped claim"


@pytest.mark.slow
def test_every_shipped_conclusion_is_decided_from_the_shipped_runs(shipped_run):
    from beerepro.engine.run.runner import dependency_map  # noqa: F401  (the runs come from the fixture)

    rows, values = [], []
    for exp in sorted({n.split("/")[0] for c in cc.load(LEDGER) for n in c.claims()}):
        out = shipped_run(exp)
        df = out.claims.copy().astype(str)
        df.insert(0, "experiment", exp)
        rows.append(df)
        values.append(pd.DataFrame([{"experiment": exp, "name": k, "value": str(v.value), "unit": v.unit}
                                    for k, v in out.result.values.items()]))
    decided = cc.decide(cc.load(LEDGER), pd.concat(rows), pd.concat(values))
    assert not decided["status"].eq("undecided").any(), decided[["conclusion_id", "recomputed"]]
    s = decided.set_index("conclusion_id")["status"]
    assert s["upright-in-free-fall"] == "holds" and s["pitch-falls-with-frequency"] == "changes"


def test_an_operand_that_is_no_reference_and_no_quantity_is_refused(tmp_path):
    with pytest.raises(SpecError, match="neither EXPERIMENT/CLAIM"):
        _ledger(tmp_path, [{"id": "c", "conclusion": "x", "where": "w", "within": ["e/flight", "forty s", "60 s"]}])
