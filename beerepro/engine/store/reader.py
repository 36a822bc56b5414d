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
