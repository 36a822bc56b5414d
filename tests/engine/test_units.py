import math

import pytest

from beerepro.engine.spec.units import UnitError, convert, from_si, si_unit, to_si


@pytest.mark.parametrize("text,unit,expected", [
    ("94 mm^2", "mm^2", 9.4e-5),
    ("24.3 mN/m", "N/m", 0.0243),
    ("5 deg", "deg", math.radians(5)),
    ("1.002 mN*s/m^2", "Pa*s", 1.002e-3),
    ("1.8 J/mg", "J/kg", 1.8e6),
    ("450 mm^3", "m^3", 4.5e-7),
    ("0 degC", "K", 273.15),
    ("1.1ms", "s", 1.1e-3),
    ("11Hz", "Hz", 11.0),
])
def test_to_si(text, unit, expected):
    assert to_si(text, unit) == pytest.approx(expected)


def test_bare_numbers_are_si():
    assert to_si(0.0243, "mN/m") == 0.0243
    assert to_si(2, "deg") == 2.0  # radians


@pytest.mark.parametrize("bad", ["24.3 mm", "5 kg", "1 s"])
def test_wrong_dimension(bad):
    with pytest.raises(UnitError, match="dimension"):
        to_si(bad, "mN/m")


@pytest.mark.parametrize("bad", ["twelve", "3 blargs", "", True, None, [1]])
def test_unparseable(bad):
    with pytest.raises(UnitError):
        to_si(bad, "m")


def test_round_trip_and_names():
    assert from_si(to_si("72.8 mN/m", "mN/m"), "mN/m") == pytest.approx(72.8)
    assert convert(0.236, "1", "%") == pytest.approx(23.6)
    assert si_unit("mN/m") == "N/m"
    assert si_unit("ohm") == "ohm"
    assert si_unit("mg") == "kg"
