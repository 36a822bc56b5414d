"""Fill the README's Text S5 identification block from the committed identified set.

    python tools/readme_text_s5.py           # rewrite the block in README.md
    python tools/readme_text_s5.py --check   # exit 1 if README.md's block is stale

Every number in the block is computed here from experiments/data/swim_identified* (written by
`beerepro identify swim`), from the values the check run of swim-identify computed (its rows of
experiments/values-baseline.csv) and from experiments/swim-identify.yaml; nothing is typed in. tests/test_readme.py
holds the README to this rendering.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[1]
BEGIN = "<!-- BEGIN text-s5-identification: filled by tools/readme_text_s5.py from experiments/data/swim_identified*; do not edit -->"
END = "<!-- END text-s5-identification -->"
MODELS = (("paper", "paper's model (no wing added mass)"), ("added-mass", "shipped model (strip-theory wing added mass)"))


def _settings():
    import beerepro

    return beerepro.show("swim-identify").params


def _f(x, fmt=".3g") -> str:
    return "—" if x is None or not np.isfinite(x) else format(float(x), fmt)


def render(data_dir: Path = REPO / "experiments" / "data", values: Path = REPO / "experiments" / "values-baseline.csv"
           ) -> str:
    from beerepro.analyses.text_s5_identify import conclusion, starts_table
    from beerepro.physics.identify.constrained import converged_stop
    from beerepro.engine.spec.units import from_si

    samples = pd.read_csv(data_dir / "swim_identified_samples.csv")
    starts = starts_table(samples, pd.read_csv(data_dir / "swim_identified_starts.csv"))
    front = pd.read_csv(data_dir / "swim_identified_front.csv")
    pilot = pd.read_csv(data_dir / "swim_identified_pilot.csv")
    best_sets = pd.read_csv(data_dir / "swim_identified.csv")
    meta = json.loads((data_dir / "swim_identified.json").read_text(encoding="utf-8"))
    v = pd.read_csv(values)
    v = v[v["experiment"] == "swim-identify"].set_index("name")["value"]
    p = _settings()
    cms, deg = from_si(1.0, "cm/s"), from_si(1.0, "deg")
    lines = [BEGIN, ""]
    n_unknowns = int(((best_sets["model"] == MODELS[1][0]) & (best_sets["parameter"] != "wing_added_mass")).sum())
    corner = pilot[pilot["model"] == "paper"]
    corner = ", ".join(corner.loc[corner["corner_start"].astype(bool), "parameter"].str.replace("_", " "))
    lines.append(
        f"`beerepro identify swim` searched {n_unknowns} unstated constants within their spec ranges as a "
        f"constrained optimisation: at every point the drive (actuator amplitude) is solved for a 9 Hz ascent "
        f"speed of {p['drive_target_speed'] * cms:g} cm/s, the 9 Hz pitch amplitude over its bound is the "
        f"objective, and the other observations are constraints. CMA-ES ran from {meta['starts']} starts per "
        f"model (seed {meta['seed']}), at most {meta['start_evaluations']} points each in generations of "
        f"{meta['popsize']}; the first starts sit on the corners and faces of the unknowns a pilot of "
        f"{meta['pilot_samples']} runs found the 9 Hz pitch most sensitive to (paper's model: {corner}). "
        f"Screening ran at rtol {meta['screen_rtol']:g} (the paper's model on {meta['screen_paper_solver']}); "
        f"the best point of the {meta['confirm_samples']} best starts per model was run again at the reference "
        f"settings ({meta['paper_solver']} at rtol {meta['paper_rtol']:g} for the paper's model, {meta['solver']} "
        f"at {meta['rtol']:g} for the shipped one), and the identified set is the best of those.")
    lines.append("")
    lines.append("| | " + " | ".join(label.split(" (")[0] for _, label in MODELS) + " |")
    lines.append("|---|" + "---|" * len(MODELS))
    rows = []
    per = {}
    for key, _ in MODELS:
        d = samples[samples["model"] == key]
        srch, ref = d[d["stage"] == "search"], d[d["stage"] == "reference"]
        st = starts[starts["model"] == key]
        k = key.replace("-", "_")
        per[key] = dict(points=len(srch), starts=len(st), converged=int(st["stop"].map(converged_stop).sum()),
                        budget=int((st["stop"] == "budget").sum()), stopped_feasible=int((st["stop"] == "feasible").sum()),
                        feasible_points=int(srch["feasible"].astype(bool).sum()),
                        ref=len(ref), ref_feasible=int(ref["feasible"].astype(bool).sum()),
                        ref_prev=int(ref["feasible_with_previous_design"].astype(bool).sum()),
                        min_pitch=float(ref["pitch_amplitude_9hz_deg"].min()) if len(ref) else float("nan"),
                        k=k)
        per[key]["decided"] = v.get(f"feasible_{k}", float("nan"))  # the check run's conclusion, the bound's included
    def row(name, fn):
        lines.append(f"| {name} | " + " | ".join(fn(key) for key, _ in MODELS) + " |")
    row("search points (starts)", lambda m: f"{per[m]['points']} ({per[m]['starts']})")
    row("starts that stopped on a feasible point / on CMA-ES's own criteria / on their budget",
        lambda m: f"{per[m]['stopped_feasible']} / {per[m]['converged']} / {per[m]['budget']}")
    row("screened points meeting every observation of the new design", lambda m: str(per[m]['feasible_points']))
    row("of the sets rerun at the reference settings, meeting them (and Movie S5's 5 Hz plunge too)",
        lambda m: f"{per[m]['ref_feasible']} of {per[m]['ref']} ({per[m]['ref_prev']})")
    row("smallest 9 Hz pitch amplitude of those reruns", lambda m: _f(per[m]['min_pitch']) + "°")
    for speed in sorted(front["target_ascent_speed_cm_s"].unique()):
        row(f"front: smallest 9 Hz pitch amplitude at {speed:g} cm/s",
            lambda m, speed=speed: _f(front[(front["model"] == m) & (front["target_ascent_speed_cm_s"] == speed)]
                                      ["pitch_amplitude_deg"].min()) + "°")
    row("identified set: drive, in units of the quoted actuator's torque",
        lambda m: _f(v.get(f"drive_over_rated_{per[m]['k']}"), ".2g") + "×")
    row("identified set: lift/weight in air, median (5-95 %) over tiny drive changes",
        lambda m: f"{_f(v.get('lift_median_' + per[m]['k']))} ({_f(v.get('lift_p05_' + per[m]['k']))}–"
                  f"{_f(v.get('lift_p95_' + per[m]['k']))})")
    for o in ("fig-s2a-ascent-2cm-s", "fig-s2b-pitch-under-5deg", "movie-s5-low-frequency-plunges",
              "movie-s6-high-frequency-upright", "movie-s6-high-frequency-ascends", "movie-s1-lift-carries-weight"):
        name = "best_meets_" + o.replace("-", "_")
        row(f"identified set meets {o}", lambda m, name=name: {1.0: "yes", 0.0: "no"}.get(v.get(f"{name}_{per[m]['k']}"), "—"))
    lines.append("")
    for key, label in MODELS:
        q = per[key]
        if q["decided"] == 1.0:
            s_ = (f"- **{label}**: feasible. {q['ref_feasible']} of the {q['ref']} sets rerun at the reference settings "
                  f"meet every observation of the new design, {q['ref_prev']} of them Movie S5's 5 Hz plunge too.")
        elif q["decided"] == 0.0 and q["converged"] < q["starts"]:
            s_ = (f"- **{label}**: no feasible set, on the converged evidence of the bound below: no set in the box "
                  f"meets Fig. S2 at 9 Hz, so none meets every observation ({q['budget']} of this search's "
                  f"{q['starts']} starts stopped on their budget; the bound's every start converged).")
        elif q["decided"] == 0.0:
            s_ = (f"- **{label}**: no feasible set, on converged evidence: every start converged above the bound "
                  f"by more than the screening error.")
        else:
            s_ = (f"- **{label}**: undecided. No set rerun at the reference settings meets every observation, but "
                  f"{q['budget']} of the {q['starts']} starts stopped on their budget, so this shows nothing about "
                  f"whether one exists.")
        lines.append(s_)
    lines += _bound(data_dir, values)
    lines += _held_out(data_dir, values)
    lines += ["", "The identified sets are in `experiments/data/swim_identified.csv`, the drive included (pass a row "
              "back with `beerepro run swim --set NAME=VALUE ...`); `results/swim-identify/` holds every point, the "
              "starts, the feasible sets and their extent per unknown, the front and the figures, and "
              "`swim-sweep-identified` runs the frequency sweep of Fig. S12 F under a model's set.", "", END]
    return "\n".join(lines)


READINGS = (("fig-s2", "Fig. S2 at 9 Hz alone"), ("movies", "Movies S1, S5 and S6 alone"),
            ("body-added-mass", "every observation; the body's rotational added inertia added (a model variant)"),
            ("actuator-cap", "every observation; the drive at most the quoted actuator's torque"))


def _held_out(data_dir: Path, values: Path) -> list[str]:
    """The other readings of the search (issue 23, items 4 and 6): each fitted to a subset, or of a model
    variant, its best set judged on every observation, from experiments/data/swim_identified_<reading>* and
    the check runs' rows of values-baseline.csv and claims-baseline.csv; a reading not committed is left out."""
    have = [r for r in READINGS if (data_dir / f"swim_identified_{r[0]}.json").is_file()]
    if not have:
        return []
    claims = pd.read_csv(values.with_name("claims-baseline.csv"))
    out = ["", "**Other readings.** The same search fitted to a subset of the observations, its best set then run "
           "at the others (`swim-identify-fig-s2`, `swim-identify-movies`), the same search of a model variant "
           "(`swim-identify-body-added-mass`) and with the drive capped (`swim-identify-actuator-cap`); `beerepro identify swim --reading NAME` runs one. An observation "
           "the search fits is a round trip (met, or a discrepancy); one it leaves out is a prediction with an "
           "ordinary verdict:", ""]
    out.append("| fitted to | model | points (starts) | sets meeting the fit, confirmed | smallest 9 Hz pitch of the "
               "reruns | predictions (held-out observation: verdict) |")
    out.append("|---|---|---|---|---|---|")
    for reading, label in have:
        meta = json.loads((data_dir / f"swim_identified_{reading}.json").read_text(encoding="utf-8"))
        samples = pd.read_csv(data_dir / f"swim_identified_{reading}_samples.csv")
        cc = claims[claims["experiment"] == f"swim-identify-{reading}"].set_index("claim_id")["verdict"]
        for key, mlabel in MODELS:
            d = samples[samples["model"] == key]
            if d.empty:
                continue
            srch, ref = d[d["stage"] == "search"], d[d["stage"] == "reference"]
            pred = [(c.split("-predicts-", 1)[1].rsplit(f"-{key}", 1)[0], v) for c, v in cc.items()
                    if "-predicts-" in c and c.endswith(f"-{key}")]
            out.append(f"| {label} ({meta['starts']} starts, seed {meta['seed']}) | {mlabel.split(' (')[0]} | "
                       f"{len(srch)} ({srch['start'].nunique()}) | {int(ref['feasible'].astype(bool).sum())} of "
                       f"{len(ref)} | {_f(ref['pitch_amplitude_9hz_deg'].min())}° | "
                       + ("; ".join(f"{o}: {v}" for o, v in pred) or "—") + " |")
    return out


def _bound(data_dir: Path, values: Path) -> list[str]:
    """The bound (swim-identify-pitch-bound, issue 23 item 3), from its committed files and its check run's
    values; nothing when it is not committed."""
    stem = data_dir / "swim_identified_pitch-bound"
    if not stem.with_suffix(".json").is_file():
        return []
    from beerepro.analyses.text_s5_identify import starts_table
    from beerepro.physics.identify.constrained import converged_stop

    meta = json.loads(stem.with_suffix(".json").read_text(encoding="utf-8"))
    samples = pd.read_csv(f"{stem}_samples.csv")
    st = starts_table(samples, pd.read_csv(f"{stem}_starts.csv"), "pitch-bound")
    front = pd.read_csv(f"{stem}_front.csv")
    v = pd.read_csv(values)
    v = v[v["experiment"] == "swim-identify-pitch-bound"].set_index("name")["value"]
    out = ["", f"**The bound** (`swim-identify-pitch-bound`): Fig. S2 at 9 Hz alone, the 9 Hz pitch amplitude minimised "
           f"with the drive solved for {meta['drive_target_speed'] * 100:g} cm/s, below the band's lower edge, every "
           f"start run to convergence (a plateau of {meta['plateau_generations']} generations within "
           f"{meta['plateau_tolerance']:g} of the bound, or cma's own criteria) or its budget of "
           f"{meta['start_evaluations']} points, then the {meta['refine_starts']} best again with a smaller step "
           f"(seed {meta['seed']}). If every start converges above the bound by more than the screening error, no "
           f"set in the box meets Fig. S2, and so none meets every observation.", "",
           "| | " + " | ".join(label.split(" (")[0] for _, label in MODELS) + " |", "|---|" + "---|" * len(MODELS)]
    per = {}
    for key, _ in MODELS:
        s_ = st[st["model"] == key]
        d = samples[samples["model"] == key]
        ref = d[d["stage"] == "reference"]
        scr = d.set_index("sample").loc[ref["of_sample"]] if len(ref) else d.iloc[:0]
        err = np.abs(ref["objective"].to_numpy(float) - scr["objective"].to_numpy(float))
        f = front[front["model"] == key]
        per[key] = {"starts": len(s_), "conv": int(s_["stop"].map(converged_stop).sum()),
                    "budget": int((s_["stop"] == "budget").sum()), "points": int((d["stage"] == "search").sum()),
                    "merit": float(s_["merit"].min()) if len(s_) else float("nan"),
                    "pitch": float(s_["pitch_amplitude_9hz_deg"].min()) if len(s_) else float("nan"),
                    "fastest": float(s_["ascent_speed_9hz_cm_s"].max()) if len(s_) else float("nan"),
                    "err": float(err[np.isfinite(err)].max()) if np.isfinite(err).any() else float("nan"),
                    "ref_pitch": float(ref["pitch_amplitude_9hz_deg"].min()) if len(ref) else float("nan"),
                    "front": f.groupby("target_ascent_speed_cm_s")["pitch_amplitude_deg"].min() if len(f) else None,
                    "decided": v.get(f"feasible_{key.replace('-', '_')}", float("nan"))}

    def row(name, fn):
        out.append(f"| {name} | " + " | ".join(fn(per[key]) for key, _ in MODELS) + " |")
    row("search points (starts, both phases)", lambda q: f"{q['points']} ({q['starts']})")
    row("starts converged / stopped on their budget", lambda q: f"{q['conv']} / {q['budget']}")
    row("smallest merit of any start (9 Hz pitch amplitude over its bound)", lambda q: _f(q["merit"]))
    row("largest screening error of that objective (reference reruns)", lambda q: _f(q["err"], ".2g"))
    row("smallest 9 Hz pitch amplitude of the reference reruns", lambda q: _f(q["ref_pitch"]) + "°")
    row("fastest ascent of a start's best point (screened)", lambda q: _f(q["fastest"]) + " cm/s")
    speeds = sorted(front["target_ascent_speed_cm_s"].unique()) if len(front) else []
    for sp in speeds:
        row(f"front of its best sets: smallest 9 Hz pitch at {sp:g} cm/s",
            lambda q, sp=sp: _f(q["front"].get(sp) if q["front"] is not None else None) + "°")
    row("the bound excludes Fig. S2", lambda q: {1.0: "—", 0.0: "yes"}.get(q["decided"], "undecided"))
    limit = float(_settings()["pitch_limit"]) * 180.0 / np.pi
    out.append("")
    for key, label in MODELS:
        q = per[key]
        if q["decided"] == 0.0:
            out.append(f"- **{label}**: no set in the box meets Fig. S2 at 9 Hz, on the converged evidence above.")
            continue
        met = [sp for sp in speeds if q["front"] is not None and q["front"].get(sp, np.inf) < limit]
        if q["ref_pitch"] < limit:
            out.append(f"- **{label}**: the bound excludes nothing. Sets rerun at the reference settings pitch "
                       f"{_f(q['ref_pitch'])}° at {meta['drive_target_speed'] * 100:g} cm/s, under the {limit:g}° bound"
                       + (f", and its front meets Fig. S2 A and B together at {', '.join(f'{x:g}' for x in met)} cm/s "
                          f"(screened; the largest screening error of its objective, {_f(q['err'], '.2g')}, is "
                          f"{_f(q['err'] * limit, '.2g')}°): Fig. S2 alone is within this model's reach, so what the full search misses is "
                          f"the other observations with it." if met else "."))
        else:
            out.append(f"- **{label}**: undecided: {q['budget']} of its {q['starts']} starts stopped on their budget, "
                       f"and the smallest pitch amplitude any reached, {_f(q['pitch'])}°, is above the bound.")
    return out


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
