"""What each computed value rests on: recorded from the run, not declared in the spec.

Two passes, both in the engine:

1. **Recording.**  The analysis gets ``ctx.params`` as a recording copy of its params dataclass
   (every field it reads, directly or through physics code, is logged) and ``ctx.data`` as a
   recording mapping (every input it opens is logged).  A call of ``ctx.points()`` counts as
   reading every parameter, since sweep points carry them all to wherever they run.
2. **Perturbation.**  Each assumption the run read is nudged (a quantity by a relative 2**-20
   inside its bounds, an integer by one, a flag flipped, a choice changed) and the analysis is run
   again without writing anything; a value depends on the assumption when it changes.  All are
   nudged together first: a value that does not move rests on none of them.  Then, for the values
   that moved, one by one, unless more than ``SINGLE_LIMIT`` were read (the simulator
   experiments): there a value that moves is taken to rest on all of them.

A value derived from others (a yes/no verdict of the analysis, ``derived_from=`` in
``Result.add_value``) rests on what they rest on, since a nudge seldom flips a yes into a no.

The basis of a value follows (strongest first): ``user-data`` (a user's file), ``synthetic``
(a shipped synthetic file), ``calibrated`` (the analysis fitted it to a paper value), ``assumed``
(a value the paper does not state), ``paper`` (only stated numbers and inputs transcribed from
the paper).
"""
from __future__ import annotations

import dataclasses
import math
from typing import Any

from beerepro.errors import SpecError

BASIS_RANK = ("paper", "assumed", "calibrated", "synthetic", "user-data")
SINGLE_LIMIT = 12  # read assumptions nudged one by one up to this many; above it, together
NUDGE = 2.0 ** -20

_CLASSES: dict[type, type] = {}


def _rebuild(cls, values):
    return cls(**values)


def _recording_class(cls: type) -> type:
    if cls in _CLASSES:
        return _CLASSES[cls]
    names = frozenset(f.name for f in dataclasses.fields(cls))

    def __getattribute__(self, name):  # noqa: N807
        if name in names:
            log = object.__getattribute__(self, "__dict__").get("_beerepro_log")
            if log is not None:
                log.add(name)
        return object.__getattribute__(self, name)

    def __reduce__(self):  # noqa: N807 - a worker process gets the plain dataclass
        d = object.__getattribute__(self, "__dict__")
        return _rebuild, (cls, {n: d[n] for n in names if n in d})

    sub = type(cls.__name__, (cls,), {"__getattribute__": __getattribute__, "__reduce__": __reduce__,
                                      "__module__": cls.__module__, "__qualname__": cls.__qualname__})
    _CLASSES[cls] = sub
    return sub


def recording(instance: Any, log: set[str]) -> Any:
    """A copy of the dataclass ``instance`` that adds each field name it is asked for to ``log``."""
    sub = _recording_class(type(instance))
    obj = object.__new__(sub)
    d = object.__getattribute__(obj, "__dict__")
    d.update(object.__getattribute__(instance, "__dict__"))
    d["_beerepro_log"] = log
    return obj


class RecordingData(dict):
    """``ctx.data``: a dict that logs which inputs the analysis opens."""

    def __init__(self, data: dict, log: set[str]):
        super().__init__(data)
        self.log = log

    def __getitem__(self, key):
        self.log.add(key)
        return super().__getitem__(key)

    def get(self, key, default=None):
        if key in self:
            self.log.add(key)
        return super().get(key, default)

    def items(self):
        self.log.update(self.keys())
        return super().items()

    def values(self):
        self.log.update(self.keys())
        return super().values()


def nudged(value: Any, decl, k: int = 0) -> Any:
    """A value next to ``value`` that still satisfies the declaration (None if there is none).

    The ``k``-th assumption of a joint nudge moves by its own relative step, alternately up and down,
    so that no two cancel (P and T nudged by the same factor leave n = PV/RT unchanged)."""
    if decl.kind == "quantity":
        rel = NUDGE * (1 + 0.37 * k)
        step = abs(value) * rel if value != 0 else rel * (abs(decl.max) if decl.max else 1e-6)
        for v in ((value + step, value - step) if k % 2 == 0 else (value - step, value + step)):
            if (decl.min is None or v > decl.min or (v == decl.min and not decl.exclusive_min)) and \
                    (decl.max is None or v <= decl.max):
                return v
        return None
    if decl.kind == "int":
        for v in (value + 1, value - 1):
            if (decl.min is None or v >= decl.min) and (decl.max is None or v <= decl.max):
                return v
        return None
    if decl.kind == "bool":
        return not value
    if decl.kind == "choice":
        others = [c for c in decl.choices if c != value]
        return others[0] if others else None
    return None


def _same(a: float, b: float) -> bool:
    return a == b or (math.isnan(a) and math.isnan(b))


def _changed(base, other) -> set[str]:
    if other is None:
        return set(base.values)
    return {n for n, v in base.values.items()
            if n not in other.values or not _same(v.value, other.values[n].value)}


def _rerun(run_analysis, resolved, changes: dict[str, Any], needed: set[str] | None = None):
    """The analysis's Result with ``changes`` applied to the params (None if that run fails); ``needed``, the
    values compared, is passed on (an analysis may skip a section that produces none of them)."""
    params = dict(resolved.params)
    params.update(changes)
    sweep = {k: v for k, v in resolved.sweep.items()}
    r2 = dataclasses.replace(resolved, params=params, sweep=sweep)
    try:
        return run_analysis(r2, needed)
    except (SpecError, ArithmeticError, ValueError, RuntimeError):
        return None  # the nudged run fails: every value is taken to depend on the nudged names


def trace(resolved, run_analysis, result, read_params: set[str], needed: set[str]) -> dict[str, set[str]]:
    """``{value name: assumptions it depends on}`` for the values in ``needed``.

    ``run_analysis(resolved, needed)`` runs the analysis on a modified spec and returns its Result; it is
    asked only for the values in ``needed`` (a missing other value is never compared).
    Only assumptions the run read are nudged; a swept assumption is taken to affect every value.
    A value that moves when all are nudged together but under no single nudge (an interaction, or a
    threshold crossed only jointly) is taken to rest on all of them.
    """
    assumed = [n for n in resolved.spec.assumptions if n in read_params and n in resolved.analysis.params]
    deps: dict[str, set[str]] = {n: set() for n in result.values}
    if not assumed or not needed:
        return deps
    swept = [n for n in assumed if n in resolved.sweep]
    for n in swept:
        for v in deps.values():
            v.add(n)
    nudges = {}
    for k, n in enumerate(assumed):
        if n in swept:
            continue
        nv = nudged(resolved.params[n], resolved.analysis.params[n], k)
        if nv is None:  # cannot be moved (text, or pinned by its bounds): conservatively, everything
            for v in deps.values():
                v.add(n)
        else:
            nudges[n] = nv
    if not nudges:
        return deps
    moved = _changed(result, _rerun(run_analysis, resolved, nudges, needed)) & needed  # all together first
    if not moved:
        return deps
    if len(nudges) > SINGLE_LIMIT or len(nudges) == 1:
        for name in moved:
            deps[name].update(nudges)
        return deps
    for n, nv in nudges.items():  # then one by one, for the values that moved
        for name in _changed(result, _rerun(run_analysis, resolved, {n: nv}, moved)) & moved:
            deps[name].add(n)
    for name in moved:  # moved together, by no single nudge: conservatively, on every nudged name
        if not deps[name] & set(nudges):
            deps[name].update(nudges)
    return deps


def close_derived(result, deps: dict[str, set[str]]) -> dict[str, set[str]]:
    """A value ``derived_from`` others rests on theirs too (followed to a fixed point)."""
    out = {k: set(v) for k, v in deps.items()}
    changed = True
    while changed:
        changed = False
        for name, val in result.values.items():
            for src in getattr(val, "derived_from", ()) or ():
                extra = out.get(src, set()) - out.setdefault(name, set())
                if extra:
                    out[name] |= extra
                    changed = True
    return out


def derive_basis(value_basis: str, assumptions: set[str], input_bases: list[str]) -> str:
    """The strongest of: the inputs' bases, ``calibrated`` (said by the analysis), ``assumed``, ``paper``."""
    found = {"paper"}
    if assumptions:
        found.add("assumed")
    if value_basis in BASIS_RANK:
        found.add(value_basis)
    found.update(b for b in input_bases if b in BASIS_RANK)
    return max(found, key=BASIS_RANK.index)
