"""The claims guard: experiments/claims-baseline.csv holds every shipped claim's verdict and computed value
with the tolerance it may move by; :func:`compare` lists what moved (``report --strict``)."""
from __future__ import annotations

import pandas as pd

BASELINE_NAME = "claims-baseline.csv"
BASELINE_COLUMNS = ["experiment", "claim_id", "verdict", "basis", "computed_value", "unit", "value_tolerance",
                    "evidence"]
EVIDENCE_FLOOR = 1e-12  # SI: values of rounding size (a roll of 1e-16 rad by symmetry) are not compared
#: The platform floor: how far a value may move between machines and library builds with no change in
#: the physics.  OpenBLAS picks its kernels by CPU and a least-squares fit stops at its own tolerance
#: (scipy's ftol 1e-8), so the same fit gives values 1.5e-9 apart on two x86-64 machines (measured:
#: OPENBLAS_CORETYPE=Haswell against SkylakeX).  1e-7 sits two decades above that and four below a
#: 0.1 % change of a physical constant, which must still fail (tests/engine/test_guard.py).
PLATFORM_REL = 1e-7


def tolerance_text(value, resolution) -> str:
    """The tolerance of one guarded number: its numerical resolution (``abs R``) where that exceeds the
    platform floor, else the floor (``rel 1e-07``)."""
    try:
        res = float(resolution) if str(resolution).strip() else 0.0
    except ValueError:
        res = 0.0
    try:
        scale = abs(float(value))
    except ValueError:
        scale = 0.0
    if res > 0 and res == res and not res > PLATFORM_REL * scale:
        res = 0.0
    return f"abs {res:.3g}" if res > 0 and res == res else f"rel {PLATFORM_REL:g}"


def value_tolerance(row) -> str:
    """How far ``computed_value`` may move: :func:`tolerance_text` of its value and numerical
    resolution; ``exact`` for yes/no values."""
    v = str(row.get("computed_value", ""))
    if v in ("true", "false"):
        return "exact"
    return tolerance_text(v, row.get("resolution", "") or "")


def value_moved(old: str, new: str, tol: str) -> bool:
    """Whether ``new`` differs from the baseline's ``old`` beyond ``tol`` (see :func:`value_tolerance`)."""
    if old == new:
        return False

    def number(text: str) -> float:  # a CSV writes NaN as an empty field, a format as "nan": both are NaN
        return float("nan") if text.strip() == "" else float(text)

    try:
        a, b = number(old), number(new)
    except ValueError:
        return True
    if a != a and b != b:
        return False
    kind, _, amount = tol.partition(" ")
    if kind == "abs":
        return not abs(a - b) <= 2 * float(amount)  # each run is within its resolution of the truth
    if kind == "rel":
        return not abs(a - b) <= float(amount) * max(abs(a), abs(b))
    return True


def compare(base: pd.DataFrame, claims: pd.DataFrame) -> list[str]:
    """Every claim whose verdict or basis changed or whose value moved beyond its tolerance: claim, old, new."""
    diffs = []
    for name, was, now in _paired(base, claims, "claim_id"):
        if now is None:
            diffs.append(f"{name}: in the baseline ({was['verdict']}) but not computed")
        elif was is None:
            diffs.append(f"{name}: new claim ({now['verdict']}), not in the baseline")
        else:
            if was["verdict"] != now["verdict"]:
                diffs.append(f"{name}: verdict {now['verdict']}, baseline {was['verdict']}")
            if "basis" in was and "basis" in now and was["basis"] != now["basis"]:  # it decides erratum or not
                diffs.append(f"{name}: basis {now['basis']}, baseline {was['basis']}")
            old, new = str(was.get("computed_value", "")), str(now.get("computed_value", ""))
            if "computed_value" in was and value_moved(old, new, str(was.get("value_tolerance", "exact"))):
                diffs.append(f"{name}: value {new}, baseline {old} {was.get('unit', '')} "
                             f"(tolerance {was.get('value_tolerance')})".replace("  ", " "))
            if "evidence" in was:
                diffs += compare_evidence(name, was["evidence"], now.get("evidence", ""))
    return diffs


def _paired(base: pd.DataFrame, now: pd.DataFrame, key: str):
    """``(experiment/key, baseline row or None, current row or None)`` for every row of either, in order."""
    b = {(r["experiment"], r[key]): r for r in base.to_dict("records")}
    c = {(r["experiment"], r[key]): r for r in now.to_dict("records")}
    for k in sorted(set(b) | set(c)):
        yield f"{k[0]}/{k[1]}", b.get(k), c.get(k)


def _evidence(text: str) -> dict[str, tuple[str, str]]:
    out = {}
    for part in filter(None, (text if isinstance(text, str) else "").split(";")):
        name, _, rest = part.partition("=")
        value, _, res = rest.partition("±")
        out[name] = (value, tolerance_text(value, res))
    return out


def compare_evidence(name: str, old: str, new: str) -> list[str]:
    """The values behind a derived verdict that moved beyond their tolerance (:func:`tolerance_text`)."""
    diffs = []
    a, b = _evidence(old), _evidence(new)
    for k in sorted(set(a) | set(b)):
        if k not in a or k not in b:
            diffs.append(f"{name}: evidence {k} {'new' if k not in a else 'gone'}")
            continue
        try:
            tiny = max(abs(float(a[k][0])), abs(float(b[k][0]))) < EVIDENCE_FLOOR
        except ValueError:
            tiny = False
        if not tiny and value_moved(a[k][0], b[k][0], a[k][1]):
            diffs.append(f"{name}: evidence {k} = {b[k][0]}, baseline {a[k][0]} (SI; tolerance {a[k][1]})")
    return diffs




# --------------------------------------------------------------------- every computed value, not only the claims'

VALUES_BASELINE_NAME = "values-baseline.csv"
VALUES_COLUMNS = ["experiment", "name", "value", "unit", "tolerance"]


def values_rows(values: pd.DataFrame) -> pd.DataFrame:
    """The values guard's rows from ``experiment, name, value, unit, resolution`` (values.csv of each run with
    the resolutions of its manifest): each value with its :func:`tolerance_text`."""
    rows = values.copy()
    rows["tolerance"] = [tolerance_text(v, r) for v, r in zip(rows["value"], rows["resolution"])]
    return rows[VALUES_COLUMNS]


def compare_values(base: pd.DataFrame, now: pd.DataFrame) -> list[str]:
    """Every computed value (a fit's parameters and standard errors, an R², what a note prints) that moved
    beyond its tolerance, appeared or went, against the values baseline."""
    diffs = []
    for name, was, now_ in _paired(base, now, "name"):
        if now_ is None:
            diffs.append(f"{name}: value in the baseline but not computed")
        elif was is None:
            diffs.append(f"{name}: new value {now_['value']} {now_['unit']}, not in the baseline")
        elif value_moved(str(was["value"]), str(now_["value"]), str(was["tolerance"])):
            diffs.append(f"{name}: value {now_['value']}, baseline {was['value']} {was['unit']} "
                         f"(tolerance {was['tolerance']})")
    return diffs
