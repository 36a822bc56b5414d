"""The schema of an experiment spec (pydantic), and its parsing with errors located by YAML line."""
from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from beerepro.engine.spec.yamlio import _line_for
from beerepro.errors import SpecError

# --------------------------------------------------------------------- schema

Scalar = Union[float, int, str, bool]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Source(_Strict):
    section: str
    figure: str | None = None
    equation: str | None = None
    table: str | None = None

    def text(self) -> str:
        return ", ".join(x for x in (self.section, self.figure, self.table, self.equation) if x)


class ParamEntry(_Strict):
    value: Any
    symbol: str | None = None
    description: str | None = None
    source: str | None = None


class AssumptionEntry(_Strict):
    value: Any
    range: list[Any] | None = Field(default=None, min_length=2, max_length=2)
    alternatives: list[Any] | None = Field(default=None, min_length=1)
    source: str
    symbol: str | None = None
    description: str | None = None
    # the paper's observations this value was chosen to reproduce (a calibration): every computed value
    # the engine finds resting on it was fitted to them, and a claim of one of them is a round trip
    calibrated_to: list[str] = Field(default_factory=list)


class InputEntry(_Strict):
    path: str
    synthetic: bool = False
    generator: str | None = None
    description: str | None = None
    calibrated_to: list[str] = Field(default_factory=list)  # as for an assumption: what the file was fitted to


class Tolerance(_Strict):
    # finite and not negative: an infinite tolerance would make any value agree
    rel: float | None = Field(default=None, ge=0, allow_inf_nan=False)
    abs: float | None = Field(default=None, ge=0, allow_inf_nan=False)
    rounding: bool = False

    def describe(self) -> str:
        parts = []
        if self.rel is not None:
            parts.append(f"rel {self.rel:g}")
        if self.abs is not None:
            parts.append(f"abs {self.abs:g}")
        if self.rounding:
            parts.append("rounding")
        return " + ".join(parts) or "exact"


class ClaimEntry(_Strict):
    id: str
    claim: str
    where: str
    paper_value: Union[float, list[float], bool]
    unit: str = "1"
    computed: str
    tolerance: Tolerance = Field(default_factory=lambda: Tolerance(rounding=True))
    # assertions only: the engine computes both, and refuses a shipped run whose result disagrees
    basis: Literal["paper", "assumed", "synthetic", "calibrated", "user-data"] | None = None
    mismatch: Literal["discrepancy", "erratum"] | None = None
    verdict: Literal["not-checkable"] | None = None
    target: bool = False
    # the paper's observations this claim tests (default: the claim's own id); a value fitted to one of them
    # (``calibrated_to``, or a fit of the analysis) makes the claim a round trip, never evidence
    observes: list[str] = Field(default_factory=list)
    # a yes/no of direction or monotonicity over a sweep, whose spread over the assumptions the analysis
    # cannot afford to compute itself (a simulator): it holds only if it holds in every committed
    # fragility sample as well (engine/claims/claims.py)
    trend: bool = False
    shipped_only: bool = False
    depends_on: list[str] = Field(default_factory=list)
    note: str = ""          # a template: {NAME|UNIT:FORMAT} is filled from a computed value or a parameter
    note_shipped: str = ""  # appended only when every input is a shipped file (never on a user's data)

    @field_validator("paper_value")
    @classmethod
    def _range(cls, v):
        import math

        vals = v if isinstance(v, list) else [v]
        if any(not isinstance(x, bool) and not math.isfinite(x) for x in vals):
            raise ValueError("a paper value must be a finite number")
        if isinstance(v, list):
            if len(v) != 2 or v[0] > v[1]:
                raise ValueError("a range must be [low, high] with low <= high")
        return v


class SweepRange(_Strict):
    start: Any
    stop: Any
    num: int = Field(ge=1)
    spacing: Literal["linear", "log"] = "linear"


ID_PATTERN = re.compile(r"[a-z0-9][a-z0-9-]*")
ID_MAX = 100
#: names the results folder uses for itself: a spec may not take them as its id
RESERVED_IDS = frozenset({"user", "runs", "report", "tmp"})


def check_id(v: str) -> str:
    """An experiment id names a folder under results/: lower-case letters, digits and hyphens."""
    if not isinstance(v, str) or not ID_PATTERN.fullmatch(v):
        raise ValueError("an id is lower-case letters, digits and hyphens, starting with a letter or digit "
                         "(such as fig-s4)")
    if len(v) > ID_MAX:
        raise ValueError(f"an id has at most {ID_MAX} characters")
    if v in RESERVED_IDS:
        raise ValueError(f"{v!r} is reserved for the results folder's own use; choose another id")
    return v


class Spec(_Strict):
    id: str
    title: str
    source: Source
    analysis: str
    description: str = ""
    params: dict[str, Any] = Field(default_factory=dict)
    assumptions: dict[str, AssumptionEntry] = Field(default_factory=dict)
    inputs: dict[str, InputEntry] = Field(default_factory=dict)
    sweep: dict[str, Union[list[Any], SweepRange]] = Field(default_factory=dict)
    seed: int = Field(default=0, ge=0, strict=True)  # true is no seed
    claims: list[ClaimEntry] = Field(default_factory=list)
    fit: bool = False

    @field_validator("id")
    @classmethod
    def _id(cls, v):
        return check_id(v)


def _param_entry(raw: Any) -> ParamEntry:
    if isinstance(raw, dict):
        return ParamEntry(**raw)
    return ParamEntry(value=raw)


_UNION_BRANCHES = ("float", "int", "str", "bool", "list[float]", "list[any]", "SweepRange", "list[Any]")


def _located(err: dict, lines: dict[tuple, int], path: Path, prefix: tuple = ()) -> SpecError:
    """One pydantic error as a located SpecError (the union branch names pydantic adds to ``loc`` dropped)."""
    loc = prefix + tuple(err["loc"])
    clean = tuple(x for x in loc if not (isinstance(x, str) and ("[" in x or x in _UNION_BRANCHES)))
    msg = err["msg"]
    if err["type"] == "extra_forbidden":
        msg = "unknown key"
    elif err["type"] == "missing":
        msg = "required key is missing"
    line = _line_for(lines, clean)
    return SpecError(msg, where=f"{path}:{line}" if line else str(path), key=".".join(map(str, clean)) or None)


def _each_key_once(errors: list[SpecError]) -> list[SpecError]:
    """One error per key: a value that fits no branch of a union gives one pydantic error per branch."""
    seen, out = set(), []
    for e in errors:
        if (e.where, e.key) not in seen:
            seen.add((e.where, e.key))
            out.append(e)
    return out


def parse_spec(data: Any, lines: dict[tuple, int], path: Path) -> Spec:
    """The spec, checked whole: every mistake found is reported at once, each located (file:line: key)."""
    if not isinstance(data, dict):
        raise SpecError("a spec must be a YAML mapping (id:, title:, analysis: ...)", where=str(path))
    errors: list[SpecError] = []
    try:
        spec = Spec(**data)
    except ValidationError as exc:
        errors += [_located(e, lines, path) for e in exc.errors()]
        spec = None
    raw_params = spec.params if spec is not None else (data.get("params") if isinstance(data.get("params"), dict)
                                                        else {})
    for name, raw in raw_params.items():
        try:
            _param_entry(raw)
        except ValidationError as exc:
            errors += [_located(e, lines, path, ("params", name)) for e in exc.errors()]
        except TypeError:
            pass  # not a mapping of keys: the Spec model has said so
    if spec is not None:
        ids = [c.id for c in spec.claims]
        for d in sorted({i for i in ids if ids.count(i) > 1}):
            i = ids.index(d)
            errors.append(SpecError(f"claim id {d!r} used twice", where=f"{path}:{_line_for(lines, ('claims', i))}",
                                    key=f"claims.{i}.id"))
        for n in sorted(set(spec.params) & set(spec.assumptions)):
            errors.append(SpecError("a name is either a param or an assumption, not both",
                                    where=f"{path}:{_line_for(lines, ('assumptions', n))}", key=f"assumptions.{n}"))
    if errors:
        def line(e: SpecError) -> int:
            tail = (e.where or "").rpartition(":")[2]
            return int(tail) if tail.isdigit() else 0

        raise SpecError.group(sorted(_each_key_once(errors), key=line))
    return spec
