"""Values that used to pass and give wrong successes or tracebacks (issue 11, items 7 and 9, part)."""
from __future__ import annotations

import pytest

import beerepro
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS


@pytest.mark.parametrize("value,frag", [
    ("inf", "not a finite number"), (".inf", "not a finite number"), ("-.inf", "not a finite number"),
    (".nan", "not a finite number"), (float("inf"), "finite"), ("1e400 mN/m", "finite"),
    ("mN/m", "unit without a number"),
])
def test_non_finite_and_bare_unit_values_are_refused(value, frag):
    with pytest.raises(SpecError) as e:
        beerepro.show("fig-s4", {"surface_tension": value})
    assert frag in str(e.value) and e.value.param == "surface_tension"


def test_finite_values_still_pass():
    r = beerepro.show("fig-s4", {"surface_tension": ".5 mN/m"})
    assert r.params["surface_tension"] == pytest.approx(5e-4)


def test_negative_seed_is_refused():
    with pytest.raises(SpecError, match="seed"):
        beerepro.show("fig-s4", {"seed": -1})


@pytest.mark.parametrize("text,frag", [("paper_value: .nan", "finite"), ("seed: -1", "seed")])
def test_spec_non_finite_paper_value_and_negative_seed(tmp_path, text, frag):
    src = (EXPERIMENTS / "fig-s4.yaml").read_text()
    if text.startswith("seed"):
        src = src.replace("seed: 0", text)
    else:
        src = src.replace("paper_value: 500", text, 1)
    p = tmp_path / "x.yaml"
    p.write_text(src)
    with pytest.raises(SpecError) as e:
        beerepro.show(p)
    assert frag in str(e.value) and "x.yaml:" in str(e.value)
