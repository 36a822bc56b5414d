"""A stored result read back from ``results/ID/``: what every figure draws from.

A figure function receives a :class:`Stored` and nothing else, so
``beerepro figures ID`` can redraw an experiment's figures from its results
folder without recomputing, and a figure can never show a number that the
tables, values or manifest do not hold.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import pandas as pd

from beerepro.engine.store.manifest import read_manifest
from beerepro.engine.store.quantities import factor_from_si, in_unit, same_dimension, symbol
from beerepro.errors import SpecError


@dataclass
class Stored:
    tables: dict[str, pd.DataFrame]
    values: dict[str, float]
    units: dict[str, str]
    params: Any  # the analysis's params dataclass (or a dict for an untyped analysis)
    manifest: dict = field(default_factory=dict)

    def value(self, name: str) -> float:
        return self.values[name]

    def value_in(self, name: str, unit: str) -> float:
        """Value ``name`` (stored in SI) expressed in ``unit``; another dimension than its own is refused."""
        return in_unit(self.values[name], unit, si=self.units[name])

    def _declared(self, table: str, col: str) -> tuple[str, str | None]:
        """(kind, unit): ``("column", unit)`` for a column declared with one unit, ``("rows", unit column)``
        for one whose unit differs by row; a column declared neither way is refused in one line."""
        decl = (self.manifest.get("table_units") or {}).get(table) or {}
        if col in decl.get("columns", {}):
            return "column", decl["columns"][col]
        if col in decl.get("rows", {}):
            return "rows", decl["rows"][col]
        raise SpecError("has no declared unit (Result.add_table(units=...))", where=f"table {table}", key=col)

    def unit(self, table: str, col: str) -> str:
        """The unit column ``col`` of ``table`` is written in, as the analysis declared it (``"mm"``)."""
        kind, unit = self._declared(table, col)
        if kind == "rows":
            raise SpecError(f"has a unit per row (column {unit!r}), not one unit", where=f"table {table}", key=col)
        return unit

    def symbol(self, table: str, col: str) -> str:
        """The written unit of ``col`` as a reader expects it on an axis (``µm``, ``°``, ``µN·m``)."""
        return symbol(self.unit(table, col))

    def si(self, table: str, col: str):
        """Column ``col`` of ``table`` in SI (a numpy array), whatever unit it was written in."""
        kind, unit = self._declared(table, col)
        t = self.tables[table]
        if kind == "rows":
            return (t[col] / t[unit].map(lambda u: factor_from_si(str(u))).astype(float)).to_numpy()
        return (t[col] / factor_from_si(unit)).to_numpy()

    def column(self, table: str, col: str, unit: str):
        """Column ``col`` of ``table`` in ``unit``; a unit of another dimension than the declared one is
        refused in one line."""
        declared = self.unit(table, col)
        if not same_dimension(declared, unit):
            raise SpecError(f"is written in {declared!r}: it cannot be read in {unit!r} (another dimension)",
                            where=f"table {table}", key=col)
        return self.si(table, col) * factor_from_si(unit)

    @property
    def sweep(self) -> dict[str, list]:
        return self.manifest.get("sweep_si") or {}

    @property
    def inputs(self) -> dict[str, Path]:
        return {k: Path(v["path"]) for k, v in (self.manifest.get("inputs") or {}).items()}

    @property
    def notes(self) -> str:
        return self.manifest.get("_notes", "")

    @classmethod
    def read(cls, directory: Path, build_params: Callable[[dict], Any] | None = None,
             manifest: dict | None = None) -> "Stored":
        d = Path(directory)
        if manifest is None:

            manifest = read_manifest(d)
            if manifest is None:
                raise SpecError("no readable beerepro manifest here (missing, not UTF-8 or not a JSON object)",
                                where=str(d / "manifest.json"))
        tables = {p.stem: pd.read_csv(p) for p in sorted((d / "tables").glob("*.csv"))}
        values: dict[str, float] = {}
        units: dict[str, str] = {}
        vp = d / "values.csv"
        if vp.is_file():
            for row in pd.read_csv(vp, keep_default_na=False).itertuples(index=False):
                values[str(row.name)] = float(row.value) if str(row.value) != "" else float("nan")
                units[str(row.name)] = str(row.unit)
        si = {k: v["value"] for k, v in (manifest.get("params_si") or {}).items()}
        params = build_params(si) if build_params else si
        return cls(tables, values, units, params, manifest)
