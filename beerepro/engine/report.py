"""results/REPORT.md: every shipped experiment's claims, counted by verdict and basis."""
from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import pandas as pd

from . import spec as spec_mod
from .claims import BASIS_ORDER, VERDICTS
from .errors import SpecError
from .runner import default_results_root
from .store import check_writable, lock, read_manifest, recover, write_csv, writing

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
    try:
        a, b = float(old), float(new)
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
    """Every claim whose verdict changed or whose value moved beyond its tolerance: claim, old, new."""
    diffs = []
    b = {(r["experiment"], r["claim_id"]): r for r in base.to_dict("records")}
    c = {(r["experiment"], r["claim_id"]): r for r in claims.to_dict("records")}
    for k in sorted(set(b) | set(c)):
        name = f"{k[0]}/{k[1]}"
        if k not in c:
            diffs.append(f"{name}: in the baseline ({b[k]['verdict']}) but not computed")
        elif k not in b:
            diffs.append(f"{name}: new claim ({c[k]['verdict']}), not in the baseline")
        else:
            if b[k]["verdict"] != c[k]["verdict"]:
                diffs.append(f"{name}: verdict {c[k]['verdict']}, baseline {b[k]['verdict']}")
            old, new = str(b[k].get("computed_value", "")), str(c[k].get("computed_value", ""))
            if "computed_value" in b[k] and value_moved(old, new, str(b[k].get("value_tolerance", "exact"))):
                diffs.append(f"{name}: value {new}, baseline {old} {b[k].get('unit', '')} "
                             f"(tolerance {b[k].get('value_tolerance')})".replace("  ", " "))
            if "evidence" in b[k]:
                diffs += compare_evidence(name, b[k]["evidence"], c[k].get("evidence", ""))
    return diffs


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


@dataclass
class ReportOutcome:
    path: Path
    claims: pd.DataFrame
    missing: list[str]
    differences: list[str] = field(default_factory=list)
    baseline_updated: bool = False
    skipped: list[str] = field(default_factory=list)  # result folders that are not shipped default runs

    @property
    def counts(self) -> pd.DataFrame:
        return counts_table(self.claims)


def counts_table(claims: pd.DataFrame) -> pd.DataFrame:
    t = pd.crosstab(claims["verdict"], claims["basis"]) if len(claims) else pd.DataFrame()
    t = t.reindex(index=list(VERDICTS), columns=list(BASIS_ORDER), fill_value=0)
    t["total"] = t.sum(axis=1)
    return t


def _md_table(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for row in df.itertuples(index=False):
        lines.append("| " + " | ".join(str(x).replace("|", "\\|").replace("\n", " ") for x in row) + " |")
    return "\n".join(lines)


def is_stale(manifest: dict, spec_path: Path) -> bool:
    """Whether a stored run was made from another spec text, package source or input bytes than the
    current ones (its results no longer describe what a run would give now)."""
    from .runner import quick_key
    from .store import files_unchanged

    try:
        now = quick_key(spec_path, None, None, False)
    except OSError:
        return True
    if manifest.get("quick_key") != now:
        return True
    digests = {i["path"]: i["sha256"] for i in (manifest.get("inputs") or {}).values()
               if isinstance(i, dict) and "path" in i and "sha256" in i}
    return not files_unchanged(digests)


def accepted_run(root: Path, spec_id: str, spec_path: Path) -> str:
    """``"ok"`` for a shipped default run that is up to date, else why the report leaves it out
    (``"none"``: not run; ``"other"``: an override, a user's spec or a fit; ``"stale"``)."""
    m = read_manifest(root / spec_id)
    if m is None:
        return "none"
    if not is_default_run(m, spec_id):
        return "other"
    return "stale" if is_stale(m, spec_path) else "ok"


def is_default_run(manifest: dict | None, spec_id: str) -> bool:
    """A shipped default run: the shipped spec, no override, not a fit on a user's data."""
    from .runner import is_shipped_spec

    if not manifest:
        return False
    if manifest.get("user_fit") or manifest.get("overrides"):
        return False
    return manifest.get("id") == spec_id and is_shipped_spec(Path(manifest.get("spec_file", "")), spec_id)


def _with_fragility(df: pd.DataFrame, root: Path, spec_id: str) -> pd.DataFrame:
    """Add what the fragility run (or the committed samples) says of each verdict: ``robustness`` where
    claims.csv lacks it, ``fragility`` (the sentence naming what flips a fragile verdict, else empty) and
    ``sampled`` (how, when and at what sample count)."""
    from .fragility_io import fragility_summary

    summary = fragility_summary(root, spec_id)
    if summary is None:
        return df
    per = summary["claims"]
    if "robustness" not in df.columns:
        df["robustness"] = ""
    df["robustness"] = [r or ("" if per.get(c, {}).get("robustness") is None else f"{per[c]['robustness']:.3g}")
                        for c, r in zip(df["claim_id"], df["robustness"])]
    df["fragility"] = [per[c]["text"] if c in per and per[c]["fragile"] else "" for c in df["claim_id"]]
    df["sampled"] = summary["sampled"]["text"]
    return df


def _recover_leftovers(folder: Path) -> None:
    """Tidy what killed runs left in ``folder`` (``runs/`` or ``user/``): every ``.NAME.tmp-*`` and
    ``.NAME.old-*`` there, whether or not ``NAME`` itself is still there (:func:`store.recover`)."""
    if not folder.is_dir():
        return
    names = set()
    for p in folder.iterdir():
        if p.name.startswith("."):
            for tag in (".tmp-", ".old-"):
                if tag in p.name:
                    names.add(p.name[1:].split(tag, 1)[0])
    for name in sorted(n for n in names if n and n not in (".", "..")):
        with lock(folder / name):
            recover(folder / name)


def collect(results_root: Path) -> tuple[pd.DataFrame, list[str], list, list[str]]:
    """Claims of every shipped default run under ``results_root``; also the ids not yet run and the
    result folders skipped (overridden runs, user specs with a shipped id, fits)."""
    frames, missing, specs, skipped = [], [], [], []
    for path in spec_mod.all_spec_paths():
        spec, _, _ = spec_mod.load(path)
        specs.append(spec)
        if (results_root / spec.id).exists() or any(results_root.glob(f".{spec.id}.*")):
            with lock(results_root / spec.id):
                recover(results_root / spec.id)
        f = results_root / spec.id / "claims.csv"
        if not f.is_file():
            missing.append(spec.id)
            continue
        state = accepted_run(results_root, spec.id, path)
        if state != "ok":
            skipped.append(spec.id + (" (stale: its spec, source or inputs changed since it ran)"
                                      if state == "stale" else ""))
            missing.append(spec.id)
            continue
        df = pd.read_csv(f, keep_default_na=False, dtype=str)
        df.insert(0, "experiment", spec.id)
        frames.append(_with_fragility(df, results_root, spec.id))
    for sub in ("runs", "user"):
        _recover_leftovers(results_root / sub)
        if (results_root / sub).is_dir():
            skipped += [f"{sub}/{d.name}" for d in sorted((results_root / sub).iterdir())
                        if (d / "manifest.json").is_file()]
    claims = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(
        columns=["experiment", "claim_id", "verdict", "basis"])
    return claims, missing, specs, skipped


def build(results_root: Path | None = None, *, strict: bool = False, update_baseline: bool = False) -> ReportOutcome:
    if strict and update_baseline:
        raise SpecError("cannot be combined with --update-baseline (a new baseline would always match); "
                        "compare first, then update", param="strict", origin="option")
    root = results_root or default_results_root()
    claims, missing, specs, skipped = collect(root)
    baseline_path = spec_mod.experiments_dir() / BASELINE_NAME
    diffs: list[str] = []
    if update_baseline:
        if missing:
            raise SpecError(f"cannot update the baseline: no results for {', '.join(missing)} "
                            f"(run `beerepro run --all` first)", where=str(root))
        rows = claims.copy()
        rows["value_tolerance"] = [value_tolerance(r) for r in rows.to_dict("records")]
        write_csv(rows[BASELINE_COLUMNS], baseline_path)
    elif strict:
        if not baseline_path.is_file():
            raise SpecError("no committed baseline (create it with `beerepro report --update-baseline`)",
                            where=str(baseline_path))
        diffs = compare(pd.read_csv(baseline_path, keep_default_na=False, dtype=str), claims)
    text = render(root, claims, missing, specs, skipped)
    out = root / "REPORT.md"
    check_writable(root)
    from . import html_report

    with writing(root):
        root.mkdir(parents=True, exist_ok=True)
        tmp = out.with_suffix(".md.tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(out)
        html_report.write(root, claims, specs, "Chen et al. 2017, Science Robotics 2, eaao5619, supplementary "
                          "materials: each numeric claim recomputed and compared with the paper's value. Basis: paper, "
                          "assumed, calibrated, synthetic, user-data (recorded by the engine). Robustness: share of the "
                          "fragility samples that agree with the verdict (— when not sampled).")
    return ReportOutcome(out, claims, missing, diffs, update_baseline, skipped)


def render(root: Path, claims: pd.DataFrame, missing: list[str], specs, skipped=()) -> str:
    now = datetime.now(timezone.utc).isoformat(timespec="seconds")
    L = ["# beerepro claims report", "",
         "Chen et al. 2017, *A biologically inspired, flapping-wing, hybrid aerial-aquatic microrobot*, "
         "Science Robotics 2, eaao5619 — supplementary materials.", "",
         f"Generated {now} from `{root}`. Each numeric claim of the supplement that an experiment can check is "
         "recomputed and compared with the paper's value.", "",
         "Verdicts: **reproduced** (agrees within tolerance), **discrepancy** (does not), **erratum** (the paper's "
         "own numbers disagree with each other), **not-checkable** (needs unpublished data, or the paper's value "
         "was a target of a generator or a calibration, so agreement would be reading back an input). "
         "Basis: what the computed value rests on — `paper` (only the paper's stated numbers), `synthetic` "
         "(shipped synthetic data), `calibrated`, `user-data`.", ""]
    L += ["## Counts", "", _md_table(counts_table(claims).reset_index().rename(columns={"index": "verdict"})), ""]
    if skipped:
        L += [f"Skipped {len(skipped)} result folder(s) that are not shipped default runs (an override, a user's "
              f"spec with a shipped id, or a fit): {', '.join(skipped)}.", ""]
    if missing:
        L += [f"Not yet run (no claims.csv): {', '.join(missing)}. Run `beerepro run --all`.", ""]
    if len(claims):
        bad = claims[claims["verdict"].isin(["discrepancy", "erratum"])]
        if len(bad):
            L += ["## Findings: where the recomputation and the paper part", ""]
            for r in bad.itertuples():
                u = "" if r.unit in ("1", "") else f" {r.unit}"
                L.append(f"- **{r.experiment} / {r.claim_id}** ({r.verdict}, basis {r.basis}): {r.claim} "
                         f"Paper {r.paper_value}{u}, computed {r.computed_value}{u}. {r.note}".rstrip())
            L.append("")
    if len(claims) and "fragility" in claims.columns:
        frag = claims[claims["fragility"].fillna("") != ""]
        if len(frag):
            L += ["## Fragile verdicts: they flip inside the assumptions' plausible ranges", ""]
            L += [f"- **{r.experiment} / {r.claim_id}** ({r.verdict}, robustness {r.robustness}): {r.fragility}"
                  for r in frag.itertuples()]
            L.append("")
    by_id = {s.id: s for s in specs}
    for exp, df in claims.groupby("experiment", sort=False):
        s = by_id[exp]
        m = read_manifest(root / exp) or {}
        L += [f"## {exp} — {s.title}", "", f"Source: {s.source.text()}. Analysis `{s.analysis}`. "
              f"Run {m.get('started_utc', '?')}, commit {str((m.get('git') or {}).get('commit'))[:10]}"
              f"{' (dirty)' if (m.get('git') or {}).get('dirty') else ''}.", ""]
        from .html_report import claims_rows, ledger_rows

        L += [_md_table(pd.DataFrame(claims_rows(df))), ""]
        if "sampled" in df.columns and isinstance(df["sampled"].iloc[0], str) and df["sampled"].iloc[0]:
            L += [f"Fragility over the assumptions' ranges: {df['sampled'].iloc[0]}.", ""]
        if s.assumptions:
            L += ["Assumptions of this experiment:", "", _md_table(pd.DataFrame(ledger_rows(s, df))), ""]
        syn = [n for n, i in s.inputs.items() if i.synthetic]
        if syn:
            L += ["Synthetic inputs: " + "; ".join(
                f"`{s.inputs[n].path}` (generator: `{s.inputs[n].generator}`)" for n in syn) + ".", ""]
    syn_claims = claims[claims["basis"] == "synthetic"] if len(claims) else claims
    if len(syn_claims):
        L += ["## Claims that rest on synthetic data", "",
              "The paper's raw data are not public; these claims were computed from shipped synthetic files "
              "(each says so in its header and names its seeded generator).", "",
              _md_table(syn_claims[["experiment", "claim_id", "verdict"]]), ""]
    err = claims[claims["verdict"] == "erratum"] if len(claims) else claims
    if len(err):
        L += ["## Inconsistencies found in the paper", "",
              _md_table(err[["experiment", "claim_id", "note"]]), ""]
    return "\n".join(L) + "\n"

