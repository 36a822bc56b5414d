"""Compare two sets of results: the parameters each run was given, then values and claim verdicts side by
side (``beerepro diff A B``).

``A`` and ``B`` are each either one experiment's results folder (it holds
``manifest.json``) or a results root (``results/``), whose experiment folders
are paired by their path below the root (``fig-s4``, ``user/pose``...).
Numbers are compared at a relative and an absolute tolerance; text (a
verdict, a boolean value) must be equal.  Like ``dvc metrics diff``, only
what changed is listed unless every row is asked for.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from beerepro.errors import SpecError


@dataclass(frozen=True)
class Row:
    experiment: str
    kind: str          # "param" (what the run was given), "value", "claim" (computed value), "verdict", or
    #                    "experiment" (results of it on one side only: one row, not one per value)
    name: str
    a: str
    b: str
    unit: str
    change: str        # "", "+1.2e-3" (B - A), "rel 4e-6", "added", "removed", "changed"
    within: bool       # True when A and B agree within the tolerance

    def record(self) -> dict:
        return {"experiment": self.experiment, "kind": self.kind, "name": self.name, "a": self.a, "b": self.b,
                "unit": self.unit, "change": self.change, "within_tolerance": self.within}


def _experiments(root: Path) -> dict[str, Path]:
    if not root.is_dir():
        raise SpecError("no such results folder", where=str(root))
    if (root / "manifest.json").is_file():
        return {root.name: root}
    found = {str(m.parent.relative_to(root)): m.parent for m in sorted(root.glob("**/manifest.json"))
             if not any(part.startswith(".") for part in m.relative_to(root).parts)}
    if not found:
        raise SpecError("holds no beerepro results (no manifest.json in it or below it)", where=str(root))
    return found


def _read(path: Path, key: str, *needed: str) -> dict[str, dict]:
    """``{row[key]: row}`` of a values.csv/claims.csv; a damaged file is one line naming it."""
    import csv

    if not path.is_file():
        return {}
    try:
        with path.open(newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            lost = [c for c in (key, *needed) if c not in (reader.fieldnames or [])]
            if lost:
                raise SpecError(f"has no {lost[0]!r} column: not a {path.name} beerepro wrote", where=f"{path}:1")
            out = {}
            for row in reader:
                if any(row.get(c) is None for c in (key, *needed)) or None in row:
                    raise SpecError("row does not have one field per column", where=f"{path}:{reader.line_num}")
                out[row[key]] = row
            return out
    except UnicodeError:
        raise SpecError("is not a UTF-8 text CSV file", where=str(path)) from None
    except csv.Error as exc:
        raise SpecError(f"cannot parse CSV ({str(exc)[:80]})", where=str(path)) from None
    except OSError as exc:
        raise SpecError(f"cannot read it ({exc.strerror or type(exc).__name__})", where=str(path)) from None


def _number(text: str) -> float | None:
    try:
        x = float(text)
    except (TypeError, ValueError):
        return None
    return x


def _compare(a: str | None, b: str | None, rtol: float, atol: float) -> tuple[str, bool]:
    if a is None:
        return "added", False
    if b is None:
        return "removed", False
    xa, xb = _number(a), _number(b)
    if xa is None or xb is None:
        return ("", True) if a == b else ("changed", False)
    if math.isnan(xa) and math.isnan(xb):
        return "", True
    if xa == xb:
        return "", True
    d = xb - xa
    within = abs(d) <= atol + rtol * max(abs(xa), abs(xb))
    rel = abs(d) / abs(xa) if xa else math.inf
    return f"{d:+.3g} (rel {rel:.2g})", within


def _params(folder: Path) -> dict[str, tuple[str, str]]:
    """``{name: (value, unit)}`` the run was given (its manifest's params_si, SI), and its seed."""
    import json

    try:
        m = json.loads((folder / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    out = {}
    for name, entry in (m.get("params_si") or {}).items():
        if isinstance(entry, dict):
            v = entry.get("value")
            shown = f"{v:.10g}" if isinstance(v, float) else str(v)  # 10 digits, as the CSVs write numbers
            out[name] = (shown, str(entry.get("unit") or ""))
    if "seed" in m:
        out["seed"] = (str(m["seed"]), "")
    return out


def _param_rows(exp: str, pa: Path, pb: Path, rtol: float, atol: float) -> list[Row]:
    """The parameters that differ between the two runs, first: what explains the values that follow."""
    qa, qb = _params(pa), _params(pb)
    rows = []
    for name in sorted(set(qa) | set(qb)):
        a, b = qa.get(name), qb.get(name)
        change, within = _compare(a and a[0], b and b[0], rtol, atol)
        rows.append(Row(exp, "param", name, a[0] if a else "", b[0] if b else "", (a or b)[1], change, within))
    return rows


def diff(dir_a: Path, dir_b: Path, *, rtol: float = 1e-9, atol: float = 0.0) -> list[Row]:
    """Every value and claim of the experiments in ``dir_a`` and ``dir_b``, compared."""
    if not (rtol >= 0 and atol >= 0):
        raise SpecError("tolerances must be zero or positive", param="rtol", origin="option")
    ea, eb = _experiments(Path(dir_a)), _experiments(Path(dir_b))
    if len(ea) == 1 and len(eb) == 1 and set(ea) != set(eb):  # two single experiments: compare them
        (na, pa), (nb, pb) = next(iter(ea.items())), next(iter(eb.items()))
        ea, eb = {na if na == nb else f"{na} vs {nb}": pa}, {na if na == nb else f"{na} vs {nb}": pb}
    rows: list[Row] = []
    for exp in sorted(set(ea) | set(eb)):
        pa, pb = ea.get(exp), eb.get(exp)
        if pa is None or pb is None:  # on one side only: say so once, with what it holds
            there = pa or pb
            n_v = len(_read(there / "values.csv", "name", "value"))
            n_c = len(_read(there / "claims.csv", "claim_id", "computed_value", "verdict"))
            held = f"{n_v} values, {n_c} claims"
            rows.append(Row(exp, "experiment", exp, held if pa else "", held if pb else "", "",
                            "removed" if pb is None else "added", False))
            continue
        rows += _param_rows(exp, pa, pb, rtol, atol)
        va = _read(pa / "values.csv", "name", "value") if pa else {}
        vb = _read(pb / "values.csv", "name", "value") if pb else {}
        for name in sorted(set(va) | set(vb)):
            ra, rb = va.get(name), vb.get(name)
            change, within = _compare(ra and ra["value"], rb and rb["value"], rtol, atol)
            unit = (ra or rb).get("unit", "")
            rows.append(Row(exp, "value", name, ra["value"] if ra else "", rb["value"] if rb else "", unit,
                            change, within))
        ca = _read(pa / "claims.csv", "claim_id", "computed_value", "verdict") if pa else {}
        cb = _read(pb / "claims.csv", "claim_id", "computed_value", "verdict") if pb else {}
        for cid in sorted(set(ca) | set(cb)):
            ra, rb = ca.get(cid), cb.get(cid)
            unit = (ra or rb).get("unit", "")
            change, within = _compare(ra and ra["computed_value"], rb and rb["computed_value"], rtol, atol)
            rows.append(Row(exp, "claim", cid, ra["computed_value"] if ra else "", rb["computed_value"] if rb else "",
                            unit, change, within))
            change, within = _compare(ra and ra["verdict"], rb and rb["verdict"], 0.0, 0.0)
            rows.append(Row(exp, "verdict", cid, ra["verdict"] if ra else "", rb["verdict"] if rb else "", "",
                            change, within))
    return rows
