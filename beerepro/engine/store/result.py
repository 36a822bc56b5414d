"""What an analysis returns: tables, named values, figure builders, notes."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import pandas as pd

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
    claim_notes: dict[str, str] = field(default_factory=dict)
    claims: pd.DataFrame | None = None
    timings: dict[str, float] = field(default_factory=dict)  # clock times: manifest only, never a CSV
    params_read: list[str] = field(default_factory=list)  # recorded by the engine (engine/run/depends.py)
    dependency_pass: str = ""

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
