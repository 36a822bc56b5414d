"""The parameter contract between a spec and the physics.

Every physics area declares its inputs as a frozen dataclass whose fields
carry their unit, bounds, symbol and meaning in the field metadata::

    @dataclass(frozen=True)
    class CapillaryParams:
        surface_tension: float = quantity("mN/m", "γ of the working water", positive=True, symbol="γ")
        n_points: int = integer("points on the curve", min=2, max=100_000)

A field's value is always SI (``unit`` only says how a person writes it and
what dimension the engine checks).  The engine derives an analysis's
declarations from these fields (:func:`declarations`), checks and converts
the spec's values, and builds the dataclass (:func:`build`), so a name and
its unit are written once, next to the formula that uses them.

This module sits below everything else: it imports only the standard library.
"""
from __future__ import annotations

import dataclasses
from dataclasses import MISSING, dataclass
from typing import Any, Mapping

META_KEY = "beerepro"


@dataclass(frozen=True)
class Param:
    """Declaration of one parameter.

    kind: ``quantity`` (float with ``unit``), ``int``, ``bool``, ``choice`` or ``text``.
    ``min``/``max`` are in SI (for quantities) and inclusive unless ``exclusive_min``.
    ``unit`` is also the unit used when showing the value to a person.
    """

    kind: str = "quantity"
    unit: str = "1"
    min: float | None = None
    max: float | None = None
    choices: tuple[str, ...] = ()
    doc: str = ""
    exclusive_min: bool = False
    symbol: str | None = None


def _field(decl: Param, default: Any = MISSING):
    return dataclasses.field(default=default, metadata={META_KEY: decl})


def quantity(unit: str, doc: str = "", *, min: float | None = None, max: float | None = None,
             positive: bool = False, symbol: str | None = None, default: Any = MISSING):
    """A physical quantity (SI float); ``positive`` means strictly > 0."""
    if positive:
        return _field(Param("quantity", unit, 0.0, max, (), doc, True, symbol), default)
    return _field(Param("quantity", unit, min, max, (), doc, False, symbol), default)


def integer(doc: str = "", *, min: int | None = None, max: int | None = None, symbol: str | None = None,
            default: Any = MISSING):
    return _field(Param("int", "1", min, max, (), doc, False, symbol), default)


def choice(*choices: str, doc: str = "", default: Any = MISSING):
    return _field(Param("choice", "1", None, None, tuple(choices), doc), default)


def flag(doc: str = "", *, default: Any = MISSING):
    return _field(Param("bool", "1", None, None, (), doc), default)


def text(doc: str = "", *, allow_empty: bool = False, default: Any = MISSING):
    """Free text (a point name, a file pattern).  Numbers given in YAML are kept as text."""
    return _field(Param("text", "1", 0.0 if allow_empty else 1.0, None, (), doc), default)


def declarations(cls) -> dict[str, Param]:
    """``{field name: Param}`` for every declared field of the dataclass ``cls``, in field order."""
    out: dict[str, Param] = {}
    for f in dataclasses.fields(cls):
        decl = f.metadata.get(META_KEY)
        if decl is not None:
            out[f.name] = decl
    return out


def build(cls, values: Mapping[str, Any]):
    """An instance of ``cls`` from SI ``values`` (extra names are ignored)."""
    names = {f.name for f in dataclasses.fields(cls) if f.init}
    return cls(**{k: v for k, v in values.items() if k in names})
