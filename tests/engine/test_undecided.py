"""A yes/no the analysis leaves undecided (NaN) gets no verdict: a search that found nothing has shown nothing."""
from dataclasses import dataclass

import pytest

import beerepro
from beerepro.params import quantity
from beerepro.plugin import Result, analysis


@dataclass(frozen=True)
class UP:
    answer: float = quantity("1", "1 found, 0 ruled out, -1 undecided", min=-1, max=1)


@analysis("test-undecided", params=UP)
def _undecided(ctx):
    a = ctx.params.answer
    res = Result()
    res.add_value("exists", float("nan") if a < 0 else a)
    res.add_value("exists_fitted", float("nan") if a < 0 else a, basis="calibrated", fitted_to=("obs",))
    return res


SPEC = """id: undecided-test
title: t
source: {{section: x}}
analysis: test-undecided
params:
  answer: {{value: {answer}}}
claims:
  - {{id: c-exists, claim: x, where: y, paper_value: true, computed: exists}}
  - {{id: c-fitted, claim: x, where: y, paper_value: true, computed: exists_fitted, observes: [obs]}}
"""


@pytest.mark.parametrize("answer, plain, fitted", [(1, "reproduced", "not-checkable"), (0, "discrepancy", "discrepancy"),
                                                   (-1, "not-checkable", "not-checkable")])
def test_a_nan_yes_no_is_undecided_not_a_discrepancy(tmp_path, answer, plain, fitted):
    p = tmp_path / "undecided-test.yaml"
    p.write_text(SPEC.format(answer=answer))
    c = beerepro.run(p, write=False).claims.set_index("claim_id")
    assert c.loc["c-exists", "verdict"] == plain
    assert c.loc["c-fitted", "verdict"] == fitted
    if answer < 0:
        assert c.loc["c-exists", "note"].startswith("undecided")
        assert c.loc["c-exists", "computed_value"] == "nan"
