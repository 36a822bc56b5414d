"""Registry of analyses and their figures.

An analysis declares its parameters as a frozen dataclass (fields with
:mod:`beerepro.params` metadata: unit, bounds, symbol), the data inputs it
reads (with their required columns), and the figures drawn from its stored
tables::

    @analysis("fig-s4", params=Fig4Params)
    def fig_s4(ctx) -> Result: ...          # ctx.params is a Fig4Params

    @figure("fig-s4")
    def fig_s4b_capillary_limit(stored): ...  # stored.tables, .values, .params

The engine never imports an analysis itself.  The layer above it (the API)
hands it a *loader*: a function that imports the module defining a named
analysis (built-in ones from the catalogue in :mod:`beerepro.analyses`,
plug-ins from the ``beerepro.analyses`` entry-point group), so only the
analysis that runs is loaded.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

from beerepro.params import Param, build, declarations

__all__ = ["Param", "Input", "AnalysisDef", "analysis", "figure", "get", "names", "set_loader"]


@dataclass(frozen=True)
class Input:
    """A tabular data input (CSV) with the columns it must have."""

    columns: tuple[str, ...]
    doc: str = ""
    numeric: tuple[str, ...] | None = None  # columns that must be numbers (default: all but text ones)
    text: tuple[str, ...] = ()
    optional: bool = False  # an optional input may be absent (ctx.data has no entry for it then)
    # columns naming a row (a component, a label): two rows with the same key are refused, naming both lines;
    # none for readings that may be repeated (a sweep, a trace), where a repeat is data
    key: tuple[str, ...] = ()
    # every numeric column's plausible physical range, in the unit the column is written in:
    # {column: (low, high, unit)}; a value outside it is refused at its line (a typo, or a file of other units)
    ranges: dict[str, tuple[float, float, str]] = field(default_factory=dict)
    integer: tuple[str, ...] = ()  # numeric columns that hold whole numbers (a frame, a count)
    may_be_empty: bool = False  # a header without rows is a valid file (a table a search left empty)

    def __post_init__(self):
        numeric = self.numeric_columns()
        for col, bound in self.ranges.items():
            if col not in numeric:
                raise ValueError(f"a range for {col!r}, which is not a numeric column of this input")
            if len(bound) != 3 or not bound[0] < bound[1]:
                raise ValueError(f"{col!r}: a range is (low, high, unit) with low below high, not {bound!r}")
        for col in self.integer:
            if col not in numeric:
                raise ValueError(f"{col!r} is declared whole-numbered but is not a numeric column of this input")

    def numeric_columns(self) -> tuple[str, ...]:
        return self.numeric if self.numeric is not None else tuple(c for c in self.columns if c not in self.text)


@dataclass
class AnalysisDef:
    name: str
    func: Callable[..., Any]
    params: dict[str, Param]
    inputs: dict[str, Input] = field(default_factory=dict)
    doc: str = ""
    params_type: type | None = None  # the dataclass the analysis receives as ctx.params
    figures: dict[str, Callable[[Any], Any]] = field(default_factory=dict)
    module: str = ""
    sweeps: bool = False  # whether the analysis runs over ctx.points(); a sweep given to one that does not is refused
    check: Callable[[Any], Any] | None = None  # a check of the typed params, run before anything is computed

    def build_params(self, values: dict[str, Any]):
        """The typed parameters (a ``params_type`` instance) from SI ``values``."""

        return build(self.params_type, values)


_REGISTRY: dict[str, AnalysisDef] = {}
_FIGURES: dict[str, dict[str, Callable]] = {}
_LOADER: Callable[[str], str] | None = None
_LISTER: Callable[[], Sequence[str]] | None = None


def analysis(name: str, *, params: type, inputs: dict[str, Input] | None = None, sweeps: bool = False,
             check: Callable[[Any], Any] | None = None):
    """Register ``func`` as the analysis ``name``; ``params`` is the dataclass whose fields
    (:mod:`beerepro.params` metadata) declare its parameters.  ``sweeps=True`` says the analysis runs over
    the sweep grid (``ctx.points()``); a spec may give a sweep only to such an analysis.  ``check(params)``,
    if given, raises a SpecError naming the parameter for values that are each allowed but not together;
    the engine runs it when the spec is prepared, before any run starts."""
    if not (isinstance(params, type) and dataclasses.is_dataclass(params)):
        raise TypeError("params must be a dataclass whose fields come from beerepro.params")
    decls, ptype = declarations(params), params

    def deco(func):
        if name in _REGISTRY and _REGISTRY[name].func is not func:
            raise RuntimeError(f"analysis {name!r} registered twice")
        figs = _FIGURES.setdefault(name, {})
        _REGISTRY[name] = AnalysisDef(name, func, decls, dict(inputs or {}), (func.__doc__ or "").strip(), ptype,
                                      figs, func.__module__, sweeps, check)
        return func

    return deco


def figure(analysis_name: str, name: str | None = None):
    """Register a figure of ``analysis_name``, drawn from stored results; saved as ``name`` (default: the
    function's name).  The function takes a :class:`~beerepro.engine.store.reader.Stored` and returns a figure."""

    def deco(func):
        _FIGURES.setdefault(analysis_name, {})[name or func.__name__] = func
        return func

    return deco


def set_loader(loader: Callable[[str], str], lister: Callable[[], Sequence[str]]) -> None:
    """Install how analyses are found: ``loader(name)`` imports the module that registers ``name``
    and returns its canonical name (raising KeyError if there is none); ``lister()`` names every
    analysis that can be loaded."""
    global _LOADER, _LISTER
    _LOADER, _LISTER = loader, lister


def get(name: str) -> AnalysisDef:
    if name not in _REGISTRY and _LOADER is not None:
        name = _LOADER(name)
    return _REGISTRY[name]


def names() -> Sequence[str]:
    listed = set(_LISTER()) if _LISTER is not None else set()
    return sorted(listed | set(_REGISTRY))
