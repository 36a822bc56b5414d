"""A claim of direction marked ``trend`` holds only if it holds across the plausible assumptions too:
the engine reads the committed fragility samples, for the simulators whose spread is too costly to
compute in the run.  The samples here are written by the test: fixtures, not data."""
from __future__ import annotations

import json
import shutil

import pytest

import beerepro
from beerepro.engine.store.layout import EXPERIMENTS_DIR_ENV

from ..conftest import EXPERIMENTS

CLAIM = "s2-34um-ok"  # a yes/no of fig-s4 that is reproduced at the default values


@pytest.fixture
def experiments(tmp_path, monkeypatch):
    d = tmp_path / "experiments"
    shutil.copytree(EXPERIMENTS, d)
    spec = d / "fig-s4.yaml"
    text = spec.read_text(encoding="utf-8")
    anchor = f"  - id: {CLAIM}\n"
    assert anchor in text
    spec.write_text(text.replace(anchor, anchor + "    trend: true\n"), encoding="utf-8")
    monkeypatch.setenv(EXPERIMENTS_DIR_ENV, str(d))
    return d


def _commit(d, verdicts, failed=0):
    import hashlib

    data = d / "data"
    rows = ["sample,claim_id,verdict,computed_value", f"-1,{CLAIM},reproduced,1"]
    rows += [f"{i},{CLAIM},{v},{int(v == 'reproduced')}" for i, v in enumerate(verdicts)]
    (data / "fragility_fig-s4_samples.csv").write_text("\n".join(rows) + "\n", encoding="utf-8")
    (data / "fragility_fig-s4_design.csv").write_text("contact_angle\n" + "1\n" * len(verdicts), encoding="utf-8")
    digest = hashlib.sha256((d / "fig-s4.yaml").read_bytes()).hexdigest()
    (data / "fragility_fig-s4.json").write_text(json.dumps(
        {"date_of_sampling": "2026-01-02", "spec_sha256": digest, "failed": {str(k): "x" for k in range(failed)}}))


def _claim(params=None):
    c = beerepro.run("fig-s4", params, write=False).claims.set_index("claim_id")
    return c.loc[CLAIM, "verdict"], c.loc[CLAIM, "note"]


def test_without_committed_samples_the_direction_is_judged_at_the_default_only(experiments):
    verdict, note = _claim()
    assert verdict == "reproduced" and "not sampled" in note


def test_a_direction_that_holds_in_every_sample_stays_reproduced(experiments):
    _commit(experiments, ["reproduced"] * 5, failed=1)
    verdict, note = _claim()
    assert verdict == "reproduced"
    assert "holds in 5 of 5 committed fragility samples of 2026-01-02; 1 more did not run" in note


def test_a_direction_that_fails_in_one_sample_is_not_settled(experiments):
    _commit(experiments, ["reproduced"] * 4 + ["discrepancy"])
    verdict, note = _claim()
    assert verdict == "discrepancy"
    assert "not across the plausible assumptions" in note and "4 of 5" in note
    # a run with overrides (as each fragility sample is) keeps its own pointwise verdict
    verdict, note = _claim({"contact_angle": "10 deg"})
    assert verdict == "reproduced" and "fragility samples" not in note


def test_a_spec_changed_since_sampling_is_said(experiments):
    _commit(experiments, ["reproduced"] * 3)
    spec = experiments / "fig-s4.yaml"
    spec.write_text(spec.read_text(encoding="utf-8") + "\n# edited\n", encoding="utf-8")
    verdict, note = _claim()
    assert verdict == "reproduced" and "from a spec changed since" in note
