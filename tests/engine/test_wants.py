"""The dependency pass asks its nudged reruns only for the values it compares (``Context.wants``), and traces
only the values whose dependencies a trace can change (``runner.traced_values``).  Neither may change what any
value is found to rest on: the map with both shortcuts equals the map of full reruns that trace every
claimed value, as before them."""
from dataclasses import dataclass

import pytest

import beerepro
from beerepro.engine.run import runner
from beerepro.params import quantity
from beerepro.plugin import Result, analysis


@dataclass(frozen=True)
class WP:
    a: float = quantity("1", "an assumption the first section reads")
    b: float = quantity("1", "an assumption the second section reads")


SEEN: list = []


@analysis("test-wants", params=WP)
def _two_sections(ctx):
    p = ctx.params
    res = Result()
    SEEN.append((ctx.nudged, ctx.wants("first"), ctx.wants("second")))
    if ctx.wants("first"):
        res.add_value("first", 2.0 * p.a)
    if ctx.wants("second"):
        res.add_value("second", 3.0 * p.b)
    res.add_value("first_positive", float(p.a > 0))  # a yes/no naming no sources: forced onto every assumption
    return res


SPEC = """id: wants-test
title: t
source: {section: x}
analysis: test-wants
assumptions:
  a: {value: 1, range: [0.5, 2], source: s}
  b: {value: 1, range: [0.5, 2], source: s}
claims:
  - {id: c-first, claim: x, where: y, paper_value: 2, computed: first, tolerance: {rel: 0.1}}
  - {id: c-yes, claim: x, where: y, paper_value: true, computed: first_positive}
"""


def test_a_nudged_rerun_is_asked_only_for_the_compared_values(tmp_path):
    path = tmp_path / "wants-test.yaml"
    path.write_text(SPEC)
    SEEN.clear()
    out = beerepro.run(str(path), write=False, force=True)
    assert SEEN[0] == (False, True, True)  # the run itself computes everything
    assert SEEN[1:] and all(n and f and not s for n, f, s in SEEN[1:])  # the reruns skip the unclaimed section
    v = out.result.values
    assert v["first"].depends_on == ("a",)
    assert v["first_positive"].depends_on == ("a", "b")  # forced, without being traced
    assert v["second"].depends_on == ()  # no claim reads it: not traced (as before)


def _full_map(monkeypatch, experiment):
    """The dependency map with full reruns (every section computed) that trace every claimed value."""
    with monkeypatch.context() as m:
        m.setattr(runner.Context, "wants", lambda self, *names: True)

        def old_rule(resolved, result):
            need = {c.computed for c in resolved.spec.claims if not c.target and c.verdict != "not-checkable"}
            while True:
                more = {s for n in need if n in result.values for s in result.values[n].derived_from or ()} - need
                if not more:
                    return need
                need |= more

        m.setattr(runner, "traced_values", old_rule)
        return runner.dependency_map(beerepro.run(experiment, write=False, force=True).result)


@pytest.mark.parametrize("experiment", ["freefall", "fig-s12"])
def test_the_shortcuts_leave_every_dependency_as_full_reruns_find_it(monkeypatch, experiment):
    quick = runner.dependency_map(beerepro.run(experiment, write=False, force=True).result)
    assert quick == _full_map(monkeypatch, experiment)
