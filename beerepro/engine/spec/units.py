"""Conversion of spec values to SI floats (the registry is store.quantities's).

Everything below the spec boundary is plain SI (floats / numpy arrays).  A
value in a spec may be a bare number (taken as already SI) or a string such
as ``"94 mm^2"``, ``"24.3 mN/m"`` or ``"5 deg"``; :func:`to_si` converts it
once, checking that its dimension matches the one the analysis declared.
Angles are SI radians; ``"deg"`` strings convert to radians.
"""
from __future__ import annotations

import functools
from functools import lru_cache
from typing import Any

from beerepro.engine.store.quantities import Q_, UnitError, _reg, _unit, convert, from_si

__all__ = ["Q_", "UnitError", "convert", "from_si", "parse_quantity", "si_unit", "to_si"]


def __getattr__(name: str):
    if name == "ureg":
        return _reg()
    raise AttributeError(name)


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


_ANGLES = ("radian", "degree", "arcminute", "arcsecond", "revolution", "turn", "gradian")
_RATIOS = ("percent", "permille", "ppm", "ppb", "ppt")


def _refuse_angle_for_ratio(value, given, declared) -> None:
    """Angles and ratios are both dimensionless to pint, but a percentage is no angle and an angle no
    fraction: '5 %' for a contact angle is a mistake, not 0.05 rad."""
    g = " ".join(getattr(given, "_units", {}))  # the units' full names (str() gives their symbols)
    d = " ".join(getattr(declared, "_units", {}))
    if any(a in d for a in _ANGLES) and any(r in g for r in _RATIOS):
        raise UnitError(f"{value!r} is a ratio, but an angle is needed")
    if any(a in g for a in _ANGLES) and not any(a in d for a in _ANGLES) and Q_(1.0, declared).dimensionless:
        raise UnitError(f"{value!r} is an angle, but a plain number or ratio is needed")


def to_si(value: Any, unit: str) -> float:
    """Convert ``value`` to an SI float, checking it has the dimension of ``unit``.

    A bare number is taken to be in SI already (so for an angle, radians).
    ``unit`` is the declared unit of the parameter (``'mN/m'``, ``'deg'``...),
    used only for its dimension.  A conversion is a pure function of its two arguments, so a repeat is
    looked up (pint's parsing is most of the cost of resolving a spec); a refusal is never stored.
    """
    if isinstance(value, (str, int, float)) and isinstance(unit, str):
        return _to_si_cached(type(value), value, unit)
    return _to_si(value, unit)


@functools.lru_cache(maxsize=8192)
def _to_si_cached(kind: type, value: Any, unit: str) -> float:  # kind: True, 1 and 1.0 are equal keys
    return _to_si(value, unit)


def _to_si(value: Any, unit: str) -> float:
    declared = _unit(unit)
    target = Q_(1.0, declared).to_base_units().units
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    q = parse_quantity(value)
    _refuse_angle_for_ratio(value, q.units, declared)
    if q.dimensionality != Q_(1.0, declared).dimensionality:
        want = _pretty_si(target)
        raise UnitError(
            f"{value!r} has dimension {q.dimensionality} but a quantity in {unit!r} "
            f"(SI {want}) is needed"
        )
    return float(q.to(target).magnitude)
