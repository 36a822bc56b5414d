"""The one pint registry, SI conversion factors, and quantities written for people.

Below the spec boundary every number is SI.  A unit other than SI appears only where a number leaves
for a person: a table column declared with the unit it is written in (:func:`factor_from_si`, used by
the writer and read back by figures), and a quantity in a note (:func:`fmt_q`).  Unit strings are
pint's (``"mm"``, ``"uN*m"``, ``"mN/m"``, ``"deg"``, ``"%"``); :func:`symbol` renders one as a reader
expects it (``µN·m``, ``°``, ``Ω/mm``).
"""
from __future__ import annotations

import math
import re
from functools import lru_cache


class UnitError(ValueError):
    """A value whose unit is unparseable or of the wrong dimension."""


@lru_cache(maxsize=1)
def _reg():
    """The pint registry, built on first use (importing pint and building it costs ~0.3 s)."""
    import pint

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.formatter.default_format = "~"
    return ureg


def Q_(*args):  # noqa: N802 - pint's usual name
    return _reg().Quantity(*args)


@lru_cache(maxsize=None)
def _unit(text: str):
    return _reg().parse_units(text)


def parse_unit(text: str):
    """pint's unit for ``text``; :class:`UnitError` (one line) when pint does not know it."""
    if not isinstance(text, str) or not text.strip():
        raise UnitError(f"a unit must be a non-empty string, got {text!r}")
    try:
        return _unit(text.strip())
    except Exception as exc:  # pint raises several kinds
        raise UnitError(f"unknown unit {text!r} ({type(exc).__name__})") from None


def from_si(value: float, unit: str) -> float:
    """Express an SI float in ``unit``."""
    declared = _unit(unit)
    base = Q_(1.0, declared).to_base_units().units
    return float(Q_(value, base).to(declared).magnitude)


def convert(value: float, from_unit: str, to_unit: str) -> float:
    return float(Q_(value, _unit(from_unit)).to(_unit(to_unit)).magnitude)


def same_dimension(a: str, b: str) -> bool:
    return Q_(1.0, parse_unit(a)).dimensionality == Q_(1.0, parse_unit(b)).dimensionality


@lru_cache(maxsize=None)
def factor_from_si(unit: str) -> float:
    """The number an SI value is multiplied by to be written in ``unit`` (``"mm"`` -> 1000.0).

    A factor within 1e-12 of a power of ten is that power exactly: SI prefixes are exact, and pint's
    float arithmetic would otherwise write ``mm^3`` with 999999999.9999999.  An offset unit (degC, degF)
    has no factor and is refused: write temperatures in K.
    """
    u = parse_unit(unit)
    if not Q_(1.0, u)._is_multiplicative:
        raise UnitError(f"{unit!r} is an offset unit (its zero is not SI's): declare K instead")
    f = float(Q_(1.0, Q_(1.0, u).to_base_units().units).to(u).magnitude)
    if f > 0:
        k = round(math.log10(f))
        if abs(f / 10.0 ** k - 1.0) < 1e-12:
            f = 10.0 ** k if k >= 0 else 1.0 / 10.0 ** -k
    return f


def in_unit(value, unit: str, *, si: str | None = None):
    """``value`` (SI, a float or an array) expressed in ``unit``; with ``si`` (the SI unit the value is
    in, e.g. ``"N"``) a value of another dimension than ``unit`` is refused."""
    if si is not None and not same_dimension(si, unit):
        raise UnitError(f"a value in {si!r} cannot be written in {unit!r} (another dimension)")
    return value * factor_from_si(unit)


# how a reader expects a unit's pieces written (the pint spelling on the left)
_SYMBOLS = {"deg": "°", "degree": "°", "ohm": "Ω", "percent": "%", "micron": "µm"}
_NO_SPACE = ("°",)


def symbol(unit: str) -> str:
    """``unit`` as a reader writes it: ``uN*m`` -> ``µN·m``, ``ohm/mm`` -> ``Ω/mm``, ``deg`` -> ``°``."""
    parse_unit(unit)
    out = []
    for tok in re.split(r"([*/^() ])", unit.strip()):
        if tok in ("*", " "):
            out.append("·" if tok == "*" else "")
        elif re.fullmatch(r"u[A-Za-z]+", tok) and tok not in _SYMBOLS:
            out.append("µ" + _SYMBOLS.get(tok[1:], tok[1:]))
        elif re.fullmatch(r"[a-zA-Z]?ohm", tok):
            out.append(tok[:-3] + "Ω")
        else:
            out.append(_SYMBOLS.get(tok, tok))
    return "".join(out)


def fmt_q(value, unit: str, fmt: str = "g", *, si: str | None = None, bare: bool = False) -> str:
    """An SI quantity written for a note: ``fmt_q(0.0123, "mN", ".1f")`` is ``'12.3 mN'``.

    ``value`` is an SI float, or anything with ``.value`` and ``.unit`` (a result's Value), whose unit then
    must have the dimension of ``unit``; so must ``si`` when given.  ``bare``: the number only (a range's
    first end).  Degrees follow the number without a space (``12.3°``), as in the supplement.
    """
    if hasattr(value, "unit") and hasattr(value, "value"):
        si = si if si is not None else value.unit
        value = value.value
    number = format(in_unit(float(value), unit, si=si), fmt)
    if bare:
        return number
    sym = symbol(unit)
    return number + (sym if sym in _NO_SPACE else f" {sym}")


def si_of(value, unit: str):
    """``value`` (a float or an array) given in ``unit``, in SI: the way back of :func:`in_unit`."""
    return value / factor_from_si(unit)
