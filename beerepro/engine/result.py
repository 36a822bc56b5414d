"""What an analysis returns: tables, named values, figure builders, notes."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import pandas as pd

BASES = ("paper", "synthetic", "calibrated", "user-data")


@dataclass
class Value:
    """A named scalar result, in SI (``unit`` is its SI unit string)."""

    value: float
    unit: str = "1"
    basis: str = "paper"
    description: str = ""


@dataclass
class Result:
    tables: dict[str, pd.DataFrame] = field(default_factory=dict)
    values: dict[str, Value] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)
    texts: dict[str, str] = field(default_factory=dict)
    claim_notes: dict[str, str] = field(default_factory=dict)
    claims: pd.DataFrame | None = None
    timings: dict[str, float] = field(default_factory=dict)  # clock times: manifest only, never a CSV

    def add_value(self, name: str, value: float, unit: str = "1", *, basis: str = "paper",
                  description: str = "") -> None:
        if basis not in BASES:
            raise ValueError(f"unknown basis {basis!r}")
        if name in self.values:
            raise ValueError(f"value {name!r} added twice")
        v = float(value)
        self.values[name] = Value(v, unit, basis, description)

    def add_timing(self, name: str, seconds: float) -> None:
        """A clock-time measurement: it goes to the manifest, not to values.csv (same inputs, same bytes)."""
        self.timings[name] = round(float(seconds), 6)

    def add_table(self, name: str, df: pd.DataFrame) -> None:
        if name in self.tables:
            raise ValueError(f"table {name!r} added twice")
        self.tables[name] = df.reset_index(drop=True)

    def add_text(self, name: str, text: str) -> None:
        """A text artefact (e.g. a fit report), written as ``NAME.txt``."""
        self.texts[name] = text

    def note_claim(self, claim_id: str, note: str) -> None:
        """Attach an analysis-side explanation to a claim's note."""
        prev = self.claim_notes.get(claim_id)
        self.claim_notes[claim_id] = f"{prev} {note}" if prev else note

    def value(self, name: str) -> float:
        return self.values[name].value

    def values_frame(self) -> pd.DataFrame:
        rows = [(k, v.value, v.unit) for k, v in self.values.items()]
        return pd.DataFrame(rows, columns=["name", "value", "unit"])

    def __repr__(self) -> str:  # short, for notebooks
        t = ", ".join(self.tables)
        return (f"Result(tables=[{t}], values={len(self.values)}, "
                f"claims={0 if self.claims is None else len(self.claims)})")


def isfinite(x: float) -> bool:
    try:
        return math.isfinite(float(x))
    except (TypeError, ValueError):
        return False
