"""Checking the paper's numeric claims against recomputed values.

Verdicts:
  reproduced     the computed value agrees with the paper's within tolerance
  discrepancy    it does not (the model, data or assumptions disagree with the paper)
  erratum        it does not, and the computed value rests on nothing but numbers the paper
                 states (no assumption, no data file but a transcribed table, no calibration):
                 the paper's own numbers disagree.  Decided here, from the recorded basis.
  not-checkable  the value cannot be checked here: it was a generator's or a
                 calibration's target and the round trip holds (reading back an input),
                 or it needs data the paper does not publish
A round trip (a value fitted to the very observation the claim states, recorded as ``fitted_to``:
a calibrated assumption or input it rests on, or a fit the analysis made) is never ``reproduced``:
it holds (``not-checkable``) or fails (``discrepancy``: even the fit cannot reach the target).
Bases: paper, assumed, synthetic, calibrated, user-data (what the computed value rests on, recorded
by the engine: see engine/run/depends.py).
"""
from __future__ import annotations

import math
import re
from decimal import Decimal

import pandas as pd

from beerepro.engine.spec.locate import _where
from beerepro.engine.spec.schema import ClaimEntry
from beerepro.engine.spec.spec import Resolved, stated_overrides
from beerepro.engine.spec.templates import _FIELD, _check_format
from beerepro.engine.spec.units import convert, si_unit
from beerepro.engine.store.committed import committed_verdicts
from beerepro.engine.store.layout import is_shipped_spec
from beerepro.engine.store.result import Result
from beerepro.errors import SpecError

CLAIM_COLUMNS = ["claim_id", "paper_value", "computed_value", "unit", "tolerance", "verdict", "basis", "note",
                 "claim", "where", "depends_on", "resolution", "evidence", "fitted_to"]
VERDICTS = ("reproduced", "discrepancy", "erratum", "not-checkable")
BASIS_ORDER = ("paper", "assumed", "calibrated", "synthetic", "user-data")
#: what each basis means, for every legend of the reports (one text per basis of BASIS_ORDER)
BASIS_MEANING = {
    "paper": "only the paper's stated numbers",
    "assumed": "also a value the paper does not state, assumed with its source",
    "calibrated": "also a value chosen or fitted so that the model meets an observation",
    "synthetic": "the shipped synthetic data (the paper's raw data are not public)",
    "user-data": "a user's own data file",
}


def basis_legend() -> str:
    """One sentence naming every basis with its meaning, in BASIS_ORDER."""
    return "; ".join(f"`{b}` ({BASIS_MEANING[b]})" for b in BASIS_ORDER)


def mismatch_kind(basis: str) -> str:
    """``erratum`` only when the value rests on the paper's stated numbers alone, else ``discrepancy``."""
    return "erratum" if basis == "paper" else "discrepancy"


def _paper_run(resolved: Resolved) -> bool:
    """The shipped spec of its id, with the paper's stated numbers as shipped: not a fit on the user's data,
    and no stated number overridden (assumptions, as a fragility sample moves them, and numerical
    settings may be)."""

    return not resolved.user_fit and not stated_overrides(resolved) and is_shipped_spec(resolved.path, resolved.id)


def trend_spread(resolved: Resolved, c: ClaimEntry, verdict: str, committed: dict) -> tuple[str, str]:
    """(verdict, note) of a ``trend`` claim once the spread over the assumptions is read: a direction that
    holds at the default values but not in every committed fragility sample is not settled by the model
    (``discrepancy``), as fig-s12 asks every corner of its box to agree.  Read on the shipped spec's own
    run only: a sample or a run with overrides keeps its pointwise verdict (``committed`` caches the file)."""

    if resolved.user_fit or resolved.overrides or not is_shipped_spec(resolved.path, resolved.id):
        return verdict, ""
    if "info" not in committed:

        committed["info"] = committed_verdicts(resolved.id, resolved.path)
    info = committed["info"]
    if info is None or c.id not in info["verdicts"]:
        return verdict, ("The spread over the assumptions is not sampled (no committed fragility samples hold "
                         "this claim), so the direction is judged at the default values only.")
    vs = info["verdicts"][c.id]
    k, n = vs.count("reproduced"), len(vs)
    when = f"committed fragility samples of {info['date']}" + \
        (", from a spec changed since" if info["spec_changed"] else "") + \
        (f"; {info['failed']} more did not run" if info["failed"] else "")
    if verdict == "reproduced" and k < n:
        return "discrepancy", (f"Holds at the default values but not across the plausible assumptions: it holds in "
                               f"{k} of {n} {when}, so the model does not settle the direction.")
    return verdict, f"Across the plausible assumptions it holds in {k} of {n} {when}."


def rounding_halfwidth(x: float) -> float:
    """Half a unit in the last stated digit of ``x`` (3.8 -> 0.05, 16 -> 0.5, 1.3e-5 -> 5e-7)."""
    if x == 0:
        return 0.5
    d = Decimal(repr(float(x))).normalize()
    exp = d.as_tuple().exponent
    if isinstance(float(x), float) and float(x).is_integer() and exp > 0:
        exp = 0  # "500" is taken as stated to the unit
    return 0.5 * 10.0 ** exp


def _fmt_paper(pv) -> str:
    if isinstance(pv, bool):
        return "true" if pv else "false"
    if isinstance(pv, list):
        return f"{pv[0]:g}-{pv[1]:g}"
    return f"{pv:g}"


def _undecided(c: ClaimEntry) -> str:
    """Why a claim whose value is not a number gets no verdict: a quantity not computed from these inputs, or a
    yes/no the analysis left undecided (NaN: e.g. a search that found nothing, which shows nothing)."""
    return ("undecided: the analysis could neither confirm nor rule it out" if isinstance(c.paper_value, bool)
            else "not computed from these inputs")


def check_one(c: ClaimEntry, computed: float) -> tuple[bool, str]:
    """Whether ``computed`` (in the claim's unit) agrees with the paper's value."""
    pv = c.paper_value
    tol = c.tolerance
    if isinstance(pv, bool):
        return (bool(round(computed)) == pv) if math.isfinite(computed) else False, "boolean"
    if not math.isfinite(computed):
        return False, tol.describe()
    if isinstance(pv, list):
        lo, hi = pv
        slack = 0.0
        if tol.abs is not None:
            slack = max(slack, tol.abs)
        if tol.rel is not None:
            slack = max(slack, tol.rel * max(abs(lo), abs(hi)))
        if tol.rounding:
            slack = max(slack, rounding_halfwidth(lo), rounding_halfwidth(hi))
        return lo - slack <= computed <= hi + slack, f"range {tol.describe()}"
    allowed = 0.0
    if tol.abs is not None:
        allowed = max(allowed, tol.abs)
    if tol.rel is not None:
        allowed = max(allowed, tol.rel * abs(pv))
    if tol.rounding:
        allowed = max(allowed, rounding_halfwidth(pv))
    return abs(computed - pv) <= allowed * (1 + 1e-12), tol.describe()


def within_resolution(c, computed: float, resolution) -> bool:
    """Whether a numeric claim's check would come out differently somewhere within ``computed`` ±
    ``resolution`` (its numerical error): then the value is *flat* against the bound."""
    if resolution in ("", None) or not resolution > 0 or isinstance(c.paper_value, bool) or c.target \
            or not math.isfinite(computed):
        return False
    ok = check_one(c, computed)[0]
    return check_one(c, computed - resolution)[0] != ok or check_one(c, computed + resolution)[0] != ok


def _resolution(val, unit: str):
    """The value's numerical error estimate in the claim's unit ("" when none was estimated)."""
    r = val.resolution
    if not math.isfinite(r):
        return ""
    try:
        r = convert(r, val.unit, unit) if val.unit != unit else r
    except Exception:
        return ""
    return float(f"{abs(r):.3g}")


def evidence(result: Result, val) -> str:
    """The values a derived (yes/no) value was computed from, ``name=value[±resolution]`` in SI, so the
    baseline guards what a verdict rests on, not only the verdict."""
    out = []
    for n in val.derived_from or ():
        if n in result.values:
            v = result.values[n]
            res = f"±{v.resolution:.3g}" if math.isfinite(v.resolution) else ""
            out.append(f"{n}={v.value:.10g}{res}")
    return ";".join(out)


def render_note(template: str, resolved: Resolved, result: Result, where: str, key: str) -> str:
    """Fill ``{NAME|UNIT:FORMAT}`` fields of a claim note from the run.

    NAME is a value the analysis produced or a parameter of the spec (both SI); UNIT, optional,
    is the unit to show it in (``deg``, ``mN``, ``percent``); FORMAT is a Python format spec
    (``.1f``, ``.3g``).  A note therefore never carries a number typed in by hand that the code
    computes, and stays true on a user's data and parameters.
    """

    def fill(m: re.Match) -> str:
        name, unit, fmt = m.group(1), (m.group(2) or "").strip(), m.group(3) or "g"
        _check_format(m.group(0), name, fmt, where, key)
        decl = resolved.analysis.params.get(name)
        if name in result.values:
            value, from_unit = result.values[name].value, result.values[name].unit
        elif name in resolved.params and decl is not None and decl.kind == "quantity":
            value, from_unit = resolved.params[name], si_unit(decl.unit)
        elif name in resolved.params and decl is not None and decl.kind == "int":
            value, from_unit = resolved.params[name], "1"
        elif decl is not None:
            raise SpecError(f"note names parameter {name!r}, a {decl.kind}, which is not a number to show",
                            where=where, key=key)
        else:
            raise SpecError(f"note names {name!r}, which is neither a computed value nor a parameter",
                            where=where, key=key)
        try:
            shown = convert(value, from_unit, unit) if unit and unit != from_unit else value
            return format(shown, fmt)
        except Exception:
            raise SpecError(f"note field {m.group(0)!r}: cannot show {name} ({from_unit}) as {unit or 'a number'} "
                            f"with format {fmt!r}", where=where, key=key) from None

    return _FIELD.sub(fill, template)


def evaluate(resolved: Resolved, result: Result) -> pd.DataFrame:
    unknown = sorted(set(result.explanations) - set(result.values))
    if unknown:  # the analysis's own mistake, not the user's: a text said of a value it never added
        raise ValueError(f"explanations of values the analysis did not add: {', '.join(unknown)}")
    rows, committed = [], {}
    for i, c in enumerate(resolved.spec.claims):
        if c.shipped_only and resolved.user_fit:
            continue  # a check of the shipped (e.g. synthetic) data only: meaningless on a user's file
        if c.computed not in result.values:
            raise SpecError(
                f"claim computes {c.computed!r}, which the analysis does not produce; "
                f"it produces: {', '.join(sorted(result.values))}",
                where=_where(resolved.path, resolved.lines, ("claims", i, "computed")), key=f"claims.{i}.computed")
        val = result.values[c.computed]
        try:
            computed = convert(val.value, val.unit, c.unit) if val.unit != c.unit else val.value
        except Exception:
            raise SpecError(f"value {c.computed!r} is in {val.unit}, which cannot be expressed in {c.unit!r}",
                            where=_where(resolved.path, resolved.lines, ("claims", i, "unit")),
                            key=f"claims.{i}.unit") from None
        basis = val.basis
        asserting = not resolved.user_fit and not resolved.overrides
        if c.basis and asserting and c.basis != basis:
            raise SpecError(f"the spec asserts basis {c.basis}, but the engine recorded {basis} "
                            f"(depends on: {', '.join(val.depends_on) or 'stated numbers only'})",
                            where=_where(resolved.path, resolved.lines, ("claims", i, "basis")), key=f"claims.{i}.basis")
        ok, tol_text = check_one(c, computed)
        flat = within_resolution(c, computed, _resolution(val, c.unit))
        ok = ok and not flat
        notes = []
        shipped = not resolved.user_fit and "user-data" not in resolved.input_basis.values()
        for field_name, text in (("note", c.note), ("note_shipped", c.note_shipped if shipped else "")):
            if text.strip():
                notes.append(render_note(text.strip(), resolved, result,
                                         _where(resolved.path, resolved.lines, ("claims", i, field_name)),
                                         f"claims.{i}.{field_name}"))
        if c.computed in result.explanations:
            notes.append(result.explanations[c.computed])
        own_data = resolved.user_fit and "user-data" in resolved.input_basis.values()
        fitted = sorted(set(val.fitted_to) & set(c.observes or [c.id]))
        target = c.target and not own_data  # a fit on a copy of the shipped file reads the same targets back
        if fitted or target:  # a round trip: it can hold or fail, never reproduce
            why = (f"the value was fitted to {', '.join(fitted)}" if fitted else
                   "the paper's value was an input to this result (a generator's target, a calibration or a "
                   "back-solve)")
            if not math.isfinite(computed):
                verdict = "not-checkable"
                notes.insert(0, f"{_undecided(c)} ({why}).")
            elif ok:
                verdict = "not-checkable"
                notes.insert(0, f"round trip holds: {why}, so agreement is not evidence.")
            else:
                verdict = "discrepancy"
                notes.insert(0, f"round trip FAILS: {why}, and even so the model misses it.")
        elif c.verdict == "not-checkable":
            verdict = "not-checkable"
        elif not math.isfinite(computed):
            verdict = "not-checkable"
            notes.insert(0, _undecided(c) + ".")
        elif ok:
            verdict = "reproduced"
        elif flat:  # the tolerance's bound lies within the value's resolution: neither agrees nor disagrees
            verdict = "discrepancy"
            notes.insert(0, f"Flat: {computed:.4g} {c.unit} is within its numerical resolution "
                            f"(±{_resolution(val, c.unit):.2g}) of the tolerance's bound, so it supports neither "
                            "agreement nor disagreement.")
        else:
            verdict = mismatch_kind(basis)
            if verdict == "erratum" and not _paper_run(resolved):
                verdict = "discrepancy"
                notes.insert(0, "the value rests on stated numbers only, but this is not the shipped spec's own run "
                                "(a stated value overridden, a user's spec or a fit), so the mismatch is not called an erratum of the paper.")
            if c.mismatch and asserting and c.mismatch != verdict:
                raise SpecError(f"the spec asserts {c.mismatch}, but the value rests on {basis} "
                                f"({', '.join(val.depends_on) or 'stated numbers only'}), which makes it {verdict}",
                                where=_where(resolved.path, resolved.lines, ("claims", i, "mismatch")),
                                key=f"claims.{i}.mismatch")
        if c.trend and verdict in ("reproduced", "discrepancy"):
            verdict, spread_note = trend_spread(resolved, c, verdict, committed)
            if spread_note:
                notes.insert(0, spread_note)
        rows.append({
            "claim_id": c.id,
            "paper_value": _fmt_paper(c.paper_value),
            "computed_value": (("true" if round(computed) else "false") if math.isfinite(computed) else "nan")
            if isinstance(c.paper_value, bool) else float(computed),  # written to 10 digits: the baseline guards it (report --strict)
            "unit": c.unit,
            "tolerance": tol_text,
            "verdict": verdict,
            "basis": basis,
            "note": " ".join(notes),
            "claim": c.claim.strip(),
            "where": c.where,
            "depends_on": ";".join(val.depends_on),
            "resolution": _resolution(val, c.unit),
            "evidence": evidence(result, val),
            "fitted_to": ";".join(fitted),
        })
    return pd.DataFrame(rows, columns=CLAIM_COLUMNS)
