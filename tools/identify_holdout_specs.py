"""Write the specs of the readings of the Text S5 identification from experiments/swim-identify.yaml.

    .venv/bin/python tools/identify_holdout_specs.py .   (the project's interpreter: it reads observations.FITS)

Each reading is swim-identify's search with the same box, models and settings, and one difference its spec
states: fitted to a subset of the observations (swim-identify-fig-s2, swim-identify-movies: issue 23,
item 6), or a model variant (swim-identify-body-added-mass: item 4). tests/analyses/test_identify.py holds
the committed specs to what this writes, so an edit of swim-identify.yaml reaches them.
"""
import re
import sys
from pathlib import Path

from beerepro.physics.identify import observations

root = Path(sys.argv[1])
base = (root / "experiments/swim-identify.yaml").read_text(encoding="utf-8")
head, rest = base.split("\nparams:\n", 1)
params, rest = rest.split("\nassumptions:\n", 1)
assumptions, rest = rest.split("\ninputs:\n", 1)

OBS = {
    "fig-s2a-ascent-2cm-s": ("swims toward the surface at about 2 cm/s at 9 Hz (1-3 cm/s)", "Fig. S2 A legend"),
    "fig-s2b-pitch-under-5deg": ("pitches with an amplitude below 5° at 9 Hz", "Fig. S2 B legend"),
    "movie-s5-low-frequency-plunges": ("is unstable (tips over) and plunges (ends lower than it started) at 5 Hz", "Movie S5 legend"),
    "movie-s6-high-frequency-upright": ("stays upright (|pitch|, |roll| < 90°, Text S7.2) at 11 Hz", "Movies S5, S6 legends"),
    "movie-s6-high-frequency-ascends": ("ascends at 11 Hz", "Movies S5, S6 legends"),
    "movie-s1-lift-carries-weight": ("makes lift at least its weight in air at 265 Hz (median over tiny changes of the drive)", "Movie S1 legend; Fig. S8"),
}
FITS = observations.FITS  # what each fit holds: one source, the search's own
assert set(OBS) == set(observations.observation_ids()), "OBS must phrase every observation the search judges"
WHAT = {"fig-s2": "Fig. S2 at 9 Hz alone (its ascent band and pitch bound)",
        "movies": "Movies S1, S5 and S6 alone (5 Hz, 11 Hz and air)",
        "all": "every observation of the new design (Fig. S2, Movies S1 and S6)",
        "pitch-bound": "Fig. S2 at 9 Hz (a pitch amplitude under its bound with the robot rising at the band's lower "
                       "edge or faster)"}
MODEL = {"paper": "the paper's model as printed", "added-mass": "the shipped model"}
# reading -> (fit, models, params set, budget, title, description)
HOLDOUT_BUDGET = {"starts": 24, "refine_starts": 4, "confirm_samples": 8, "front_sets": 0, "mechanism_points": 0}
# the bound runs every start to convergence: fewer starts, each with a budget an order of magnitude larger
BOUND_BUDGET = {"starts": 20, "start_evaluations": 640, "refine_starts": 5, "refine_evaluations": 640, "confirm_samples": 8, "front_sets": 6,
                "mechanism_points": 0}
READINGS = {
    "fig-s2": ("fig-s2", "both", {}, HOLDOUT_BUDGET,
               "Held-out check of the 10-DOF model: fitted to Fig. S2 at 9 Hz alone, predicting Movies S1, S5, S6",
               "  The drive is solved for the 9 Hz ascent target at every point and the 9 Hz pitch amplitude is\n"
               "  the objective; Movies S1, S5 and S6 are not in the merit.\n"),
    "movies": ("movies", "both", {}, HOLDOUT_BUDGET,
               "Held-out check of the 10-DOF model: fitted to Movies S1, S5, S6 alone, predicting Fig. S2",
               "  The drive is a free unknown (Fig. S2 A's ascent target is what is predicted) and the merit holds\n"
               "  the four movie observations alone.\n"),
    "body-added-mass": ("all", "added-mass", {"body_added_inertia": "1"}, {},
                        "Identification of a model variant: the shipped model with the body's rotational added inertia in water",
                        "  Issue 23, item 4: the model has no rotational added inertia of the body in water, and a flat-plate\n"
                        "  estimate (physics.dynamics.params.body_added_inertia) gives a few times the dry pitch inertia.\n"
                        "  This is that variant of the shipped model (not the paper's model), searched as swim-identify\n"
                        "  searches, every observation of the new design fitted.\n"),
    "actuator-cap": ("all", "both", {"drive_cap": "28 uN*m"}, HOLDOUT_BUDGET,
                     "Identification with the drive held to the quoted actuator's torque",
                     "  Issue 23, item 4: every set found so far needs more drive than the quoted actuator gives\n"
                     "  (rated_torque: blocked force over transmission ratio). This is swim-identify's search with\n"
                     "  the drive solve capped there (drive_cap), every observation of the new design fitted, on a\n"
                     "  smaller budget.\n"),
    "pitch-bound": ("pitch-bound", "both", {"drive_target_speed": "0.85 cm/s", "plateau_generations": "20", "plateau_tolerance": "0.02"},
                    BOUND_BUDGET,
                    "Lower bound on the 9 Hz pitch amplitude in the Fig. S2 A band: the relaxation of the identification",
                    "  Issue 23, item 3: the evidence for infeasibility. Every feasible set of swim-identify meets Fig. S2\n"
                    "  at 9 Hz, so the smallest 9 Hz pitch amplitude with the robot rising at the band's lower edge is a\n"
                    "  lower bound for all of them (the pitch amplitude grows with the drive: this experiment's front\n"
                    "  tests that premise at its sets). The drive is solved for a speed below the edge by more than the\n"
                    "  drive solve's tolerance and the screening error of the ascent speed, and every start runs until\n"
                    "  CMA-ES converges (tolfun at the screening error of the objective) or its budget ends: only a\n"
                    "  bound from starts that all converged above 1 decides anything.\n"),
}
#: reading -> {param: its description there}, where a reading's value makes the base spec's wrong
DESCRIBE_PARAM = {
    "pitch-bound": {
        "start_evaluations": "model evaluations allowed per start: enough for a start to reach its plateau "
                             "(plateau_generations); one that does not stops on its budget and decides nothing",
        "drive_target_speed": "the 9 Hz ascent speed the drive is solved for: the band's lower edge (1 cm/s) less "
                              "the drive solve's tolerance (speed_tolerance) and the largest screening error of the "
                              "ascent speed (tables/accuracy.csv), so that every point rises no faster than the edge "
                              "allows; the conclusion checks this of every start's best point",
        "plateau_generations": "a start has converged when its best merit improved by less than plateau_tolerance "
                               "over this many generations: the merit carries the screening noise, so cma's tolfun "
                               "(the spread of a whole population) is not reached",
        "plateau_tolerance": "that improvement: 0.02 of the pitch bound (0.1 deg), about what the drive solve's "
                             "tolerance alone moves the pitch amplitude by",
    },
}
#: reading -> which claims its spec states: the feasible one alone (a bound has no best set to predict from)
FEASIBLE_ONLY = {"pitch-bound"}
DESCRIBE_FIT = {
    "fig-s2": "Issue 23, item 6: the observations a search fits are no evidence that the model is right;\n"
              "  the observations it leaves out are. This experiment is swim-identify's search (same box, same\n"
              "  models, same settings, a smaller budget) fitted to Fig. S2 at 9 Hz alone.\n",
    "movies": "Issue 23, item 6: the observations a search fits are no evidence that the model is right;\n"
              "  the observations it leaves out are. This experiment is swim-identify's search (same box, same\n"
              "  models, same settings, a smaller budget) fitted to Movies S1, S5 and S6 alone.\n",
}

for reading, (fit, models, sets, budget, title, describe) in READINGS.items():
    # a bound holds the pitch objective alone, yet what it can refute is Fig. S2's pair
    fitted = ("fig-s2a-ascent-2cm-s", "fig-s2b-pitch-under-5deg") if fit in observations.BOUNDS else FITS[fit]
    held = [o for o in OBS if o not in fitted]
    stem = f"swim_identified_{reading}"
    h = head.replace("id: swim-identify\n", f"id: swim-identify-{reading}\n")
    h = h.replace("# Text S5: identify the model's unstated constants against every observation of the swimming and "
                  "flying robot.", f"# Text S5, a reading of the identification (written by tools/identify_holdout_specs.py "
                  "from swim-identify.yaml: edit that, then rerun this).")
    h = re.sub(r"title: .*\n", f"title: \"{title}\"\n", h)
    h = re.sub(r"description: >\n(  .*\n)+", "", h + "\n").rstrip("\n") + "\n"
    h += ("description: >\n" + ("  " + DESCRIBE_FIT[reading] if reading in DESCRIBE_FIT else "") + describe
          + f"  `beerepro identify swim --reading {reading}` runs the search and, with --commit, writes\n"
          f"  experiments/data/{stem}*; `run` reads them back and reruns each model's best set at every\n"
          f"  observation. An observation the fit holds is a round trip; one it leaves out is a prediction\n"
          f"  with an ordinary verdict.\n")
    p = params
    p, n = re.subn(r"  search: \{value: false, description: \"[^\"]*\"\}",
                   f"  search: {{value: false, description: \"false: check the committed search (experiments/data/{stem}*); "
                   f"`beerepro identify swim --reading {reading}` sets true\"}}", p)
    assert n == 1, "search"
    fit_text = (f"the observations fitted: {', '.join(fitted)}; the rest are predictions" if fit not in
                observations.BOUNDS else "a bound: the 9 Hz pitch amplitude minimised with the drive solved for "
                "drive_target_speed, the one constraint that the solve reached it (observations.BOUNDS)")
    p, n = re.subn(r"  fit_on: \{value: all, description: \"[^\"]*\"\}",
                   f"  fit_on: {{value: {fit}, description: \"{fit_text}\"}}", p)
    assert n == 1, "fit_on"
    p, n = re.subn(r"  models: \{value: both,", f"  models: {{value: {models},", p)
    assert n == 1, "models"
    for k, v in sets.items():
        p, n = re.subn(rf"  {k}: \{{value: [^,}}]+", f"  {k}: {{value: {v}", p)
        assert n == 1, k
    p = p.replace("when no start found a feasible set: the 5 best starts", "when no start found a feasible set: the best starts")
    for k, text in DESCRIBE_PARAM.get(reading, {}).items():
        p, n = re.subn(rf"(  {k}: \{{value: [^,}}]+), description: \"[^\"]*\"", rf'\1, description: "{text}"', p)
        assert n == 1, k
    for k, v in budget.items():
        p, n = re.subn(rf"  {k}: \{{value: [^,}}]+", f"  {k}: {{value: {v}", p)
        assert n == 1, k
    inputs = (f"  identified:\n    path: data/{stem}.csv\n    description: \"the best set of each model of this search (manifest: {stem}.json)\"\n"
              f"  samples:\n    path: data/{stem}_samples.csv\n    description: \"every point of that search and the reference reruns\"\n"
              f"  starts:\n    path: data/{stem}_starts.csv\n    description: \"how each start stopped\"\n"
              f"  front:\n    path: data/{stem}_front.csv\n    description: \"the 9 Hz front (empty where front_sets is 0 or the drive is not solved)\"\n"
              f"  pilot:\n    path: data/{stem}_pilot.csv\n    description: \"the pilot's first-order sensitivity of the 9 Hz pitch amplitude\"\n")
    claims = []
    label = {**MODEL, "added-mass": MODEL["added-mass"] + (" with the body's rotational added inertia"
                                                           if "body_added_inertia" in sets else "")}
    for model in (("paper", "added-mass") if models == "both" else (models,)):
        key = model.replace("-", "_")
        claims.append(
            f"  - id: {reading}-feasible-{model}\n"
            f"    observes: [{', '.join(fitted)}]\n"
            f"    claim: \"Within the ranges of the assumptions, {label[model]} has a parameter set meeting {WHAT[fit]}.\"\n"
            f"    where: \"{'; '.join(sorted({OBS[o][1] for o in fitted}))}\"\n"
            f"    paper_value: true\n    computed: feasible_{key}\n"
            f"    note: \"{{starts_{key}:.0f}} starts ({{starts_converged_{key}:.0f}} converged), {{search_points_{key}:.0f}} points; "
            f"{{feasible_sets_{key}:.0f}} sets meeting the fitted observations confirmed at the reference settings.\"\n")
        for o in ([] if reading in FEASIBLE_ONLY else OBS):
            kind = "a prediction the fit did not use" if o in held else "an observation the search fits (a round trip)"
            claims.append(
                f"  - id: {reading}-{'predicts' if o in held else 'fits'}-{o}-{model}\n"
                f"    observes: [{o}]\n"
                f"    claim: \"With its best set, {label[model]} {OBS[o][0]}: {kind}.\"\n"
                f"    where: \"{OBS[o][1]}\"\n"
                f"    paper_value: true\n    computed: best_meets_{o.replace('-', '_')}_{key}\n")
    text = (h + "params:\n" + p.rstrip("\n") + "\n" + "assumptions:\n" + assumptions.rstrip("\n") + "\ninputs:\n" + inputs
            + "seed: 12\nclaims:\n" + "".join(claims))
    (root / f"experiments/swim-identify-{reading}.yaml").write_text(text, encoding="utf-8")
    print("wrote", reading, len(claims), "claims")
