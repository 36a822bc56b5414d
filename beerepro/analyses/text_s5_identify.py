"""Text S5: identify the model's unstated constants against every observation (experiment ``swim-identify``).

With ``search: false`` (the shipped spec, so ``run --all`` stays quick) the committed identification
(experiments/data/swim_identified*.csv, written by ``beerepro identify swim``) is read back and its
identified sets are run again at every observation.  With ``search: true`` (what ``identify`` sets) the
constrained search of :mod:`~..physics.identify.workflow` runs (the pilot, CMA-ES from many starts, the
reference reruns, the front), for the paper's model as printed (no wing added mass) and the shipped one,
its runs through the engine's executor (``ctx.map``) and its pilot sampled by the engine's Latin hypercube
and RBD-FAST.  This module turns what it returns into tables (SI, each declaring the units it is written in),
values and notes; the committed files, written in those units, are read back to SI.

The conclusion per model (:func:`~..physics.identify.workflow.conclusion`) is feasible, infeasible only on
converged evidence, or undecided.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from beerepro.engine.fragility import sampling as smp
from beerepro.errors import SpecError
from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.result import Result
from beerepro.engine.spec.units import to_si
from beerepro.engine.store.quantities import factor_from_si, fmt_q, in_unit, si_of
from ..params import choice, flag, quantity
from ..physics.dynamics.kinematics import ITHETA
from ..physics.dynamics.params import body_added_inertia
from ..physics.identify import constrained as cs, observations as obs_mod, workflow as wf
from ..physics.identify.observations import ObservationSettings
from ..physics.identify.workflow import SearchSettings, conclusion, model_settings
from ..plots import text_s5_identify as _figures  # noqa: F401  (registers the figures)
from ..physics.dynamics import scenarios
from . import resolution
from .text_s5_sweep import SweepParams, swim_sweep
from .text_s5_swim import PLANFORM_INPUT, SwimParams
from .text_s7_sweep import rounded_in

MODELS = (("paper", 0.0), ("added-mass", 1.0))  # wing_added_mass of each model
SET_COLUMNS = ("model", "parameter", "value", "unit", "range_low", "range_high")
INPUTS = {
    "identified": Input(SET_COLUMNS, doc="the identified set of each model (beerepro identify swim)",
                        text=("model", "parameter", "unit"), optional=True,
                        ranges={c: (-1e6, 1e6, "(the row's unit)") for c in ("value", "range_low", "range_high")}),
    "samples": Input(("model", "stage", "start", "objective", "feasible"), doc="every point of that search and the "
                     "reference reruns", numeric=(), optional=True),
    "starts": Input(("model", "start", "stop", "generations", "converged", "refines"), doc="how each start of that search "
                    "stopped (refines: the start a refinement continues, -1 for the first phase)", text=("model", "stop"),
                    numeric=("start", "generations", "refines"), optional=True, integer=("start", "generations", "refines"),
                    ranges={"start": (0, 1e6, "(start number)"), "generations": (0, 1e9, "(generations)"),
                            "refines": (-1, 1e6, "(start number)")}),
    "front": Input(("model", "target_ascent_speed_cm_s", "pitch_amplitude_deg"), doc="the 9 Hz front of that "
                   "search (a header alone where the search drew none)", numeric=(), optional=True, may_be_empty=True),
    "pilot": Input(("model", "parameter", "S1_pitch_9hz"), doc="the pilot's sensitivity of the 9 Hz pitch",
                   numeric=(), optional=True),
}
# the relaxation's search (swim-identify-pitch-bound), which can decide swim-identify's conclusion: its box (the
# ranges of its best-set rows), every point, and how each start stopped
INPUTS.update({
    "bound_identified": replace(INPUTS["identified"], doc="the best sets of the bound (swim-identify-pitch-bound), "
                                "whose range columns record the box it searched"),
    "bound_samples": replace(INPUTS["samples"], doc="every point of the bound's search and its reference reruns"),
    "bound_starts": replace(INPUTS["starts"], doc="how each start of the bound's search stopped"),
    "bound_front": replace(INPUTS["front"], doc="the bound's front: its best sets with the drive solved across the "
                           "band (no point may pitch below the bound's minimum)"),
})


@dataclass(frozen=True, kw_only=True)
class IdentifyParams(SwimParams, ObservationSettings, SearchSettings):
    search: bool = flag("run the search (beerepro identify swim); false: check the committed identified set")
    models: str = choice("both", *(m for m, _ in MODELS), doc="the models searched and checked: both, or one",
                         default="both")
    body_added_inertia: float = quantity("1", "factor on the body's rotational added inertia in the fluid "
                                         "(physics.dynamics.params.body_added_inertia; 0: none, as in the paper's "
                                         "model)", min=0.0, max=10.0, default=0.0)
    body_length: float = quantity("mm", "height of the body along z_b, the flat plates of that estimate",
                                  positive=True, default=20e-3)

    def robot_params(self, planform=None):
        """The model's constants, the body's pitch and roll inertia raised by its rotational added inertia in
        the fluid when the variant is on (``body_added_inertia`` > 0; it scales with the fluid's density, so in
        air it all but vanishes)."""
        P = super().robot_params(planform)
        if self.body_added_inertia <= 0:
            return P
        ixx, iyy = body_added_inertia(self.fluid_density, self.body_length, self.body_area_x, self.body_area_y)
        f = self.body_added_inertia
        return replace(P, body_inertia=(P.body_inertia[0] + f * ixx, P.body_inertia[1] + f * iyy, P.body_inertia[2]))


def models_of(p) -> tuple[tuple[str, float], ...]:
    """The (model, wing_added_mass) pairs a run searches and checks (``models``)."""
    return tuple((m, w) for m, w in MODELS if p.models in ("both", m))


def _present(samples: pd.DataFrame) -> list[str]:
    """The models a samples frame holds, in MODELS order."""
    return [m for m, _ in MODELS if (samples["model"] == m).any()]


def slug(unit: str) -> str:
    s = unit.replace("µ", "u").replace("*", "").replace("^", "").replace("/", "_per_").lower()
    return "" if unit == "1" else "_" + s


def unknowns(ctx) -> dict[str, tuple[float, float, str]]:
    """Every assumption of the spec with a range: name -> (low, high) in SI and its declared unit."""
    out = {}
    for name, a in ctx.resolved.spec.assumptions.items():
        if a.range is not None:
            unit = ctx.resolved.analysis.params[name].unit
            out[name] = (to_si(a.range[0], unit), to_si(a.range[1], unit), unit)
    return out




def _fit_objective(df: pd.DataFrame, fit: str) -> np.ndarray:
    """The merit's objective of every row under ``fit``: the 9 Hz pitch over its bound where the fit holds it,
    else 0 (workflow.Point.fit_objective)."""
    f = df["objective"].to_numpy(float)
    return f if obs_mod.holds_objective(fit) else np.zeros_like(f)


def _merits(df: pd.DataFrame, fit: str = "all") -> np.ndarray:
    """The search's merit (:func:`~..physics.identify.constrained.merit`) of every row of a samples frame,
    under the observations ``fit`` holds (observations.FITS)."""
    cols = ["violation_" + o for o in obs_mod.fit_constraints(fit)] + (["drive_shortfall"] if fit in obs_mod.BOUNDS
                                                                        else [])
    V = np.nan_to_num(df[cols].to_numpy(float), nan=0.0)
    return np.array([cs.merit(f, v) for f, v in zip(_fit_objective(df, fit), V)], float)


#: the written units of the columns of tables/samples.csv that are not an unknown's (:func:`sample_units`)
SAMPLE_UNITS = {"actuator_amplitude" + slug("uN*m"): "uN*m", "pitch_amplitude_9hz_deg": "deg",
                "ascent_speed_9hz_cm_s": "cm/s"}


def sample_units(names, unk) -> dict[str, str]:
    """The written unit of every column of tables/samples.csv (and of the committed
    swim_identified_samples.csv) that has one: each unknown's column (named after it and its declared unit)
    in that unit, the drive in µN·m, the 9 Hz pitch in degrees and its ascent in cm/s."""
    return {**{n + slug(unk[n][2]): unk[n][2] for n in names}, **SAMPLE_UNITS}


def declared(df: pd.DataFrame, units: dict[str, str]) -> dict[str, str]:
    """The ``units`` of the columns ``df`` has (a table's declaration)."""
    return {c: u for c, u in units.items() if c in df.columns}


def _shown(row: dict, names, unk) -> dict:
    """A point's row of the workflow (SI) with the columns of tables/samples.csv (:func:`sample_units`): each
    unknown, the drive, the 9 Hz pitch and ascent, still SI."""
    out = {k: row[k] for k in ("model", "stage", "start")}
    for n in names:
        out[n + slug(unk[n][2])] = row[n]
    out["actuator_amplitude" + slug("uN*m")] = row["drive_used"]
    out.update({k: row[k] for k in ("drive_solved", "drive_runs", "objective")})
    out["pitch_amplitude_9hz_deg"] = row["pitch_amplitude_swim"]
    out["ascent_speed_9hz_cm_s"] = row["ascent_speed_swim"]
    if "drive_shortfall" in row:  # a bound's constraint (observations.drive_shortfall)
        out["drive_shortfall"] = row["drive_shortfall"]
    out.update({k: row[k] for k in ["violation_" + o for o in VIOLATIONS] + ["feasible", "feasible_with_previous_design",
                                                                              "status"]})
    return out


def _search_tables(ms: wf.ModelSearch, unk) -> dict[str, pd.DataFrame]:
    """The tables of one model's search, SI (samples and reference written in :func:`sample_units`, the
    front in :data:`FRONT_UNITS`)."""
    df = pd.DataFrame([_shown(r, ms.free, unk) for r in ms.samples])
    ref = pd.DataFrame([_shown(r, ms.free, unk) for r in ms.reference])
    if len(ref):
        ref["of_sample"] = [r["of_sample"] for r in ms.reference]
    front = pd.DataFrame([{"model": r["model"], "set_of_sample": r["set_of_sample"],
                           "target_ascent_speed_cm_s": r["target_ascent_speed"], "ascent_speed_cm_s": r["ascent_speed"],
                           "actuator_amplitude" + slug("uN*m"): r["drive"], "pitch_amplitude_deg": r["pitch_amplitude"],
                           "drive_converged": r["drive_converged"]} for r in ms.front], columns=FRONT_COLUMNS)
    pilot = pd.DataFrame({"model": ms.model, "parameter": ms.free, "S1_pitch_9hz": ms.pilot.first_order,
                          "corner_start": [j in ms.corner for j in range(len(ms.free))]})
    return {"samples": df.assign(sample=np.arange(len(df)), of_sample=-1), "reference": ref, "front": front,
            "pilot": pilot}


def _search(ctx, p, names, unk) -> list[tuple[wf.ModelSearch, dict[str, pd.DataFrame]]]:
    """The workflow's search of every model, its runs through the engine's executor (``ctx.map``); the pilot's
    design is the engine's seeded Latin hypercube and its sensitivity RBD-FAST."""
    def ranges(free):
        return [smp.Range(n, 0.0, 1.0, 0.0) for n in free]

    def design(free):
        return smp.latin_hypercube(ranges(free), p.pilot_samples, [ctx.seed, 3])

    def first_order(free, U, y):
        return smp.rbd_fast_indices(ranges(free), U, y, ctx.seed)["S1"]

    out = []
    for model, w in models_of(p):
        ms = wf.search_model(ctx.map, p, model, w, names, unk, ctx.seed, design=design, first_order=first_order)
        out.append((ms, _search_tables(ms, unk)))
    return out


#: the written units of tables/front.csv (and of the committed swim_identified_front.csv)
FRONT_UNITS = {"target_ascent_speed_cm_s": "cm/s", "ascent_speed_cm_s": "cm/s", "actuator_amplitude" + slug("uN*m"): "uN*m",
               "pitch_amplitude_deg": "deg"}
FRONT_COLUMNS = ["model", "set_of_sample", *FRONT_UNITS, "drive_converged"]
#: the written units of tables/trajectories.csv
TRAJECTORY_UNITS = {"z_mm": "mm", "pitch_deg": "deg"}


def in_si(table: pd.DataFrame, units: dict[str, str]) -> pd.DataFrame:
    """A table as written (a committed input) in SI: each of ``units``' columns it has divided by its factor."""
    return table.assign(**{c: si_of(table[c].to_numpy(float), u) for c, u in units.items() if c in table.columns})


def rows_in_si(table: pd.DataFrame, row_units: dict[str, str]) -> pd.DataFrame:
    """A long table as written (each row's value columns in the unit its unit column names) in SI."""
    return table.assign(**{c: table[c].to_numpy(float) / table[ucol].map(lambda u: factor_from_si(str(u))).to_numpy(float)
                           for c, ucol in row_units.items() if c in table.columns})


#: the significant digits the engine writes a table's floats with (its CSV float format, %.10g)
SIGNIFICANT = 10


def as_written(table: pd.DataFrame, row_units: dict[str, str]) -> pd.DataFrame:
    """A long table (SI) in the units its rows name, as the CSV writes it (:data:`SIGNIFICANT` digits): the
    numbers a reader of the committed file gets."""
    return table.assign(**{c: [float(f"{in_unit(float(x), str(u)):.{SIGNIFICANT}g}") for x, u in
                               zip(table[c], table[ucol])] for c, ucol in row_units.items() if c in table.columns})


def written_digits(x: float, unit: str) -> float:
    """SI ``x`` rounded to :data:`SIGNIFICANT` digits in ``unit``, still SI: the float the writer turns back
    into the rounded number (:func:`~.text_s7_sweep.rounded_in`), so the identified set stored is the one
    written."""
    shown = float(f"{in_unit(float(x), unit):.{SIGNIFICANT}g}")
    if shown == 0 or not np.isfinite(shown):
        return float(si_of(shown, unit))
    exponent = int(f"{shown:e}".split("e")[1])
    return float(rounded_in(np.array([si_of(shown, unit)]), unit, SIGNIFICANT - 1 - exponent)[0])


#: the written units of tables/best.csv (swim_identified.csv): the value and range of each row in its unit
BEST_UNITS = {"value": "unit", "range_low": "unit", "range_high": "unit"}
#: the written units of tables/extent.csv: each row's range and feasible span in its unit
EXTENT_UNITS = {"range_low": "unit", "range_high": "unit", "feasible_min": "unit", "feasible_max": "unit"}
#: the written units of tables/accuracy.csv: each row's errors in its unit
ACCURACY_UNITS = {"max_abs_error": "unit", "median_abs_error": "unit"}


#: what each observation's row of tables/observations.csv shows of a set: (quantity of measure_solved, unit)
SHOWN = {"fig-s2a-ascent-2cm-s": ("ascent_speed_swim", "cm/s"), "fig-s2b-pitch-under-5deg": ("pitch_amplitude_swim", "deg"),
         "movie-s5-low-frequency-plunges": ("max_tilt_low", "deg"), "movie-s6-high-frequency-upright": ("max_tilt_high", "deg"),
         "movie-s6-high-frequency-ascends": ("ascent_speed_high", "cm/s"), "movie-s1-lift-carries-weight": ("lift_to_weight_air", "1")}
VIOLATIONS = wf.VIOLATIONS


def accuracy(written: pd.DataFrame) -> pd.DataFrame:
    """The screening error, from each ``reference`` row and the screened row it reruns (``of_sample``), of the
    samples table in its written units (:func:`sample_units`; in check mode the committed numbers as read):
    the difference of two nearly equal numbers is taken there, so the error is that of the numbers a reader
    sees, and then stored in SI.

    Columns: model, quantity, pairs, max_abs_error, median_abs_error (SI, written in the row's unit:
    :data:`ACCURACY_UNITS`), unit, verdict_flips (pairs whose feasibility differs).
    """
    rows = []
    cols = (("pitch_amplitude_9hz_deg", "deg"), ("ascent_speed_9hz_cm_s", "cm/s"), ("objective", "1"))
    for model in _present(written):
        d = written[written["model"] == model]
        ref = d[d["stage"] == "reference"]
        scr = d.set_index("sample").loc[ref["of_sample"]] if len(ref) else d.iloc[:0]
        for col, unit in cols:
            e = np.abs(ref[col].to_numpy(float) - scr[col].to_numpy(float))
            e = e[np.isfinite(e)]
            flips = int(np.sum(ref["feasible"].to_numpy(bool) != scr["feasible"].to_numpy(bool)))
            rows.append({"model": model, "quantity": col, "pairs": int(len(ref)),
                         "max_abs_error": float(si_of(e.max(), unit)) if e.size else float("nan"),
                         "median_abs_error": float(si_of(np.median(e), unit)) if e.size else float("nan"), "unit": unit,
                         "verdict_flips": flips})
    return pd.DataFrame(rows)


def _best_rows(samples, names, unk, fit: str = "all"):
    """The identified set of each model (SI, written in each row's unit: :data:`BEST_UNITS`): the reference
    rerun that is feasible with the largest margin (else the smallest merit), with the drive it was solved for,
    each value rounded to the digits written (:func:`written_digits`)."""
    rows = []
    for model, w in MODELS:
        d = samples[(samples["model"] == model) & (samples["stage"] == "reference")]
        if d.empty:
            continue
        k = int(np.lexsort((_merits(d, fit), ~d["feasible"].to_numpy(bool)))[0])
        r = d.iloc[k]
        for n in ["actuator_amplitude"] + [n for n in names if n != "actuator_amplitude"]:
            rows.append((model, n, written_digits(r[n + slug(unk[n][2])], unk[n][2]), unk[n][2], unk[n][0], unk[n][1]))
        rows.append((model, "wing_added_mass", w, "1", w, w))
    return pd.DataFrame(rows, columns=list(SET_COLUMNS))


def distinct_feasible(samples: pd.DataFrame, names, unk, min_distance: float = 0.05) -> pd.DataFrame:
    """The feasible reference reruns (SI, as ``samples``), one per distinct set: a set closer than
    ``min_distance`` (RMS over the unknowns of the unit cube) to one already listed is the same set."""
    out = []
    for model in _present(samples):
        d = samples[(samples["model"] == model) & (samples["stage"] == "reference") & samples["feasible"].astype(bool)]
        d = d.iloc[np.argsort(d["objective"].to_numpy(float), kind="stable")]
        kept: list[np.ndarray] = []
        for _, r in d.iterrows():
            u = np.array([(r[n + slug(unk[n][2])] - unk[n][0]) /
                          (unk[n][1] - unk[n][0]) if unk[n][1] > unk[n][0] else 0.0 for n in names])
            if all(np.sqrt(np.mean((u - k) ** 2)) >= min_distance for k in kept):
                kept.append(u)
                out.append(r)
    cols = ["model", "start", "objective", "pitch_amplitude_9hz_deg", "ascent_speed_9hz_cm_s",
            "actuator_amplitude" + slug("uN*m"), "feasible_with_previous_design"]
    if not out:
        return pd.DataFrame(columns=cols + [n + slug(unk[n][2]) for n in names if n != "actuator_amplitude"])
    f = pd.DataFrame(out).reset_index(drop=True)
    rest = [n + slug(unk[n][2]) for n in names if n != "actuator_amplitude"]
    return f[cols + rest]


def extent(samples: pd.DataFrame, names, unk, pinned_fraction: float) -> pd.DataFrame:
    """Per model and unknown: its range and the span of the feasible points the search evaluated (a lower
    bound on the feasible region's extent), SI (written in the row's unit: :data:`EXTENT_UNITS`); ``pinned``
    when that span is under ``pinned_fraction`` of the range while other unknowns span more (the fraction of
    the numbers as written, in the row's unit)."""
    rows = []
    for model in _present(samples):
        d = samples[(samples["model"] == model) & (samples["stage"] == "search") & samples["feasible"].astype(bool)]
        for n in names:
            if n == "actuator_amplitude":
                col, unit = "actuator_amplitude" + slug("uN*m"), unk[n][2]
            else:
                col, unit = n + slug(unk[n][2]), unk[n][2]
            lo, hi = unk[n][0], unk[n][1]
            x = d[col].to_numpy(float)
            mn, mx = (float(x.min()), float(x.max())) if x.size else (float("nan"), float("nan"))
            span = ((in_unit(mx, unit) - in_unit(mn, unit)) / (in_unit(hi, unit) - in_unit(lo, unit))
                    if x.size and hi > lo else float("nan"))
            rows.append({"model": model, "parameter": n, "unit": unit, "range_low": lo, "range_high": hi,
                         "feasible_min": mn, "feasible_max": mx, "feasible_points": int(x.size),
                         "span_fraction": span, "pinned": bool(x.size > 1 and span < pinned_fraction)})
    return pd.DataFrame(rows)


def starts_table(samples: pd.DataFrame, stops: pd.DataFrame | None, fit: str = "all") -> pd.DataFrame:
    """One row per start and model: its best point (every unknown, as ``samples`` holds it), the converged
    objective, every constraint's violation there, feasible, and how the start stopped (from the committed
    stops)."""
    d = samples[samples["stage"] == "search"]
    rows = []
    for (model, start), g in d.groupby(["model", "start"], sort=True):
        merits = _merits(g, fit)
        k = int(np.lexsort((merits, ~g["feasible"].to_numpy(bool)))[0])
        r = g.iloc[k].to_dict()
        r.update({"evaluations": int(len(g)), "merit": float(merits[k])})
        rows.append(r)
    t = pd.DataFrame(rows)
    if stops is not None and len(t):
        t = t.merge(stops, on=["model", "start"], how="left")
        t["converged"] = t["stop"].map(cs.converged_stop)  # from the stop reason: never a feasible stop
    return t.drop(columns=[c for c in ("stage", "sample", "of_sample") if c in t.columns])


def _committed(ctx):
    if "identified" not in ctx.data or "samples" not in ctx.data:
        raise SpecError("no identified set to check: run `beerepro identify swim` first (it writes "
                        "experiments/data/swim_identified.csv and swim_identified_samples.csv)", key="inputs")
    return ctx.data["identified"], ctx.data["samples"]


@analysis("swim-identify", params=IdentifyParams, inputs=INPUTS)
def swim_identify(ctx) -> Result:
    """Search (or check) the box of unstated constants for sets meeting every swimming and flying observation."""
    p: IdentifyParams = ctx.params
    unk = unknowns(ctx)
    names = list(unk)
    res = Result()
    if p.search:
        parts = _search(ctx, p, names, unk)
        samples = pd.concat([pd.concat([q["samples"], q["reference"].assign(
            sample=len(q["samples"]) + np.arange(len(q["reference"])))], ignore_index=True)
            for _, q in parts], ignore_index=True)
        n = 0
        fixed = []  # sample numbers unique over both models
        for model in _present(samples):
            d = samples[samples["model"] == model]
            fixed.append(d.assign(sample=d["sample"] + n, of_sample=np.where(d["of_sample"] >= 0, d["of_sample"] + n, -1)))
            n += len(d)
        samples = pd.concat(fixed, ignore_index=True)
        stops = pd.DataFrame([{"model": ms.model, "start": i, "stop": r.stop, "generations": r.generations,
                               "converged": r.converged, "refines": ms.outcome.parents[i]}
                              for ms, _ in parts for i, r in enumerate(ms.outcome.runs)])
        front = pd.concat([q["front"] for _, q in parts], ignore_index=True)
        sens = pd.concat([q["pilot"] for _, q in parts], ignore_index=True)
        shown = samples.assign(**{c: in_unit(samples[c].to_numpy(float), u)
                                  for c, u in declared(samples, sample_units(names, unk)).items()})
        best = _best_rows(samples, names, unk, p.fit_on)
        written = as_written(best, BEST_UNITS)  # the set as swim_identified.csv will hold it
    else:
        written, samples = _committed(ctx)
        best = rows_in_si(written, BEST_UNITS)
        missing = [n for n in names if n != "actuator_amplitude" and n + slug(unk[n][2]) not in samples.columns]
        if missing:
            raise ctx.data_error("samples", f"the committed identification has no column for {', '.join(missing)}, "
                                 "an unknown of this spec: rerun `beerepro identify swim`", key=missing[0])
        shown = samples
        samples = in_si(samples, sample_units(names, unk))
        stops = ctx.data.get("starts")
        front = in_si(ctx.data.get("front", pd.DataFrame(columns=FRONT_COLUMNS)), FRONT_UNITS)
        sens = ctx.data.get("pilot", pd.DataFrame())
    sets = [(model, w, identified_values(written, model)) for model, w in models_of(p) if (written["model"] == model).any()]
    fixed_point = obs_mod.SolvedPoint(p.target_ascent_speed, p.speed_tolerance, 0.0, np.inf, lazy_bound=np.inf,
                                      solve=False)
    again = ctx.map(obs_mod.measure_solved, [(model_settings(p, w), v, p, fixed_point, True) for _, w, v in sets],
                    stage="identified sets")
    spread = ctx.map(obs_mod.lift_spread, [(model_settings(p, w), v, p,
                                            tuple(p.lift_perturbation * np.linspace(-1, 1, p.lift_runs)))
                                           for _, w, v in sets], stage="lift spread")
    _own_numbers(ctx, res, p, sets)
    units = sample_units(names, unk)
    res.add_table("samples", samples, units=declared(samples, units))
    res.add_table("best", best, row_units=BEST_UNITS)
    starts = starts_table(samples, stops, p.fit_on)
    res.add_table("starts", starts, units=declared(starts, units))
    feasible = distinct_feasible(samples, names, unk)
    res.add_table("feasible", feasible, units=declared(feasible, units))
    res.add_table("extent", extent(samples, names, unk, p.pinned_fraction), row_units=EXTENT_UNITS)
    res.add_table("front", front, units={c: u for c, u in FRONT_UNITS.items() if c in front.columns})
    res.add_table("sensitivity", sens)
    res.add_table("accuracy", accuracy(shown), row_units=ACCURACY_UNITS)
    res.add_table("mechanism", mechanism(ctx, p, sets, unk), units=MECHANISM_UNITS, row_units={"value": "unit"})
    _report(ctx, res, p, samples, sets, again, spread, front, names, unk)
    return _calibrated(res, p.fit_on)


def _own_numbers(ctx, res: Result, p, sets) -> None:
    """Each identified set's 9 Hz pitch amplitude and ascent speed as values, each with its resolution (a rerun at
    rtol/10 with denser output, and one with the drive 1e-9 larger: analyses.resolution). The claims read only
    yes/no verdicts, which a small change of the physics under a reading (the body's added inertia, say) does
    not flip; these numbers it moves, so the values guard holds the check to them."""
    jobs, fine_rtol = [], []
    for _, w, v in sets:
        s = replace(model_settings(p, w), **v, frequency=p.swim_frequency)
        P, fine = s.robot_params(), resolution.fine_settings(s)
        jobs += [(P, s), (fine.robot_params(), fine), (resolution.perturbed(P), s)]
        fine_rtol.append(fine.rtol)
    if not jobs:
        return
    with resolution.timed(ctx):
        rows = ctx.map(scenarios.run_point, jobs, stage="identified sets at 9 Hz, resolution")
    for i, (model, _, _) in enumerate(sets):
        coarse, fine, nearby = rows[3 * i: 3 * i + 3]
        r = resolution.row_resolution(coarse, fine, fine_rtol[i], nearby)
        key = model.replace("-", "_")
        res.add_value(f"pitch_amplitude_9hz_{key}", coarse["pitch_amplitude"], "rad", basis="calibrated",
                      resolution=r.get("pitch_amplitude"), description="the identified set's 9 Hz pitch amplitude")
        res.add_value(f"ascent_speed_9hz_{key}", coarse["mean_ascent_speed_mps"], "m/s", basis="calibrated",
                      resolution=r.get("mean_ascent_speed_mps"), description="the identified set's 9 Hz ascent speed")


def mechanism(ctx, p, sets, unk) -> pd.DataFrame:
    """The workflow's :func:`~..physics.identify.workflow.mechanism` rows (SI) named as tables/mechanism.csv
    writes them (:data:`MECHANISM_UNITS`): columns model, parameter, level (fraction of the range), value (written
    in the unknown's unit, the column unit), unit, pitch_amplitude_deg, ascent_speed_cm_s, status."""
    rows = wf.mechanism(ctx.map, p, sets, unk)
    return pd.DataFrame([{"model": r["model"], "parameter": r["parameter"], "level": r["level"], "value": r["value"],
                          "unit": r["unit"], "pitch_amplitude_deg": r["pitch_amplitude"],
                          "ascent_speed_cm_s": r["ascent_speed"], "status": r["status"]} for r in rows],
                        columns=["model", "parameter", "level", "value", "unit", "pitch_amplitude_deg",
                                 "ascent_speed_cm_s", "status"])


#: the written units of tables/mechanism.csv (its value column in each row's unit)
MECHANISM_UNITS = {"pitch_amplitude_deg": "deg", "ascent_speed_cm_s": "cm/s"}




def _held_out(res: Result, p, ref: pd.DataFrame, key: str) -> None:
    """What a fit on a subset predicts over all it found: for every observation the fit left out, the share of
    the reference reruns feasible under the fit that meet it (NaN when there are none), and how many there are."""
    ok = ref[ref["feasible"].astype(bool)]
    res.add_value(f"fit_feasible_sets_{key}", float(len(ok)), description="reference reruns meeting every "
                  "observation the fit holds")
    for o in obs_mod.observation_ids():
        if o in obs_mod.FITS[p.fit_on]:
            continue
        v = (np.maximum(0.0, ok["objective"].to_numpy(float) - 1.0) if o == obs_mod.OBJECTIVE
             else ok["violation_" + o].to_numpy(float))  # the pitch bound's shortfall is the objective's excess
        res.add_value(f"share_meeting_{o.replace('-', '_')}_{key}", float(np.mean(v == 0)) if v.size else float("nan"),
                      description=f"share of the sets fitted to {p.fit_on} (confirmed at the reference settings) that "
                      f"meet {o}, which the fit did not use")


#: the parameters a search's budget and bookkeeping are made of: overriding them leaves the physics and the box
#: as the spec states them, so the committed bound still bounds this spec's search
SEARCH_ONLY = frozenset({"search", "models", "seed", "starts", "start_evaluations", "popsize", "sigma0",
                         "corner_dimensions", "pilot_samples", "refine_starts", "refine_sigma", "refine_evaluations",
                         "feasible_margin", "tolfun", "tolx", "plateau_generations", "plateau_tolerance",
                         "confirm_samples", "front_low", "front_high", "front_points", "front_sets", "lift_runs",
                         "mechanism_points", "pinned_fraction"})


def bound_premise(st: pd.DataFrame, acc: pd.DataFrame, front: pd.DataFrame, model: str, p) -> str:
    """What breaks a bound's premises for ``model``, or "" when they hold (tables SI: its starts, accuracy and
    front).  First, every start's best point must rise no faster than Fig. S2 A's band allows at its lower edge,
    by more than the largest screening error of the ascent speed: only then is the bound's pitch amplitude at
    most that of the same set anywhere in the band (the pitch grows with the drive).  Second, no point of its
    front (its best sets with the drive solved across the band) may pitch less than the bound's minimum, by more
    than the largest screening error of the pitch amplitude: such a point would be a set in the band the bound
    claims cannot exist."""
    if not len(st):
        return "no start to bound with"
    fastest = float(st["ascent_speed_9hz_cm_s"].max()) + max_error(acc, model, "ascent_speed_9hz_cm_s")
    if not fastest <= p.target_ascent_speed - p.ascent_tolerance:
        return (f"a start's best point rises at up to {fmt_q(fastest, 'cm/s', '.3g')} with its screening error, "
                f"inside Fig. S2 A's band, so its pitch amplitude bounds nothing")
    f = front[(front["model"] == model) & front["drive_converged"].astype(bool)] if len(front) else front
    if len(f):
        lowest = float(f["pitch_amplitude_deg"].min())
        ok = st["drive_shortfall"].to_numpy(float) == 0 if "drive_shortfall" in st else np.ones(len(st), bool)
        floor = float(np.min(st["pitch_amplitude_9hz_deg"].to_numpy(float)[ok], initial=np.inf)) - \
            max_error(acc, model, "pitch_amplitude_9hz_deg")
        if not lowest >= floor:
            return (f"a point of its front pitches {fmt_q(lowest, 'deg', '.3g')} in the band, below its minimum: "
                    f"the pitch does not grow with the drive there")
    return ""


def bound_decision(ctx, p, names, unk, model: str) -> tuple[float, str]:
    """swim-identify's conclusion for ``model`` from its relaxation, the committed search of
    swim-identify-pitch-bound (inputs ``bound_*``): 0 when that bound excludes Fig. S2 (every start converged,
    its smallest merit above 1 by more than its screening error), else NaN; and a sentence saying why.

    Every set meeting every observation meets Fig. S2 at 9 Hz, and the bound's smallest pitch amplitude at a
    speed below the band's edge is at most any such set's (the pitch grows with the drive), so the bound's
    infeasibility is this search's.  It applies only to the box it searched (its range columns must be this
    spec's ranges) and to the spec's physics as stated (no override but of the search's budget)."""
    d = ctx.data
    if p.fit_on != "all" or not all(k in d for k in ("bound_identified", "bound_samples", "bound_starts",
                                                     "bound_front")):
        return float("nan"), ""
    changed = sorted(set(ctx.resolved.overrides) - SEARCH_ONLY)
    if changed:
        return float("nan"), f"the committed bound does not apply: {', '.join(changed)} changed from the spec"
    box = rows_in_si(d["bound_identified"], BEST_UNITS)
    box = box[box["model"] == model]
    for n in names:
        r = box[box["parameter"] == n]
        lo, hi = (float(r["range_low"].iloc[0]), float(r["range_high"].iloc[0])) if len(r) else (np.nan, np.nan)
        if not (np.isclose(lo, unk[n][0], rtol=1e-9, atol=0) and np.isclose(hi, unk[n][1], rtol=1e-9, atol=0)):
            return float("nan"), f"the committed bound does not apply: it searched another range of {n}"
    written = d["bound_samples"]
    samples = in_si(written, sample_units(names, unk))
    fit = obs_mod.BOUNDS[0]
    st = starts_table(samples, d["bound_starts"], fit)
    st = st[st["model"] == model] if len(st) else st
    acc = accuracy(written)
    broken = bound_premise(st, acc, in_si(d["bound_front"], FRONT_UNITS), model, p)
    if broken:
        return float("nan"), f"the committed bound does not apply: {broken}"
    # in this spec's units: the bound's pitch amplitudes (and its screening error) over this spec's pitch limit
    margin = max_error(acc, model, "pitch_amplitude_9hz_deg") / p.pitch_limit
    ref = samples[(samples["model"] == model) & (samples["stage"] == "reference")]
    n, conv = int(len(st)), int(st["stop"].map(cs.converged_stop).sum()) if len(st) else 0
    merits = [cs.merit(a / p.pitch_limit, [sf]) for a, sf in zip(st["pitch_amplitude_9hz_deg"], st["drive_shortfall"])]
    low = float(np.min(merits)) if merits else float("nan")
    below = int((ref["pitch_amplitude_9hz_deg"].to_numpy(float) <= p.pitch_limit).sum())
    decided = conclusion(below, n, conv, low, margin=margin, confirms=False)
    said = (f"the bound (swim-identify-pitch-bound: Fig. S2 alone, the drive solved below the band's edge) "
            f"{'excludes' if decided == 0.0 else 'does not exclude'} it: {conv} of {n} starts converged, smallest "
            f"merit {low:.3g} times the pitch bound, largest screening error of the objective {margin:.2g}")
    return decided, said


def max_error(acc: pd.DataFrame | None, model: str, quantity: str) -> float:
    """The largest screening error of ``quantity`` the reference reruns of ``model`` measured (a frame of
    :func:`accuracy`, SI), NaN where there were none: the margin a converged minimum must clear a bound by."""
    if acc is None or not len(acc):
        return float("nan")
    row = acc[(acc["model"] == model) & (acc["quantity"] == quantity)]
    return float(row["max_abs_error"].iloc[0]) if len(row) else float("nan")


def _report(ctx, res: Result, p, samples, sets, again, spread, front, names, unk) -> None:
    rows, traj = [], []
    have = {model: (m, ls) for (model, _, _), m, ls in zip(sets, again, spread)}
    none = {"median": np.nan, "p05": np.nan, "p95": np.nan, "runs": 0}
    searched = {m for m, _ in models_of(p)}
    # every model's values, NaN for one this run did not search (``models``), so that a claim of it is
    # undecided rather than a run that fails after its search
    for model, _ in MODELS:
        m, ls = have.get(model, ({"status": "no set"}, none))
        key = model.replace("-", "_")
        m = dict(m)
        m["lift_to_weight_air_single"] = m.get("lift_to_weight_air", np.nan)
        m["lift_to_weight_air"] = ls["median"]  # judged on the median over tiny drive changes
        f, v = obs_mod.search_judgement(p, m, p.duration)
        v["fig-s2b-pitch-under-5deg"] = max(0.0, f - 1.0)
        for o, (q, unit) in SHOWN.items():
            rows.append({"model": model, "observation": o, "value": m.get(q, np.nan),
                         "unit": unit, "violation": v[o], "satisfied": bool(v[o] == 0)})
            # NaN (undecided) for a model with no identified set: there is nothing to judge
            res.add_value(f"best_meets_{o.replace('-', '_')}_{key}", float(v[o] == 0) if model in have else np.nan,
                          basis="calibrated")
        res.add_value(f"lift_median_{key}", ls["median"], description="lift/weight in air, median over tiny drive changes")
        res.add_value(f"lift_p05_{key}", ls["p05"])
        res.add_value(f"lift_p95_{key}", ls["p95"])
        for tag, fq in (("swim", p.swim_frequency), ("low", p.low_frequency), ("high", p.high_frequency)):
            sim = m.get("sims", {}).get(tag)
            if sim is not None:
                traj.append(pd.DataFrame({"model": model, "frequency_hz": fq, "t_s": sim.t,
                                          "z_mm": sim.q[:, 2], "pitch_deg": sim.q[:, ITHETA]}))
        d = samples[samples["model"] == model]
        search_rows = d[d["stage"] == "search"]
        ref = d[d["stage"] == "reference"]
        nstarts = int(search_rows["start"].nunique())
        n_feas = int(ref["feasible"].astype(bool).sum())
        n_prev = int(ref["feasible_with_previous_design"].astype(bool).sum())
        st = res.tables["starts"]
        st = st[st["model"] == model]
        conv = int(st["stop"].map(cs.converged_stop).astype(bool).sum()) if len(st) and "stop" in st else 0
        min_obj = float(st["objective"].min()) if len(st) else float("nan")
        if p.fit_on in obs_mod.BOUNDS:  # the smallest merit bounds the objective of every point meeting the constraint
            excess = float(st["merit"].min()) if len(st) else float("nan")
        elif obs_mod.holds_objective(p.fit_on):
            excess = min_obj
        else:  # no pitch objective: infeasible only if every start's best still violates a fitted observation
            viol = st[["violation_" + o for o in obs_mod.fit_constraints(p.fit_on)]].to_numpy(float)
            excess = 1.0 + float(np.nan_to_num(viol, nan=1.0).sum(axis=1).min()) if len(st) else float("nan")
        margin = max_error(res.tables.get("accuracy"), model, "objective")
        decided = conclusion(n_feas, nstarts, conv, excess, margin=margin, confirms=p.fit_on not in obs_mod.BOUNDS)
        broken = (bound_premise(st, res.tables["accuracy"], front, model, p) if p.fit_on in obs_mod.BOUNDS
                  else "")
        if broken:
            decided = float("nan")  # a start's best point rises inside the band: no bound on the band's pitch
        by_bound, bound_said = (bound_decision(ctx, p, names, unk, model) if not n_feas and np.isnan(decided)
                                and model in searched else (float("nan"), ""))
        if by_bound == 0.0:
            decided = 0.0
        decided_prev = 1.0 if n_prev else (0.0 if decided == 0.0 else float("nan"))
        res.add_value(f"feasible_{key}", decided, basis="calibrated",
                      description="1: a set meeting every observation of the new design (Fig. S2, Movie S6, Movie "
                      "S1), confirmed at the reference settings; 0: every start converged above the bound; NaN: none "
                      "found, which shows nothing")
        res.add_value(f"feasible_with_previous_design_{key}", decided_prev, basis="calibrated",
                      description="as feasible_, with Movie S5 part 1 (5 Hz plunge, previous design) too")
        res.add_value(f"starts_{key}", float(nstarts))
        res.add_value(f"starts_converged_{key}", float(conv))
        res.add_value(f"search_points_{key}", float(len(search_rows)))
        res.add_value(f"feasible_sets_{key}", float(n_feas))
        res.add_value(f"min_objective_{key}", min_obj, description="smallest 9 Hz pitch amplitude over its bound "
                      "at any start's best point")
        drive = m.get("drive", np.nan)
        res.add_value(f"drive_over_rated_{key}", drive / p.rated_torque if p.rated_torque > 0 else float("nan"),
                      description="the identified set's drive as a multiple of the quoted actuator's torque")
        if p.fit_on != "all":
            _held_out(res, p, ref, key)
        ff = front[front["model"] == model] if len(front) else front
        if len(ff):
            fr = ff.groupby("target_ascent_speed_cm_s")["pitch_amplitude_deg"].min()
            at = fr.iloc[int(np.argmin(np.abs(fr.index.to_numpy(float) - p.target_ascent_speed)))]
            res.add_value(f"front_pitch_at_target_{key}", float(in_unit(at, "deg")), "deg",
                          description="smallest 9 Hz pitch amplitude of the front's sets at the drive solved for the "
                          "target ascent speed")
        if n_feas and p.fit_on in obs_mod.BOUNDS:
            verdict = (f"{n_feas} of {len(ref)} sets rerun at the reference settings pitch within the bound at "
                       f"{fmt_q(p.drive_target_speed, 'cm/s', '.3g')}, so the bound excludes nothing")
        elif n_feas:
            verdict = (f"{n_feas} of {len(ref)} sets rerun at the reference settings meet every observation of the "
                       f"new design ({n_prev} also Movie S5's 5 Hz plunge)")
        elif by_bound == 0.0:
            verdict = f"no set can meet Fig. S2 at 9 Hz, so none meets every observation: {bound_said}"
        elif decided == 0.0:
            verdict = (f"no set found; every one of the {nstarts} starts converged, and the smallest merit of any "
                       f"start, {excess:.3g} times the pitch bound, clears it by more than the largest screening "
                       f"error of the objective ({margin:.2g})")
        elif broken:
            verdict = f"every premise of a bound must hold, and one does not: {broken}"
        elif nstarts and conv == nstarts:
            verdict = (f"every one of the {nstarts} starts converged, but the smallest merit, {excess:.3g} times the "
                       f"pitch bound, is within the largest screening error of the objective ({margin:.2g}) of "
                       f"it, so this decides nothing")
        else:
            budget = int((st["stop"] == "budget").sum()) if "stop" in st else nstarts - conv
            unconfirmed = int((st["stop"] == "feasible").sum()) if "stop" in st else 0
            verdict = (f"no set found, and {budget} of {nstarts} starts stopped on their budget"
                       + (f" ({unconfirmed} more stopped on a screened point the reference reruns did not confirm)"
                          if unconfirmed else "") + ", so this shows nothing about whether one exists"
                       + (f"; and {bound_said}" if bound_said else ""))
        how = (f"the drive solved for {fmt_q(p.drive_target_speed, 'cm/s', '.3g')} at each"
               if obs_mod.solves_drive(p.fit_on) else "the drive searched as an unknown")
        fitted = "" if p.fit_on == "all" else f", fitted to {', '.join(obs_mod.FITS[p.fit_on])} alone"
        evidence = (f"{nstarts} starts of CMA-ES ({len(search_rows)} points, {how}{fitted}): {verdict}. "
                    f"Identified set: 9 Hz pitch "
                    f"amplitude {fmt_q(m.get('pitch_amplitude_swim', np.nan), 'deg', '.3g', bare=True)} deg at "
                    f"{fmt_q(m.get('ascent_speed_swim', np.nan), 'cm/s', '.3g')} with a drive "
                    f"{drive / p.rated_torque:.2g} times the quoted actuator torque; lift/weight in air "
                    f"{ls['median']:.3g} (5-95 % {ls['p05']:.3g}-{ls['p95']:.3g} over {ls['runs']} drives within "
                    f"{p.lift_perturbation:.0e} of it).")
        if model not in searched:
            evidence = f"not searched in this run (models: {p.models})"
        res.explain(f"feasible_{key}", evidence)
        if model in searched:
            res.notes.append(f"Model {model}: {evidence}")
    res.add_table("observations", pd.DataFrame(rows), row_units={"value": "unit"})
    res.add_table("trajectories", pd.concat(traj, ignore_index=True) if traj else pd.DataFrame(
        columns=["model", "frequency_hz", "t_s", "z_mm", "pitch_deg"]), units=TRAJECTORY_UNITS)


# ----------------------------------------------------------------------------- the sweep under the identified set


@dataclass(frozen=True, kw_only=True)
class SweepIdentifiedParams(SweepParams):
    model: str = choice(*(m for m, _ in MODELS), doc="which model's identified set the sweep runs")


class _Under:
    """The sweep's context with every point (and the base parameters) under the identified ``values``."""

    def __init__(self, ctx, values: dict):
        self._ctx, self._values = ctx, values
        self.params = replace(ctx.params, **values)

    def points(self):
        return [replace(q, **self._values) for q in self._ctx.points()]

    def __getattr__(self, name):
        return getattr(self._ctx, name)


def _calibrated(res: Result, fit: str = "all") -> Result:
    """Every value here rests on a parameter set fitted to the paper's observations: basis ``calibrated``
    (the engine adds what it records on top: a user's data would still win), fitted to every observation
    the identification fits (observations.FITS[fit]), so a claim of one of them is a round trip, and a claim
    of an observation the fit left out is a prediction with an ordinary verdict."""
    for v in res.values.values():
        if v.basis in ("paper", "assumed"):
            v.basis = "calibrated"
    res.fitted(obs_mod.FITS[fit])
    return res


def identified_values(table: pd.DataFrame, model: str) -> dict[str, float]:
    """The identified set of ``model`` (rows of swim_identified.csv) in SI, by parameter name."""
    b = table[table["model"] == model]
    if b.empty:
        raise SpecError(f"the identified set has no rows for model {model!r}", key="model", param="model")
    return {r.parameter: to_si(f"{float(r.value)!r} {r.unit}" if r.unit != "1" else float(r.value), r.unit)
            for r in b.itertuples()}


@analysis("swim-sweep-identified", params=SweepIdentifiedParams, inputs={"identified": INPUTS["identified"],
                                                                         **PLANFORM_INPUT}, sweeps=True)
def swim_sweep_identified(ctx) -> Result:
    """The swim-sweep experiment (Text S5, S7.2) run under an identified set of experiments/data/swim_identified.csv."""
    if "identified" not in ctx.data:
        raise SpecError("no identified set: run `beerepro identify swim` first", key="inputs")
    values = identified_values(ctx.data["identified"], ctx.params.model)
    res = swim_sweep(_Under(ctx, values))
    t = res.tables["sweep"]
    band = t.loc[t["stable"].astype(bool), "frequency_hz"]
    res.add_value("stable_band_low", float(band.min()) if len(band) else float("nan"), "Hz", basis="calibrated")
    res.add_value("stable_band_high", float(band.max()) if len(band) else float("nan"), "Hz", basis="calibrated")
    res.notes.insert(0, f"Every point runs under the identified set of the {ctx.params.model} model "
                        f"({len(values)} constants from experiments/data/swim_identified.csv).")
    return _calibrated(res)
