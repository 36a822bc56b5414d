"""A value fitted to the observation a claim states is a round trip, never a reproduction: the engine
finds it from what the analysis fitted (``fitted_to``) and from the calibrated assumptions and inputs each
value rests on (``calibrated_to``, through the dependency pass), and the round trip holds or fails."""
from dataclasses import dataclass

import pytest

import beerepro
from beerepro.params import quantity
from beerepro.plugin import Result, analysis


@dataclass(frozen=True)
class RP:
    scale: float = quantity("m", "a length chosen to reproduce observation obs-a", positive=True)
    other: float = quantity("m", "an unstated length", min=0, max=10)
    reach: float = quantity("m", "how far the analysis's own fit gets", min=0, max=10)


@analysis("test-round-trip", params=RP)
def _round_trip(ctx):
    p = ctx.params
    res = Result()
    res.add_value("from_scale", 2 * p.scale, "m")       # rests on the calibrated scale
    res.add_value("from_other", 2 * p.other, "m")       # does not
    res.add_value("own_fit", p.reach, "m", basis="calibrated", fitted_to=("obs-fit",))
    res.add_value("prediction", p.reach + 1.0, "m", basis="calibrated")  # made under the fit, of another thing
    return res


SPEC = """id: round-trip-test
title: t
source: {{section: x}}
analysis: test-round-trip
assumptions:
  scale: {{value: 1.5 m, range: [1 m, 2 m], source: chosen so that from_scale is 3 m, calibrated_to: [obs-a]}}
  other: {{value: 1.5 m, range: [1 m, 2 m], source: nowhere}}
  reach: {{value: {reach} m, range: [0 m, 9 m], source: nowhere}}
claims:
  - {{id: obs-a, claim: x, where: y, paper_value: 3, unit: m, computed: from_scale, tolerance: {{abs: 0.1}}}}
  - {{id: c-other, claim: x, where: y, paper_value: 3, unit: m, computed: from_other, tolerance: {{abs: 0.1}}}}
  - {{id: c-fit, claim: x, where: y, paper_value: 3, unit: m, computed: own_fit, tolerance: {{abs: 0.1}},
      observes: [obs-fit]}}
  - {{id: c-predicted, claim: x, where: y, paper_value: 4, unit: m, computed: prediction, tolerance: {{abs: 0.1}}}}
"""


def _claims(tmp_path, reach=3.0):
    p = tmp_path / "round-trip-test.yaml"
    p.write_text(SPEC.format(reach=reach))
    return beerepro.run(p, write=False).claims.set_index("claim_id")


def test_a_claim_on_a_calibrated_assumption_is_a_round_trip_not_a_reproduction(tmp_path):
    c = _claims(tmp_path)
    assert c.loc["obs-a", "verdict"] == "not-checkable"
    assert c.loc["obs-a", "note"].startswith("round trip holds: the value was fitted to obs-a")
    assert c.loc["obs-a", "fitted_to"] == "obs-a"
    # the same numbers without the calibration: an ordinary claim
    assert c.loc["c-other", "verdict"] == "reproduced" and c.loc["c-other", "fitted_to"] == ""


def test_the_analysis_own_fit_holds_or_fails_and_a_failure_is_a_discrepancy(tmp_path):
    held = _claims(tmp_path, reach=3.0).loc["c-fit"]
    assert held["verdict"] == "not-checkable" and held["note"].startswith("round trip holds")
    failed = _claims(tmp_path, reach=2.0).loc["c-fit"]
    assert failed["verdict"] == "discrepancy" and failed["note"].startswith("round trip FAILS")


@pytest.mark.parametrize("reach, verdict", [(3.0, "reproduced"), (5.0, "discrepancy")])
def test_a_prediction_under_a_fit_keeps_an_ordinary_verdict(tmp_path, reach, verdict):
    """Made with the fitted set, but of an observation the fit did not use: evidence either way."""
    c = _claims(tmp_path, reach=reach).loc["c-predicted"]
    assert c["verdict"] == verdict and c["fitted_to"] == ""


def test_no_shipped_claim_fitted_to_its_own_observation_reads_reproduced():
    """The committed baseline against the specs: every claim that observes what a calibrated assumption of
    its spec was chosen to reproduce is a round trip there."""
    import pandas as pd

    from beerepro.engine.claims.baseline import BASELINE_NAME
    from beerepro.engine.spec import spec as spec_mod
    from beerepro.engine.store.layout import experiments_dir

    base = pd.read_csv(experiments_dir() / BASELINE_NAME, keep_default_na=False, dtype=str).set_index(
        ["experiment", "claim_id"])
    checked = 0
    for path in spec_mod.all_spec_paths():
        s, _, _ = spec_mod.load(path)
        calibrated = {o for a in s.assumptions.values() for o in a.calibrated_to}
        for c in s.claims:
            if set(c.observes or [c.id]) & calibrated:
                checked += 1
                assert base.loc[(s.id, c.id), "verdict"] != "reproduced", (s.id, c.id)
    assert checked >= 1
