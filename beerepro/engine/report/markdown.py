"""results/REPORT.md: every shipped experiment's claims, counted by verdict and basis."""
from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import pandas as pd

from beerepro.engine.claims.baseline import (
    BASELINE_COLUMNS,
    BASELINE_NAME,
    VALUES_BASELINE_NAME,
    compare,
    compare_values,
    value_tolerance,
    values_rows,
)
from beerepro.engine.claims import conclusions as concl
from beerepro.engine.claims.claims import basis_legend
from beerepro.engine.report import html as html_report
from beerepro.engine.report.collect import collect, collect_values
from beerepro.engine.report.html import CONCLUSIONS_INTRO, claims_rows, conclusions_rows, counts_table, ledger_rows
from beerepro.engine.run.runner import default_results_root
from beerepro.engine.spec import spec as spec_mod
from beerepro.engine.store.manifest import read_manifest
from beerepro.engine.store.writer import check_writable, write_csv, writing
from beerepro.errors import SpecError


@dataclass
class ReportOutcome:
    path: Path
    claims: pd.DataFrame
    missing: list[str]
    differences: list[str] = field(default_factory=list)
    baseline_updated: bool = False
    skipped: list[str] = field(default_factory=list)  # result folders that are not shipped default runs
    conclusions: pd.DataFrame | None = None  # the ledger's conclusions, decided (concl.COLUMNS)

    @property
    def counts(self) -> pd.DataFrame:
        return counts_table(self.claims)


def _md_table(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for row in df.itertuples(index=False):
        lines.append("| " + " | ".join(str(x).replace("|", "\\|").replace("\n", " ") for x in row) + " |")
    return "\n".join(lines)


def build(results_root: Path | None = None, *, strict: bool = False, update_baseline: bool = False) -> ReportOutcome:
    if strict and update_baseline:
        raise SpecError("cannot be combined with updating the baseline (a new baseline would always match); "
                        "compare first, then update", param="strict", origin="option")
    root = results_root or default_results_root()
    claims, missing, specs, skipped = collect(root)
    baseline_path = spec_mod.experiments_dir() / BASELINE_NAME
    values_path = spec_mod.experiments_dir() / VALUES_BASELINE_NAME
    accepted = list(dict.fromkeys(claims["experiment"])) if len(claims) else []
    ledger_path = spec_mod.experiments_dir() / concl.LEDGER
    conclusions_path = spec_mod.experiments_dir() / concl.BASELINE_NAME
    decided = (concl.decide(concl.load(ledger_path), claims, collect_values(root, accepted))
               if ledger_path.is_file() else pd.DataFrame(columns=concl.COLUMNS))
    diffs: list[str] = []
    if update_baseline:
        if missing:
            raise SpecError(f"cannot update the baseline: no results for {', '.join(missing)}", where=str(root),
                            hint="run-all")
        rows = claims.copy()
        rows["value_tolerance"] = [value_tolerance(r) for r in rows.to_dict("records")]
        write_csv(rows[BASELINE_COLUMNS], baseline_path)
        write_csv(values_rows(collect_values(root, accepted)), values_path)
        if ledger_path.is_file():
            write_csv(decided[concl.BASELINE_COLUMNS], conclusions_path)
    elif strict:
        for path in (baseline_path, values_path):
            if not path.is_file():
                raise SpecError("no committed baseline", where=str(path), hint="update-baseline")
        diffs = compare(pd.read_csv(baseline_path, keep_default_na=False, dtype=str), claims)
        base_values = pd.read_csv(values_path, keep_default_na=False, dtype=str)
        diffs += compare_values(base_values, values_rows(collect_values(root, accepted)))
        if ledger_path.is_file():
            if not conclusions_path.is_file():
                raise SpecError("no committed baseline of the conclusions", where=str(conclusions_path),
                                hint="update-baseline")
            diffs += concl.compare(pd.read_csv(conclusions_path, keep_default_na=False, dtype=str), decided)
    text = render(root, claims, missing, specs, skipped, decided)
    out = root / "REPORT.md"
    check_writable(root)

    with writing(root):
        root.mkdir(parents=True, exist_ok=True)
        tmp = out.with_suffix(".md.tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(out)
        write_csv(decided, root / "conclusions.csv")
        html_report.write(root, claims, specs, decided, "Chen et al. 2017, Science Robotics 2, eaao5619, supplementary "
                          "materials: each numeric claim recomputed and compared with the paper's value. Basis (recorded by "
                          "the engine): " + basis_legend().replace("`", "") + ". Robustness: share of the fragility "
                          "samples that agree with the verdict (— when not sampled).")
    return ReportOutcome(out, claims, missing, diffs, update_baseline, skipped, decided)


def render(root: Path, claims: pd.DataFrame, missing: list[str], specs, skipped=(), decided=None) -> str:
    now = datetime.now(timezone.utc).isoformat(timespec="seconds")
    L = ["# beerepro claims report", "",
         "Chen et al. 2017, *A biologically inspired, flapping-wing, hybrid aerial-aquatic microrobot*, "
         "Science Robotics 2, eaao5619 — supplementary materials.", "",
         f"Generated {now} from `{root}`. Each numeric claim of the supplement that an experiment can check is "
         "recomputed and compared with the paper's value.", "",
         "Verdicts: **reproduced** (agrees within tolerance), **discrepancy** (does not), **erratum** (the paper's "
         "own numbers disagree with each other), **not-checkable** (needs unpublished data, or a round trip that "
         "holds: the value was fitted to the very observation the claim states, or the paper's value was a "
         "generator's target, so agreement only reads it back; a round trip that fails is a **discrepancy**). "
         "Basis: what the computed value rests on — " + basis_legend() + ".", ""]
    if decided is not None and len(decided):
        L += ["## Conclusions: does a mismatch change what the paper concludes?", "", CONCLUSIONS_INTRO, "",
              _md_table(pd.DataFrame(conclusions_rows(decided))), ""]
    L += ["## Counts", "", _md_table(counts_table(claims).reset_index().rename(columns={"index": "verdict"})), ""]
    if skipped:
        L += [f"Skipped {len(skipped)} result folder(s) that are not shipped default runs (an override, a user's "
              f"spec with a shipped id, or a fit): {', '.join(skipped)}.", ""]
    if missing:
        L += [f"Not yet run (no claims.csv): {', '.join(missing)}. Run every experiment (`make report`) to include them.", ""]
    if len(claims):
        bad = claims[claims["verdict"].isin(["discrepancy", "erratum"])]
        if len(bad):
            L += ["## Findings: where the recomputation and the paper part", ""]
            bears = concl.feeds(decided) if decided is not None else {}
            for r in bad.itertuples():
                u = "" if r.unit in ("1", "") else f" {r.unit}"
                on = bears.get(f"{r.experiment}/{r.claim_id}")
                L.append(f"- **{r.experiment} / {r.claim_id}** ({r.verdict}, basis {r.basis}): {r.claim} "
                         f"Paper {r.paper_value}{u}, computed {r.computed_value}{u}. {r.note}".rstrip()
                         + (f" Bears on: {', '.join(on)}." if on else ""))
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

