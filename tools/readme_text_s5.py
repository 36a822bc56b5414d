"""Fill the README's Text S5 identification block from the committed identified set.

    python tools/readme_text_s5.py           # rewrite the block in README.md
    python tools/readme_text_s5.py --check   # exit 1 if README.md's block is stale

Every number in the block is computed here from experiments/data/swim_identified_samples.csv,
swim_identified.csv and swim_identified.json (written by `beerepro identify swim`) and from the
observation targets of experiments/swim-identify.yaml; nothing is typed in. tests/test_readme.py
holds the README to this rendering.
"""
from __future__ import annotations

import itertools
import json
import sys
from dataclasses import fields
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[1]
BEGIN = "<!-- BEGIN text-s5-identification: filled by tools/readme_text_s5.py from experiments/data/swim_identified*; do not edit -->"
END = "<!-- END text-s5-identification -->"
MODELS = (("paper", "paper's model (no wing added mass)"), ("added-mass", "shipped model (strip-theory wing added mass)"))


def _settings():
    import beerepro
    from beerepro.physics.identify.observations import ObservationSettings

    r = beerepro.show("swim-identify")
    return ObservationSettings(**{f.name: r.params[f.name] for f in fields(ObservationSettings) if f.name in r.params})


def _target_text(o) -> str:
    from beerepro.engine.spec.units import from_si

    t = from_si(o.target, o.unit) if o.unit != "1" else o.target
    unit = "" if o.unit == "1" else f" {o.unit}"
    if o.sense == "near":
        tol = from_si(o.tolerance, o.unit) if o.unit != "1" else o.tolerance
        return f"{t:g} ± {tol:g}{unit}"
    return f"{'<' if o.sense == 'below' else '≥'} {t:g}{unit}"


def _column(samples: pd.DataFrame, quantity: str) -> str:
    (col,) = [c for c in samples.columns if c == quantity or c.startswith(quantity + "_")]
    return col


def render(data_dir: Path = REPO / "experiments" / "data") -> str:
    from beerepro.engine.spec.units import from_si
    from beerepro.physics.identify import search
    from beerepro.physics.identify.observations import observations

    samples = pd.read_csv(data_dir / "swim_identified_samples.csv")
    meta = json.loads((data_dir / "swim_identified.json").read_text(encoding="utf-8"))
    obs = observations(_settings())
    res_cols = [f"residual_{o.id}" for o in obs]
    lines = [BEGIN, ""]
    best_sets = pd.read_csv(data_dir / "swim_identified.csv")
    n_unknowns = int(((best_sets["model"] == MODELS[1][0]) & (best_sets["parameter"] != "wing_added_mass")).sum())
    lines.append(f"`beerepro identify swim` searched {n_unknowns} unstated constants "
                 f"within their spec ranges: a Latin hypercube of {meta['samples']} samples per model "
                 f"(seed {meta['seed']}), then up to {meta['refine_starts']} least-squares refinements of "
                 f"{meta['refine_evaluations']} runs each, {meta['duration_s']:g} s from rest per swimming run.")
    staged = "reference" in set(samples["stage"])
    if staged:
        lines.append(f"Screening and refinement ran at rtol {meta['screen_rtol']:g} (the paper's model on "
                     f"{meta['screen_paper_solver']}, the shipped one on {meta['solver']}); the "
                     f"{meta['confirm_samples']} best screened sets and {meta['accuracy_samples']} random ones "
                     f"per model were run again at the reference settings ({meta['paper_solver']} at rtol "
                     f"{meta['paper_rtol']:g} for the paper's model, {meta['solver']} at {meta['rtol']:g} for the "
                     "shipped one), and the identified set is the best of those.")
    lines.append("")
    head = ["observation (paper)", "target"]
    per_model = {}
    near = obs[0]
    for key, _ in MODELS:
        d = samples[samples["model"] == key]
        ref = d[d["stage"] == "reference"] if staged else d
        d = d[d["stage"] != "reference"] if staged else d
        ok = d[d["status"] == "ok"] if "status" in d else d
        met = (ok[res_cols].to_numpy() == 0.0)
        rok = ref[ref["status"] == "ok"] if "status" in ref else ref
        # the identified set, picked over the same rows and by the same rule as the analysis
        best = ref.iloc[search.best_index(ref[res_cols].to_numpy(float), ref[_column(samples, near.quantity)]
                                          .to_numpy(float), near.target * from_si(1.0, near.unit))] if len(ref) else None
        per_model[key] = (d, ok, met, best, rok)
        head += [f"met by ({key})", f"best set ({key})"]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "---|" * len(head))
    for j, o in enumerate(obs):
        row = [f"{o.id} ({o.where.replace('(', '').replace(')', '')})", _target_text(o)]
        for key, _ in MODELS:
            d, ok, met, best, _ = per_model[key]
            row.append(f"{int(met[:, j].sum())} of {len(ok)}")
            if best is None:
                row.append("—")
            else:
                v = float(best[_column(samples, o.quantity)])
                row.append(f"{v:.3g}{'' if o.unit == '1' else ' ' + o.unit}" + (" ✓" if best[res_cols[j]] == 0 else " ✗"))
        lines.append("| " + " | ".join(row) + " |")
    lines.append("")
    for key, label in MODELS:
        d, ok, met, best, rok = per_model[key]
        feasible = int(met.all(axis=1).sum())
        failed = len(d) - len(ok)
        never = [o.id for j, o in enumerate(obs) if not met[:, j].any()]
        pairs = [(obs[a].id, obs[b].id) for a, b in itertools.combinations(range(len(obs)), 2)
                 if met[:, a].any() and met[:, b].any() and not (met[:, a] & met[:, b]).any()]
        s = (f"- **{label}**: {feasible} of {len(ok)} {'screened ' if staged else ''}runs meet every observation"
             + (f" ({failed} run{'s' if failed > 1 else ''} failed and count{'' if failed > 1 else 's'} as "
               f"{'misses' if failed > 1 else 'a miss'})" if failed else "") + ".")
        if staged:
            s += (f" Of the {len(rok)} sets rerun at the reference settings, "
                  f"{int((rok[res_cols].to_numpy() == 0).all(axis=1).sum())} meet every observation.")
        if never:
            s += f" No run meets {', '.join(never)}."
        if pairs:
            s += " Met separately but never together: " + "; ".join(f"{a} and {b}" for a, b in pairs) + "."
        if best is not None:
            missed = [o.id for j, o in enumerate(obs) if best[res_cols[j]] != 0]
            s += (" The best set meets all of them." if not missed else
                  f" The best set (least summed squared residual) misses {', '.join(missed)}.")
        lines.append(s)
    if staged:
        from beerepro.analyses.text_s5_identify import accuracy

        acc = accuracy(samples, obs)
        lines += ["", "Screening error (reference rerun against its screened run, largest over the pairs, in units "
                  "of each observation's tolerance; flips: pairs whose met/unmet differs):", ""]
        lines.append("| observation | " + " | ".join(f"error ({k}) | flips ({k})" for k, _ in MODELS) + " |")
        lines.append("|---|" + "---|---|" * len(MODELS))
        for o in obs:
            row = [o.id]
            for k, _ in MODELS:
                r = acc[(acc["model"] == k) & (acc["observation"] == o.id)].iloc[0]
                row += [f"{r.max_error_over_scale:.2g}", f"{int(r.verdict_flips)} of {int(r.pairs)}"]
            lines.append("| " + " | ".join(row) + " |")
        air = obs[-1]
        worst = acc[acc["observation"] == air.id]["max_error_over_scale"].max()
        if meta.get("flight_rtol") is not None and worst > 0.1:
            lines += ["", f"The run in air ({air.id}) is made with the same solver and tolerance at both stages, "
                      "so its error is how far the result moves when the parameters change by round-off "
                      "(the reference rerun reads them back from the table): where that is large, the flight "
                      "run is sensitive to its inputs at that set, and the ratio is a spread rather than a number "
                      "(docs/dynamics.md)."]
    lines += ["", "The identified sets are in `experiments/data/swim_identified.csv` (pass a row back with "
              "`beerepro run swim --set NAME=VALUE ...`); `results/swim-identify/` holds the samples, the "
              "sensitivity of each observation to each constant and the figures, and `swim-sweep-identified` "
              "runs the frequency sweep of Fig. S12 F under the shipped model's set.", "", END]
    return "\n".join(lines)


def splice(readme: str, block: str) -> str:
    if BEGIN not in readme or END not in readme:
        raise SystemExit(f"README.md has no block between {BEGIN!r} and {END!r}")
    a, b = readme.index(BEGIN), readme.index(END) + len(END)
    return readme[:a] + block + readme[b:]


def main(argv: list[str]) -> int:
    path = REPO / "README.md"
    text = path.read_text(encoding="utf-8")
    new = splice(text, render())
    if "--check" in argv:
        if new != text:
            print("README.md's Text S5 block is stale: run python tools/readme_text_s5.py", file=sys.stderr)
            return 1
        return 0
    path.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
