"""The supplement's conclusions, re-decided: does a mismatching number change what the paper concludes?

A number can be wrong while the conclusion drawn from it still holds (an inconsistency), or its error can
flip the conclusion (a decision inconsistency, in statcheck's terms). The ledger
(``experiments/ledger/conclusions.yaml``) lists each conclusion in our words with its place in the text,
the claims it rests on and the rule that decides it. Each is decided three ways:

- ``paper``: on the paper's own numbers (each claim's ``paper_value``); "as stated" when the rule reads a
  value the paper gives no number for;
- ``recomputed``: on the recomputed values;
- ``corrected``: as recomputed, but with the corrected reading of a claim whose number the recomputation
  found wrong (``corrected: {claim: the claim of its corrected reading}``), where the ledger names one.

Its status is what the last of those that applies says: ``holds``, ``changes`` (the paper's reading holds,
the recomputed one does not) or ``undecided`` (a value it needs is NaN or was not computed). ``fragile``
names the claims it rests on whose verdicts flip inside the assumptions' ranges (robustness below 1).

Rules, one per conclusion (operands: ``EXP/CLAIM`` for a claim's value, ``EXP/value:NAME`` for a computed
value, or a quantity such as ``"1 mN"``):

- ``holds: [EXP/CLAIM, ...]``: every claim's own comparison holds (reproduced);
- ``compare: [A, OP, B]`` with OP one of ``>``, ``>=``, ``<``, ``<=``;
- ``within: [A, LOW, HIGH]``.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from beerepro.engine.spec.locate import _where
from beerepro.engine.spec.yamlio import clip, load_yaml
from beerepro.errors import SpecError

LEDGER = Path("ledger") / "conclusions.yaml"  # under experiments/
BASELINE_NAME = "conclusions-baseline.csv"
COLUMNS = ["conclusion_id", "conclusion", "where", "rests_on", "paper", "recomputed", "corrected", "status",
           "fragile"]
BASELINE_COLUMNS = ["conclusion_id", "status", "fragile"]
_REF = re.compile(r"[A-Za-z][\w.-]*/[\w.:-]+")  # EXP/CLAIM or EXP/value:NAME (a quantity starts with its number)
OPS = {">": lambda a, b: a > b, ">=": lambda a, b: a >= b, "<": lambda a, b: a < b, "<=": lambda a, b: a <= b}
RULES = ("holds", "compare", "within")
KEYS = {"id", "conclusion", "where", "corrected", *RULES}


@dataclass(frozen=True)
class Conclusion:
    id: str
    conclusion: str
    where: str
    rule: str
    args: tuple
    corrected: dict[str, str] = field(default_factory=dict)

    def claims(self) -> list[str]:
        """Every ``EXP/CLAIM`` the rule reads (values and quantities left out), in order."""
        return [a for a in self.args if _is_ref(a) and "/value:" not in a]


def _is_ref(a) -> bool:
    return isinstance(a, str) and _REF.fullmatch(a.strip()) is not None


def load(path: Path) -> list[Conclusion]:
    """The ledger, checked: every mistake is a SpecError at its file and line."""
    data, lines = load_yaml(path)
    if not isinstance(data, dict) or not isinstance(data.get("conclusions"), list):
        raise SpecError("expected a mapping with a list 'conclusions:'", where=str(path))
    out, seen = [], set()
    for i, raw in enumerate(data["conclusions"]):
        at = _where(path, lines, ("conclusions", i))

        def bad(msg, key=None):
            return SpecError(msg, where=_where(path, lines, ("conclusions", i) + ((key,) if key else ())),
                             key=f"conclusions.{i}" + (f".{key}" if key else ""))

        if not isinstance(raw, dict):
            raise SpecError("each conclusion is a mapping", where=at, key=f"conclusions.{i}")
        unknown = sorted(set(raw) - KEYS)
        if unknown:
            raise bad(f"unknown key {clip(unknown[0])}; known: {', '.join(sorted(KEYS))}", unknown[0])
        for key in ("id", "conclusion", "where"):
            if not isinstance(raw.get(key), str) or not raw[key].strip():
                raise bad(f"needs {key}: a non-empty text", key)
        if raw["id"] in seen:
            raise bad(f"conclusion {raw['id']!r} listed twice", "id")
        seen.add(raw["id"])
        rules = [k for k in RULES if k in raw]
        if len(rules) != 1:
            raise bad(f"needs exactly one rule of {', '.join(RULES)} (has {len(rules)})")
        rule, args = rules[0], raw[rules[0]]
        if not isinstance(args, list) or not args:
            raise bad("a rule is a non-empty list", rule)
        if rule == "compare" and (len(args) != 3 or args[1] not in OPS):
            raise bad(f"compare is [A, OP, B] with OP one of {' '.join(OPS)}", rule)
        if rule == "within" and len(args) != 3:
            raise bad("within is [A, LOW, HIGH]", rule)
        if rule == "holds" and not all(_is_ref(a) and "/value:" not in a for a in args):
            raise bad("holds lists claims as EXPERIMENT/CLAIM", rule)
        if rule != "holds":
            for a in (args[0], args[2]) if rule == "compare" else args:
                if not (_is_ref(a) or _quantity(a) is not None):
                    raise bad(f"{clip(a)} is neither EXPERIMENT/CLAIM, EXPERIMENT/value:NAME nor a quantity", rule)
        corrected = raw.get("corrected") or {}
        if not isinstance(corrected, dict) or not all(isinstance(k, str) and isinstance(v, str)
                                                      for k, v in corrected.items()):
            raise bad("corrected maps EXPERIMENT/CLAIM to its corrected EXPERIMENT/CLAIM", "corrected")
        out.append(Conclusion(raw["id"], " ".join(raw["conclusion"].split()), raw["where"], rule, tuple(args),
                              dict(corrected)))
    return out


def _quantity(a) -> float | None:
    """``a`` (a number, or a quantity string such as ``"40 s"``) in SI, or None when it is neither."""
    if isinstance(a, (int, float)) and not isinstance(a, bool):
        return float(a)
    if not isinstance(a, str) or not re.match(r"\s*[-+]?\.?\d", a):
        return None
    from beerepro.engine.spec.units import UnitError, parse_quantity  # start-up time: pint only when deciding

    try:
        return float(parse_quantity(a).to_base_units().magnitude)
    except UnitError:
        return None


def _number(text: Any) -> float:
    if isinstance(text, bool):
        return float(text)
    if isinstance(text, (int, float)):
        return float(text)
    s = str(text).strip().lower()
    if s in ("true", "false"):
        return float(s == "true")
    try:
        return float(s)
    except ValueError:
        return math.nan


def _paper(text: str) -> float:
    """A claim's paper value as one number: a range by its middle, yes/no as 1/0."""
    parts = str(text).split("-") if "-" in str(text)[1:] and "e-" not in str(text) else [text]
    nums = [_number(p) for p in parts]
    return sum(nums) / len(nums) if nums else math.nan


class _Book:
    """The claims and values a report collected, and how to read an operand from them (SI)."""

    def __init__(self, claims: pd.DataFrame, values: pd.DataFrame):
        self.claims = {f"{r['experiment']}/{r['claim_id']}": r for r in claims.to_dict("records")} if len(claims) else {}
        self.values = {f"{r['experiment']}/value:{r['name']}": r for r in values.to_dict("records")} if len(values) else {}

    @staticmethod
    def _si(x: float, unit: str) -> float:
        from beerepro.engine.store.quantities import factor_from_si  # start-up time: pint only when deciding

        unit = (unit or "1").strip()
        return x if unit == "1" or not math.isfinite(x) else x / factor_from_si(unit)

    def operand(self, a, subs: dict[str, str]) -> tuple[float | None, float]:
        """(paper's number or None, recomputed number), both in SI."""
        if not isinstance(a, str):
            q = _quantity(a)
            return q, q
        if a in self.values:
            r = self.values.get(subs.get(a, a))
            if r is None:
                raise KeyError(subs[a])
            return None, _number(r["value"])
        if _is_ref(a):
            key = subs.get(a, a)
            if a not in self.claims or key not in self.claims:
                raise KeyError(key if a in self.claims else a)
            r, c = self.claims[a], self.claims[key]
            return self._si(_paper(r["paper_value"]), r["unit"]), self._si(_number(c["computed_value"]), c["unit"])
        q = _quantity(a)
        return q, q

    def holds(self, name: str, subs: dict[str, str]) -> float:
        """1 if the claim's own comparison holds, 0 if not, NaN if it could not be decided."""
        key = subs.get(name, name)
        if key not in self.claims:
            raise KeyError(key)
        v = self.claims[key]["verdict"]
        return 1.0 if v == "reproduced" else 0.0 if v in ("discrepancy", "erratum") else math.nan


def _decide(c: Conclusion, book: _Book, reading: str, subs: dict[str, str]) -> str:
    """``holds``, ``fails``, ``undecided`` or (paper reading without the paper's numbers) ``as stated``."""
    if c.rule == "holds":
        if reading == "paper":
            return "holds"
        got = [book.holds(n, subs) for n in c.args]
        return "undecided" if any(math.isnan(g) for g in got) else "holds" if all(got) else "fails"
    ops = [c.args[0], c.args[2]] if c.rule == "compare" else list(c.args)
    pairs = [book.operand(a, subs) for a in ops]
    xs = [p if reading == "paper" else r for p, r in pairs]
    if any(x is None for x in xs):
        return "as stated"
    if any(not math.isfinite(x) for x in xs):
        return "undecided"
    ok = OPS[c.args[1]](xs[0], xs[1]) if c.rule == "compare" else xs[1] <= xs[0] <= xs[2]
    return "holds" if ok else "fails"


def decide(ledger: list[Conclusion], claims: pd.DataFrame, values: pd.DataFrame) -> pd.DataFrame:
    """One row per conclusion (COLUMNS): its three readings, status and fragility."""
    book = _Book(claims, values)
    rows = []
    for c in ledger:
        try:
            paper = _decide(c, book, "paper", {})
            recomputed = _decide(c, book, "recomputed", {})
            corrected = _decide(c, book, "recomputed", c.corrected) if c.corrected else ""
        except KeyError as exc:  # a claim or value of an experiment that was not run: nothing to decide on
            paper, recomputed, corrected = "undecided", f"undecided ({exc.args[0]} not computed)", ""
        final = corrected or recomputed
        status = ("holds" if final == "holds" else "changes" if final == "fails" and paper in ("holds", "as stated")
                  else "undecided")
        fragile = [n for n in c.claims() if n in book.claims and _robustness(book.claims[n]) < 1]
        rows.append({"conclusion_id": c.id, "conclusion": c.conclusion, "where": c.where,
                     "rests_on": "; ".join(dict.fromkeys(c.claims() + [v for v in c.corrected.values()])),
                     "paper": paper, "recomputed": recomputed, "corrected": corrected, "status": status,
                     "fragile": "; ".join(fragile)})
    return pd.DataFrame(rows, columns=COLUMNS)


def _robustness(row: dict) -> float:
    r = _number(row.get("robustness", ""))
    return r if math.isfinite(r) else 1.0


def feeds(table: pd.DataFrame) -> dict[str, list[str]]:
    """``{EXP/CLAIM: ["conclusion_id (status)", ...]}``: what each claim's verdict bears on."""
    out: dict[str, list[str]] = {}
    for r in table.to_dict("records"):
        for name in filter(None, (x.strip() for x in r["rests_on"].split(";"))):
            out.setdefault(name, []).append(f"{r['conclusion_id']} ({r['status']})")
    return out


def compare(baseline: pd.DataFrame, table: pd.DataFrame) -> list[str]:
    """One line per conclusion whose status or fragility moved from the committed baseline (or that appeared
    or went)."""
    base = {r["conclusion_id"]: r for r in baseline.to_dict("records")}
    now = {r["conclusion_id"]: r for r in table.to_dict("records")}
    out = [f"conclusion removed: {k}" for k in base if k not in now]
    out += [f"conclusion added: {k} ({now[k]['status']})" for k in now if k not in base]
    for k in base.keys() & now.keys():
        for col in ("status", "fragile"):
            if str(base[k][col]) != str(now[k][col]):
                out.append(f"conclusion {k}: {col} {base[k][col] or '—'} -> {now[k][col] or '—'}")
    return sorted(out)
