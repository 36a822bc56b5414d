"""The one pint registry, and conversion of spec values to SI floats.

Everything below the spec boundary is plain SI (floats / numpy arrays).  A
value in a spec may be a bare number (taken as already SI) or a string such
as ``"94 mm^2"``, ``"24.3 mN/m"`` or ``"5 deg"``; :func:`to_si` converts it
once, checking that its dimension matches the one the analysis declared.
Angles are SI radians; ``"deg"`` strings convert to radians.
"""
from __future__ import annotations

from functools import lru_cache
from typing import Any


@lru_cache(maxsize=1)
def _reg():
    """The pint registry, built on first use (importing pint and building it costs ~0.3 s)."""
    import pint

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.formatter.default_format = "~"
    return ureg


def Q_(*args):  # noqa: N802 - pint's usual name
    return _reg().Quantity(*args)


def __getattr__(name: str):
    if name == "ureg":
        return _reg()
    raise AttributeError(name)


class UnitError(ValueError):
    """A value whose unit is unparseable or of the wrong dimension."""


@lru_cache(maxsize=None)
def _unit(text: str):
    return _reg().parse_units(text)


def si_unit(unit: str) -> str:
    """SI base-unit string for a declared unit, e.g. ``'mN/m' -> 'kg / s ** 2'``.

    Common compound SI names are kept readable (N/m, Pa, J, ohm, ...).
    """
    if unit.strip() in ("deg", "degree", "degrees", "rad", "radian", "radians", "arcmin", "arcsec"):
        return "rad"
    q = Q_(1.0, _unit(unit)).to_base_units()
    return _pretty_si(q.units)


# readable SI names for common dimensions (the first name of a dimension wins)
_PRETTY_NAMES = ("N/m", "Pa", "J", "N", "ohm", "V", "W", "C", "N*s", "Pa*s", "J/mol", "C/mol", "kg*m^2",
                 "ohm/m", "Hz", "J/kg", "m^2/s", "kg/m^3", "m/s", "m/s^2", "rad/s", "N*m", "N*m/rad",
                 "N*m*s/rad", "S")


@lru_cache(maxsize=1)
def _pretty_map() -> dict[str, str]:
    out: dict[str, str] = {}
    for name in _PRETTY_NAMES:
        out.setdefault(str(Q_(1.0, name).dimensionality), name)
    return out


def _pretty_si(units) -> str:
    dim = str(Q_(1.0, units).dimensionality)
    pretty = _pretty_map()
    if dim in pretty:
        return pretty[dim]
    if dim == "dimensionless":
        return "1"
    return f"{units:~}".replace(" ", "").replace("**", "^")


def parse_quantity(value: Any):
    """A pint quantity from a number (dimensionless) or a string with units."""
    if isinstance(value, bool):
        raise UnitError(f"expected a number or a quantity string, got {value!r}")
    import pint

    ureg = _reg()
    if isinstance(value, (int, float)):
        return Q_(float(value), ureg.dimensionless)
    if isinstance(value, str):
        text = value.strip()
        if not text:
            raise UnitError("empty value")
        try:
            number = float(text.lstrip("+-").lstrip(".") if text.lower().lstrip("+-").startswith(".") else text)
        except ValueError:
            number = None
        if number is not None and number != number or number in (float("inf"), float("-inf")):
            raise UnitError(f"{value!r} is not a finite number")
        if not any(ch.isdigit() for ch in text):
            raise UnitError(f"{value!r} is a unit without a number (write e.g. '24.3 {text}')")
        try:
            q = ureg.Quantity(text)
        except Exception as exc:  # pint raises several kinds
            raise UnitError(f"cannot parse {value!r} as a quantity ({type(exc).__name__})") from None
        if not isinstance(q, pint.Quantity):
            q = Q_(float(q), ureg.dimensionless)
        return q
    raise UnitError(f"expected a number or a quantity string, got {type(value).__name__} {value!r}")


def to_si(value: Any, unit: str) -> float:
    """Convert ``value`` to an SI float, checking it has the dimension of ``unit``.

    A bare number is taken to be in SI already (so for an angle, radians).
    ``unit`` is the declared unit of the parameter (``'mN/m'``, ``'deg'``...),
    used only for its dimension.
    """
    declared = _unit(unit)
    target = Q_(1.0, declared).to_base_units().units
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    q = parse_quantity(value)
    if q.dimensionality != Q_(1.0, declared).dimensionality:
        want = _pretty_si(target)
        raise UnitError(
            f"{value!r} has dimension {q.dimensionality} but a quantity in {unit!r} "
            f"(SI {want}) is needed"
        )
    return float(q.to(target).magnitude)


def from_si(value: float, unit: str) -> float:
    """Express an SI float in ``unit`` (the inverse of :func:`to_si`)."""
    declared = _unit(unit)
    base = Q_(1.0, declared).to_base_units().units
    return float(Q_(value, base).to(declared).magnitude)


def convert(value: float, from_unit: str, to_unit: str) -> float:
    return float(Q_(value, _unit(from_unit)).to(_unit(to_unit)).magnitude)
