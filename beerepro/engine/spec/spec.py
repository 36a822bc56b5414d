"""Experiment specs: YAML -> validated, resolved spec with every value in SI.

Loading keeps the YAML line of every key, so each mistake is reported as
``file:line: key: what is wrong``.  Resolution merges ``params`` and
``assumptions`` (one namespace), applies run-time overrides, checks every
name and dimension against the analysis's declaration, and converts to SI.
"""
from __future__ import annotations

import difflib

import copy
import hashlib
import itertools
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from beerepro.engine.spec import registry
from beerepro.engine.spec.units import UnitError, from_si, parse_quantity, to_si
from beerepro.errors import SpecError, override_error

_SpecError = SpecError

from beerepro.engine.spec.schema import Spec, SweepRange, parse_spec
from beerepro.engine.spec.yamlio import _line_for, clip, load_yaml  # noqa: E402,F401

#: the most points a sweep may have, along one range and over its whole grid (the largest shipped grid
#: has a few hundred); a bigger request is refused before anything is allocated
MAX_SWEEP_NUM = 10_000
MAX_SWEEP_POINTS = 50_000
#: the longest value text quoted back: anything longer is not a parameter value
MAX_VALUE_CHARS = 200


# --------------------------------------------------------------------- resolution


@dataclass
class Resolved:
    """A spec ready to run: every parameter in SI, inputs located, sweep expanded."""

    spec: Spec
    path: Path
    analysis: registry.AnalysisDef
    params: dict[str, Any]
    sweep: dict[str, list[Any]]
    inputs: dict[str, Path]
    input_basis: dict[str, str]
    seed: int
    overrides: dict[str, Any] = field(default_factory=dict)
    lines: dict[tuple, int] = field(default_factory=dict)
    user_fit: bool = False
    quick_key: str = ""  # hash of the request as given (see runner.quick_key)

    @property
    def id(self) -> str:
        return self.spec.id

    def points(self) -> list[dict[str, Any]]:
        """The sweep grid (Cartesian product, in spec order) as full parameter dicts."""
        if not self.sweep:
            return [dict(self.params)]
        keys = list(self.sweep)
        out = []
        for combo in itertools.product(*(self.sweep[k] for k in keys)):
            p = dict(self.params)
            p.update(zip(keys, combo))
            out.append(p)
        return out

    def canonical(self) -> dict[str, Any]:
        """JSON-safe description of everything that determines the result."""
        return {
            "id": self.spec.id,
            "analysis": self.analysis.name,
            "params": self.params,
            "sweep": self.sweep,
            "seed": self.seed,
            "claims": [c.model_dump() for c in self.spec.claims],
            "inputs": {k: str(v) for k, v in self.inputs.items()},
            "input_basis": self.input_basis,
            "user_fit": self.user_fit,
        }

    def spec_hash(self) -> str:
        blob = json.dumps(self.canonical(), sort_keys=True, default=str).encode()
        return hashlib.sha256(blob).hexdigest()

    def describe_sweep(self, name: str) -> str:
        decl = self.analysis.params[name]
        if decl.kind == "quantity":
            return f"[{', '.join(f'{from_si(x, decl.unit):g}' for x in self.sweep[name])}] {decl.unit}"
        return f"[{', '.join(str(x) for x in self.sweep[name])}]"

    def describe_param(self, name: str) -> str:
        decl = self.analysis.params[name]
        v = self.params[name]
        if decl.kind == "quantity":
            return f"{from_si(v, decl.unit):.6g} {decl.unit}"
        return str(v)


def _convert(name: str, raw: Any, decl: registry.Param, where: str | None, key: str) -> Any:
    """Check ``raw`` against ``decl`` and convert it to SI.  ``where`` is None for a run-time override."""

    def SpecError(message, *, where, key):  # noqa: N802 - locate the error, or name the override
        if where is None:
            return override_error(message, key)
        return _SpecError(message, where=where, key=key)

    if isinstance(raw, str) and len(raw) > MAX_VALUE_CHARS:
        raise SpecError(f"a value of {len(raw)} characters is not a parameter value: {clip(raw, 40)}",
                        where=where, key=key)
    if isinstance(raw, int) and not isinstance(raw, bool) and abs(raw) > 10**300:
        raise SpecError("a whole number too large to use", where=where, key=key)
    if decl.kind == "quantity":
        try:
            v = to_si(raw, decl.unit)
        except UnitError as exc:
            raise SpecError(str(exc), where=where, key=key) from None
        if v != v:
            raise SpecError("NaN is not a value", where=where, key=key)
        if v in (float("inf"), float("-inf")):
            raise SpecError(f"must be a finite number, got {clip(raw)}", where=where, key=key)
        lo, hi = decl.min, decl.max
        if decl.exclusive_min and lo is not None and not v > lo:
            raise SpecError(f"must be > {from_si(lo, decl.unit):g} {decl.unit}, got {clip(raw)}", where=where, key=key)
        if not decl.exclusive_min and lo is not None and v < lo:
            raise SpecError(f"must be >= {from_si(lo, decl.unit):g} {decl.unit}, got {clip(raw)}", where=where, key=key)
        if hi is not None and v > hi:
            raise SpecError(f"must be <= {from_si(hi, decl.unit):g} {decl.unit}, got {clip(raw)}", where=where, key=key)
        return v
    if decl.kind == "int":
        if isinstance(raw, bool) or not isinstance(raw, int):
            if isinstance(raw, float) and raw.is_integer():
                raw = int(raw)
            else:
                raise SpecError(f"must be a whole number, got {clip(raw)}", where=where, key=key)
        if decl.min is not None and raw < decl.min:
            raise SpecError(f"must be >= {decl.min:g}, got {raw}", where=where, key=key)
        if decl.max is not None and raw > decl.max:
            raise SpecError(f"must be <= {decl.max:g}, got {raw}", where=where, key=key)
        return int(raw)
    if decl.kind == "bool":
        if not isinstance(raw, bool):
            raise SpecError(f"must be true or false, got {clip(raw)}", where=where, key=key)
        return raw
    if decl.kind == "text":
        if isinstance(raw, bool) or not isinstance(raw, (str, int, float)):
            raise SpecError(f"must be text, got {clip(raw)}", where=where, key=key)
        text = str(raw).strip() if isinstance(raw, str) else (str(int(raw)) if float(raw).is_integer() else str(raw))
        if decl.min and not text:
            raise SpecError("must not be empty", where=where, key=key)
        return text
    if decl.kind == "choice":
        if raw not in decl.choices:
            raise SpecError(f"must be one of {', '.join(decl.choices)}; got {clip(raw)}", where=where, key=key)
        return raw
    raise AssertionError(decl.kind)


def _expand_sweep(name, entry, decl, where, key) -> list[Any]:
    if isinstance(entry, SweepRange):
        import numpy as np

        if entry.num > MAX_SWEEP_NUM:
            msg = f"num = {entry.num} points is more than the {MAX_SWEEP_NUM} a sweep range may have"
            raise override_error(msg, key) if where is None else SpecError(msg, where=where, key=key + ".num")

        a = _convert(name, entry.start, decl, where, key + ".start")
        b = _convert(name, entry.stop, decl, where, key + ".stop")
        if entry.spacing == "log":
            if a <= 0 or b <= 0:
                msg = "log spacing needs positive start and stop"
                raise override_error(msg, key) if where is None else SpecError(msg, where=where, key=key)
            vals = np.geomspace(a, b, entry.num)
        else:
            vals = np.linspace(a, b, entry.num)
        return [float(v) for v in vals]
    if not isinstance(entry, list):
        entry = [entry]
    if not entry:
        msg = "a sweep needs at least one point"
        raise override_error(msg, key) if where is None else SpecError(msg, where=where, key=key)
    return [_convert(name, v, decl, where, f"{key}[{i}]") for i, v in enumerate(entry)]


def stated_overrides(resolved: "Resolved") -> list[str]:
    """The overridden names that are numbers the paper states: a spec ``params`` entry, unless it is a
    numerical setting (an entry that gives a description and no source).  Overriding an assumption, a
    setting, an analysis default the spec does not list, or a sweep grid leaves the paper's stated
    numbers as they are."""
    out = []
    for name in resolved.overrides:
        if name not in resolved.spec.params or name in resolved.spec.assumptions:
            continue
        entry = resolved.spec.params[name]
        setting = isinstance(entry, dict) and not str(entry.get("source") or "").strip()
        if not setting:
            out.append(name)
    return sorted(out)


def _shipped_basis(given: Path, entry, spec_path: Path) -> str | None:
    """The shipped input's basis when ``given`` has the same bytes as the spec's own file, else None."""
    if entry is None:
        return None

    shipped = Path(entry.path)
    if not shipped.is_absolute():
        shipped = spec_path.parent / shipped
    try:
        if given.stat().st_size != shipped.stat().st_size:
            return None
        same = file_digest(given) == file_digest(shipped)
    except OSError:
        return None
    if not same:
        return None
    return "synthetic" if entry.synthetic else ("paper" if _shipped_file(shipped) else "user-data")


def _shipped_file(p: Path) -> bool:
    """Whether data file ``p`` is one of the shipped transcriptions under experiments/ (the paper's own
    numbers); any other file a spec names is the user's data, whichever spec names it."""

    try:
        return Path(p).resolve().is_relative_to(experiments_dir().resolve())
    except OSError:
        return False


def resolve(spec: Spec, path: Path, lines: dict[tuple, int], overrides: dict[str, Any] | None = None,
            inputs: dict[str, Path] | None = None, user_fit: bool = False, reads_inputs: bool = True) -> Resolved:
    """Check ``spec`` against its analysis and convert everything to SI.

    ``reads_inputs=False``: the run will not read its optional inputs (a search that writes the files a
    later check reads), so an optional input whose file does not exist yet is left out, not refused.

    ``overrides`` maps a param/assumption name (or ``sweep.NAME``, or ``seed``)
    to a raw value (number, unit string, or for sweeps a list).
    ``inputs`` replaces data files by name (the user's own data for ``fit``).
    """
    overrides = dict(overrides or {})
    try:
        adef = registry.get(spec.analysis)
    except KeyError:
        raise SpecError(f"unknown analysis {spec.analysis!r}; known: {', '.join(registry.names())}",
                        where=_where(path, lines, ("analysis",)), key="analysis") from None
    raw: dict[str, tuple[Any, str, str]] = {}
    ranges: dict[str, tuple[float, float]] = {}
    for name, entry in spec.params.items():
        value = entry["value"] if isinstance(entry, dict) else entry
        raw[name] = (value, _where(path, lines, ("params", name)), f"params.{name}")
    for name, entry in spec.assumptions.items():
        raw[name] = (entry.value, _where(path, lines, ("assumptions", name)), f"assumptions.{name}")
        if entry.range is not None and name in adef.params:
            decl = adef.params[name]
            lo = _convert(name, entry.range[0], decl, _where(path, lines, ("assumptions", name, "range")),
                          f"assumptions.{name}.range")
            hi = _convert(name, entry.range[1], decl, _where(path, lines, ("assumptions", name, "range")),
                          f"assumptions.{name}.range")
            if lo > hi:
                raise SpecError("range must be [low, high]", where=_where(path, lines, ("assumptions", name)),
                                key=f"assumptions.{name}.range")
            if decl.kind == "quantity":
                ranges[name] = (lo, hi)
    sweep_raw: dict[str, tuple[Any, str, str]] = {
        k: (v, _where(path, lines, ("sweep", k)), f"sweep.{k}") for k, v in spec.sweep.items()}
    seed = spec.seed
    for key, value in overrides.items():
        if key == "seed":
            if isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise override_error(f"seed must be a whole number >= 0, got {value!r}", "seed")
            seed = value
        elif key.startswith("sweep."):
            name = key[len("sweep."):]
            if isinstance(value, dict):
                try:
                    value = SweepRange(**value)
                except ValidationError as exc:
                    raise override_error(exc.errors()[0]["msg"], key) from None
            sweep_raw[name] = (value, None, key)
        else:
            raw[key] = (value, None, key)
    if sweep_raw and not getattr(adef, "sweeps", False):
        name, (_, where, key) = next(iter(sweep_raw.items()))
        msg = (f"analysis {adef.name!r} does not sweep its parameters: a sweep would be ignored; give one value "
               "(under params: or assumptions:) instead")
        raise override_error(msg, key) if where is None else SpecError(msg, where=where, key=key)
    for name, (_, where, key) in list(raw.items()) + list(sweep_raw.items()):
        if name not in adef.params:
            close = difflib.get_close_matches(name, list(adef.params), n=1)
            hint = f"did you mean {close[0]!r}? " if close else ""
            msg = f"unknown parameter for analysis {adef.name!r}; {hint}known: {', '.join(sorted(adef.params))}"
            raise override_error(msg, key) if where is None else SpecError(msg, where=where, key=key)
    missing = [n for n in adef.params if n not in raw]
    if missing:
        raise SpecError(f"missing parameter(s) {', '.join(missing)} (give them under params: or assumptions:)",
                        where=str(path), key="params")
    params = {n: _convert(n, v, adef.params[n], w, k) for n, (v, w, k) in raw.items()}
    params = {n: params[n] for n in adef.params}  # declaration order
    for name, (lo, hi) in ranges.items():  # the spec's own value must lie in the range it declares
        own = _convert(name, spec.assumptions[name].value, adef.params[name],
                       _where(path, lines, ("assumptions", name, "value")), f"assumptions.{name}.value")
        if not lo <= own <= hi:
            decl = adef.params[name]
            raise SpecError(f"value {clip(spec.assumptions[name].value)} lies outside its own range "
                            f"[{from_si(lo, decl.unit):g}, {from_si(hi, decl.unit):g}] {decl.unit}",
                            where=_where(path, lines, ("assumptions", name, "value")),
                            key=f"assumptions.{name}.value")
    sweep = {n: _expand_sweep(n, v, adef.params[n], w, k) for n, (v, w, k) in sweep_raw.items()}
    n_points = 1
    for n in sweep:
        n_points *= len(sweep[n])
    if n_points > MAX_SWEEP_POINTS:
        sizes = " × ".join(f"{len(v)} {n}" for n, v in sweep.items())
        msg = f"the sweep grid has {n_points} points ({sizes}); at most {MAX_SWEEP_POINTS} are allowed"
        over = [k for _, _, k in sweep_raw.values()]
        if all(w is None for _, w, _ in sweep_raw.values()):
            raise override_error(msg, over[-1])
        raise SpecError(msg, where=_where(path, lines, ("sweep",)), key="sweep")
    # inputs
    ipaths: dict[str, Path] = {}
    basis: dict[str, str] = {}
    given = dict(inputs or {})
    for name in given:
        if name not in adef.inputs:
            raise SpecError(f"this experiment takes no input {name!r}; inputs: {', '.join(adef.inputs) or 'none'}",
                            param=name, origin="input")
    for name in adef.inputs:
        if name in given:
            ipaths[name] = Path(given[name])
            # a byte-for-byte copy of the file the spec ships is that file, not the user's data
            basis[name] = _shipped_basis(ipaths[name], spec.inputs.get(name), path) or "user-data"
            continue
        if adef.inputs[name].optional and (name not in spec.inputs or user_fit):
            continue  # on a user's fit an optional input is used only when the user gives it
        if name not in spec.inputs:
            raise SpecError(f"missing input {name!r}", where=_where(path, lines, ("inputs",)), key=f"inputs.{name}")
        entry = spec.inputs[name]
        p = Path(entry.path)
        if not p.is_absolute():
            p = (path.parent / p)
        ipaths[name] = p
        basis[name] = "synthetic" if entry.synthetic else ("paper" if _shipped_file(p) else "user-data")
    for name in spec.inputs:
        if name not in adef.inputs:
            raise SpecError(f"analysis {adef.name!r} takes no input {name!r}", where=_where(path, lines, ("inputs", name)),
                            key=f"inputs.{name}")
    for name, p in list(ipaths.items()):
        if not p.is_file():
            if not reads_inputs and name not in given and adef.inputs[name].optional:
                del ipaths[name]
                basis.pop(name, None)
                continue
            if name in given:
                raise SpecError(f"data file not found: {p}", param=name, origin="input")
            raise SpecError(f"data file not found: {p}", where=_where(path, lines, ("inputs", name, "path")),
                            key=f"inputs.{name}.path")
    # claims must name values; that can only be checked after the run, but
    # their units can be checked now
    for i, c in enumerate(spec.claims):
        try:
            parse_quantity(f"1 {c.unit}" if c.unit not in ("1", "") else 1.0)
        except UnitError:
            raise SpecError(f"unknown unit {c.unit!r}", where=_where(path, lines, ("claims", i, "unit")),
                            key=f"claims.{i}.unit") from None
        for field_name in ("note", "note_shipped"):  # formats and parameter names now, not after a long run
            if getattr(c, field_name).strip():

                check_note_template(getattr(c, field_name), adef, _where(path, lines, ("claims", i, field_name)),
                                    f"claims.{i}.{field_name}")
        for dep in c.depends_on:
            if dep not in adef.params:
                raise SpecError(f"depends on unknown parameter {dep!r}",
                                where=_where(path, lines, ("claims", i, "depends_on")), key=f"claims.{i}.depends_on")
    return Resolved(spec, path, adef, params, sweep, ipaths, basis, seed, copy.deepcopy(overrides), lines,
                    user_fit)


# --------------------------------------------------------------------- locating specs

from beerepro.engine.spec.locate import _where, locate_param_error
from beerepro.engine.spec.templates import check_note_template
from beerepro.engine.store.layout import (  # noqa: E402,F401
    EXPERIMENTS_DIR_ENV,
    all_spec_paths,
    experiments_dir,
    find_spec,
)
from beerepro.engine.store.provenance import file_digest


def load(ref: str | Path) -> tuple[Spec, Path, dict[tuple, int]]:
    path = find_spec(ref)
    data, lines = load_yaml(path)
    return parse_spec(data, lines, path), path, lines


def precheck(resolved: "Resolved") -> None:
    """The analysis's own check of its typed params (``@analysis(check=...)``), before anything runs, so a
    bad combination is refused in one line before the run's start line is printed."""
    check = resolved.analysis.check
    if check is None:
        return
    try:
        check(resolved.analysis.build_params(resolved.params))
    except SpecError as exc:
        raise locate_param_error(exc, resolved) from None
