"""What ``show`` prints of a sweep is what ``--set sweep.NAME=...`` takes back: one unit after the list."""
from __future__ import annotations

import pytest
from click.testing import CliRunner

import beerepro
from beerepro.cli import main
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS

SWEPT = [(p.stem, name) for p in sorted(EXPERIMENTS.glob("*.yaml")) for name in beerepro.show(p.stem).sweep]


def _shown(exp: str, name: str) -> str:
    out = CliRunner().invoke(main, ["show", exp]).output
    lines = out.split("\nsweep:\n", 1)[1].splitlines()
    return next(ln.split(":", 1)[1].strip() for ln in lines if ln.strip().startswith(f"{name}:"))


def test_there_are_sweeps_of_quantities_to_check():
    assert ("swim-sweep", "frequency") in SWEPT and ("surface-tension", "surface_tension") in SWEPT


@pytest.mark.parametrize("exp,name", SWEPT, ids=[f"{e}:{n}" for e, n in SWEPT])
def test_the_printed_sweep_is_accepted_back(exp, name):
    text = _shown(exp, name)
    again = beerepro.show(exp, {f"sweep.{name}": beerepro.api.parse_value(text, "--set")})
    assert again.sweep[name] == pytest.approx(beerepro.show(exp).sweep[name], rel=1e-6)


def test_one_unit_for_a_list_reads_as_each_number_with_it():
    assert beerepro.api.parse_value("[3, 3.5] Hz", "--set") == ["3 Hz", "3.5 Hz"]
    assert beerepro.api.parse_value("[24.3, 72.8] mN/m", "--set") == ["24.3 mN/m", "72.8 mN/m"]
    assert beerepro.api.parse_value("[3 Hz, 3.5 Hz]", "--set") == ["3 Hz", "3.5 Hz"]
    with pytest.raises(SpecError, match="cannot parse value"):
        beerepro.api.parse_value("[a, b] Hz", "--set")
