"""Registry of analyses: ``@analysis("name", params=..., inputs=...)``.

An analysis declares the parameters it takes (with their unit, so the
engine can check dimensions and convert to SI) and the data inputs it reads
(with their required columns).  The function itself receives a
:class:`~beerepro.engine.runner.Context` and returns a
:class:`~beerepro.engine.result.Result`; it never sees YAML, files or the CLI.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence


@dataclass(frozen=True)
class Param:
    """Declaration of one parameter an analysis accepts.

    kind: ``quantity`` (float with ``unit``), ``int``, ``bool``, ``choice`` or ``text``.
    ``min``/``max`` are in SI (for quantities) and inclusive.
    ``unit`` is also the unit used when showing the value to a person.
    """

    kind: str = "quantity"
    unit: str = "1"
    min: float | None = None
    max: float | None = None
    choices: tuple[str, ...] = ()
    doc: str = ""
    exclusive_min: bool = False


def Q(unit: str, doc: str = "", *, min: float | None = None, max: float | None = None,
      positive: bool = False) -> Param:
    """A physical quantity parameter (``positive`` means strictly > 0)."""
    if positive:
        return Param("quantity", unit, 0.0, max, (), doc, exclusive_min=True)
    return Param("quantity", unit, min, max, (), doc)


def Int(doc: str = "", *, min: int | None = None, max: int | None = None) -> Param:
    return Param("int", "1", min, max, (), doc)


def Choice(*choices: str, doc: str = "") -> Param:
    return Param("choice", "1", None, None, tuple(choices), doc)


def Bool(doc: str = "") -> Param:
    return Param("bool", "1", None, None, (), doc)


def Text(doc: str = "", *, allow_empty: bool = False) -> Param:
    """A free-text parameter (a point name, a file pattern).  Numbers given in YAML are kept as text."""
    return Param("text", "1", 0.0 if allow_empty else 1.0, None, (), doc)


@dataclass(frozen=True)
class Input:
    """A tabular data input (CSV) with the columns it must have."""

    columns: tuple[str, ...]
    doc: str = ""
    numeric: tuple[str, ...] | None = None  # columns that must be numbers (default: all but text ones)
    text: tuple[str, ...] = ()
    optional: bool = False  # an optional input may be absent (ctx.data has no entry for it then)


@dataclass
class AnalysisDef:
    name: str
    func: Callable[..., Any]
    params: dict[str, Param]
    inputs: dict[str, Input] = field(default_factory=dict)
    doc: str = ""


_REGISTRY: dict[str, AnalysisDef] = {}


def analysis(name: str, *, params: dict[str, Param], inputs: dict[str, Input] | None = None):
    """Register ``func`` as the analysis ``name``."""

    def deco(func):
        if name in _REGISTRY and _REGISTRY[name].func is not func:
            raise RuntimeError(f"analysis {name!r} registered twice")
        _REGISTRY[name] = AnalysisDef(name, func, dict(params), dict(inputs or {}),
                                      (func.__doc__ or "").strip())
        return func

    return deco


def _load_all() -> None:
    importlib.import_module("beerepro.analyses")


def get(name: str) -> AnalysisDef:
    _load_all()
    return _REGISTRY[name]


def names() -> Sequence[str]:
    _load_all()
    return sorted(_REGISTRY)
