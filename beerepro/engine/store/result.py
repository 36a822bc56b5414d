"""What an analysis returns: tables, named values, figure builders, notes."""
from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field

import pandas as pd

from beerepro.errors import SpecError

BASES = ("paper", "assumed", "synthetic", "calibrated", "user-data")


@dataclass
class Value:
    """A named scalar result, in SI (``unit`` is its SI unit string)."""

    value: float
    unit: str = "1"
    basis: str = "paper"
    description: str = ""
    # values this one was computed from (it rests on what they rest on); None: not said, and a yes/no
    # claim on it is then taken to rest on every assumption the run read (a nudge cannot flip a yes)
    derived_from: tuple[str, ...] | None = None
    depends_on: tuple[str, ...] = ()  # recorded by the engine: assumptions and inputs it rests on
    resolution: float = float("nan")  # estimated numerical error (same unit), NaN: not estimated
    # the paper's observations this value was fitted to: said by an analysis that fits, and added by the
    # engine from every calibrated assumption or input it rests on (engine/run/runner.record_fits)
    fitted_to: tuple[str, ...] = ()


@dataclass
class Result:
    tables: dict[str, pd.DataFrame] = field(default_factory=dict)
    values: dict[str, Value] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    texts: dict[str, str] = field(default_factory=dict)
    # {value name: sentences}: what the analysis says of a value; every claim that computes the value shows it
    explanations: dict[str, str] = field(default_factory=dict)
    claims: pd.DataFrame | None = None
    timings: dict[str, float] = field(default_factory=dict)  # clock times: manifest only, never a CSV
    params_read: list[str] = field(default_factory=list)  # recorded by the engine (engine/run/depends.py)
    dependency_pass: str = ""
    # {table: {"columns": {col: unit}, "rows": {col: unit column}}}: what add_table declared
    table_units: dict[str, dict[str, dict[str, str]]] = field(default_factory=dict)

    def add_value(self, name: str, value: float, unit: str = "1", *, basis: str = "paper",
                  description: str = "", derived_from: tuple[str, ...] | None = None, resolution: float | None = None,
                  fitted_to: tuple[str, ...] = ()) -> None:
        """``basis``: what the analysis knows the value rests on besides the params it reads (an input's
        basis, or ``calibrated``); the engine records the rest.  ``derived_from``: names of values this one
        is computed from (a yes/no verdict from amplitudes; ``()`` for a check whose own nudge decides).  ``resolution``: its numerical error estimate.
        ``fitted_to``: the paper's observations this analysis fitted the value to (a calibration's targets)."""
        if basis not in BASES:
            raise ValueError(f"unknown basis {basis!r}")
        if name in self.values:
            raise ValueError(f"value {name!r} added twice")
        v = float(value)
        self.values[name] = Value(v, unit, basis, description, None if derived_from is None else tuple(derived_from),
                                  resolution=float("nan") if resolution is None else abs(float(resolution)),
                                  fitted_to=tuple(fitted_to))

    def fitted(self, observations, *, only_calibrated: bool = True) -> None:
        """Every value here (``only_calibrated``: every value of basis ``calibrated``) was fitted to
        ``observations``: a run under a parameter set that a search fitted to them."""
        obs = tuple(observations)
        for v in self.values.values():
            if v.basis == "calibrated" or not only_calibrated:
                v.fitted_to = tuple(sorted(set(v.fitted_to) | set(obs)))

    def add_timing(self, name: str, seconds: float) -> None:
        """A clock-time measurement: it goes to the manifest, not to values.csv (same inputs, same bytes)."""
        self.timings[name] = round(float(seconds), 6)

    def add_table(self, name: str, df: pd.DataFrame, units: dict[str, str] | None = None,
                  row_units: dict[str, str] | None = None) -> None:
        """``df`` holds SI numbers.  ``units``: the unit each named column is written in (``{"width_mm":
        "mm"}``); the writer converts it from SI and keeps the column's name.  ``row_units``: a long table's
        value columns whose unit differs by row, each naming the column that holds that row's unit
        (``{"value": "unit"}``; the unit column is written as given).  A column not named is written as it is."""
        if name in self.tables:
            raise ValueError(f"table {name!r} added twice")
        df = df.reset_index(drop=True)
        declared = check_table_units(name, df, dict(units or {}), dict(row_units or {}))
        self.tables[name] = df
        if declared["columns"] or declared["rows"]:
            self.table_units[name] = declared

    def add_text(self, name: str, text: str) -> None:
        """A text artefact (e.g. a fit report), written as ``NAME.txt``."""
        self.texts[name] = text

    def explain(self, value: str, text: str) -> None:
        """Say ``text`` of the value named ``value``: the note of every claim that computes it (``computed:``
        in the spec) carries the text, whatever the claim is called, so no claim id is written in code.  Said
        twice, the texts join in order; an empty text says nothing."""
        if not text:
            return
        prev = self.explanations.get(value)
        self.explanations[value] = f"{prev} {text}" if prev else text

    def value(self, name: str) -> float:
        return self.values[name].value

    def values_frame(self) -> pd.DataFrame:
        rows = [(k, v.value, v.unit) for k, v in self.values.items()]
        return pd.DataFrame(rows, columns=["name", "value", "unit"])

    def __repr__(self) -> str:  # short, for notebooks
        t = ", ".join(self.tables)
        return (f"Result(tables=[{t}], values={len(self.values)}, "
                f"claims={0 if self.claims is None else len(self.claims)})")


def _numbers(col: pd.Series) -> bool:
    """Whether every value of ``col`` is a number (or missing): an empty table's columns count."""
    if pd.api.types.is_bool_dtype(col):
        return False
    if pd.api.types.is_numeric_dtype(col):
        return True
    return all(isinstance(v, numbers.Real) and not isinstance(v, bool) for v in col.dropna())


def check_table_units(table: str, df: pd.DataFrame, units: dict[str, str], rows: dict[str, str]) -> dict:
    """The declaration of :meth:`Result.add_table`, checked: every column named exists and is numeric,
    every unit is one pint knows and has a factor from SI; a mistake is one line naming table and column."""
    from beerepro.engine.store.quantities import (  # start-up time: pint only when a table declares units
        UnitError,
        factor_from_si,
    )

    def refuse(col: str, why: str):
        return SpecError(why, where=f"table {table}", key=col)

    for col, unit in list(units.items()) + list(rows.items()):
        if col not in df.columns:
            raise refuse(col, f"declares a unit for a column the table does not have (it has {', '.join(map(str, df.columns))})")
        if not _numbers(df[col]):
            raise refuse(col, f"declares a unit for a column of {df[col].dtype} values, not numbers")
    for col, unit in units.items():
        try:
            factor_from_si(unit)
        except UnitError as exc:
            raise refuse(col, str(exc)) from None
    for col, ucol in rows.items():
        if col in units:
            raise refuse(col, "declared both with one unit and with a unit per row")
        if ucol not in df.columns:
            raise refuse(col, f"takes each row's unit from column {ucol!r}, which the table does not have")
        for i, unit in enumerate(df[ucol]):
            try:
                factor_from_si(str(unit))
            except UnitError as exc:
                raise SpecError(f"row {i}: {exc}", where=f"table {table}", key=ucol) from None
    return {"columns": {str(k): str(v) for k, v in units.items()}, "rows": {str(k): str(v) for k, v in rows.items()}}


def isfinite(x: float) -> bool:
    try:
        return math.isfinite(float(x))
    except (TypeError, ValueError):
        return False
