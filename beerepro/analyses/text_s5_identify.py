"""Text S5: identify the model's unstated constants against every observation (experiment ``swim-identify``).

With ``search: false`` (the shipped spec, so ``run --all`` stays quick) the committed identification
(experiments/data/swim_identified*.csv, written by ``beerepro identify swim``) is read back and its
identified sets are run again at every observation.  With ``search: true`` (what ``identify`` sets) the
constrained search runs, for the paper's model as printed (no wing added mass) and the shipped one:

1. a pilot Latin hypercube at 9 Hz ranks the unknowns by the first-order sensitivity (RBD-FAST) of the
   pitch amplitude;
2. CMA-ES runs from every start (:func:`~..physics.identify.constrained.corner_starts`: corners and faces
   of the most sensitive unknowns, then a Sobol' set), each point measured with the drive solved for the
   9 Hz ascent target (:func:`~..physics.identify.observations.measure_solved`);
3. the best point of the best starts is run again at the reference settings, with its drive as solved;
   only those reruns can be feasible sets or the identified set;
4. the front: the best sets with the drive solved across the Fig. S2 A band.

The conclusion per model (:func:`conclusion`) is feasible, infeasible only on converged evidence, or
undecided.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from beerepro.engine.fragility import sampling as smp
from beerepro.errors import SpecError
from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.result import Result
from beerepro.engine.spec.units import from_si, to_si
from ..params import choice, flag, integer, quantity
from ..physics.dynamics import scenarios
from ..physics.dynamics.kinematics import ITHETA
from ..physics.identify import constrained as cs, observations as obs_mod
from ..physics.identify.observations import ObservationSettings
from ..plots import text_s5_identify as _figures  # noqa: F401  (registers the figures)
from .text_s5_sweep import SweepParams, swim_sweep
from .text_s5_swim import PLANFORM_INPUT, SwimParams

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
                   "search", numeric=(), optional=True),
    "pilot": Input(("model", "parameter", "S1_pitch_9hz"), doc="the pilot's sensitivity of the 9 Hz pitch",
                   numeric=(), optional=True),
}


@dataclass(frozen=True, kw_only=True)
class IdentifyParams(SwimParams, ObservationSettings):
    search: bool = flag("run the search (beerepro identify swim); false: check the committed identified set")
    starts: int = integer("starts of CMA-ES per model (corners and faces of the most sensitive unknowns, then a "
                          "Sobol' set over all)", min=1, max=100_000)
    start_evaluations: int = integer("model evaluations allowed per start", min=1, max=1_000_000)
    popsize: int = integer("CMA-ES population per generation", min=2, max=1000, default=8)
    sigma0: float = quantity("1", "CMA-ES initial step, as a fraction of every range", positive=True, max=1.0,
                             default=0.15)
    corner_dimensions: int = integer("unknowns (largest pilot sensitivity of the 9 Hz pitch) whose corners and "
                                     "faces the first starts take", min=0, max=20, default=5)
    pilot_samples: int = integer("Latin-hypercube runs at 9 Hz that rank the unknowns' sensitivity", min=8,
                                 max=100_000, default=96)
    refine_starts: int = integer("best starts CMA-ES continues from with a smaller step when no start found a "
                                 "feasible set (0: none)", min=0, max=10_000, default=5)
    refine_sigma: float = quantity("1", "CMA-ES step of those refinements, a fraction of every range", positive=True,
                                   max=1.0, default=0.05)
    refine_evaluations: int = integer("model evaluations allowed per refinement", min=1, max=1_000_000, default=48)
    feasible_margin: float = quantity("1", "a start stops once it meets every observation with the 9 Hz pitch "
                                      "amplitude at most this fraction of its bound", positive=True, max=1.0, default=0.9)
    drive_target_speed: float = quantity("cm/s", "the 9 Hz ascent speed the drive is solved for at every point",
                                         positive=True, default=0.0125)
    speed_tolerance: float = quantity("cm/s", "how close the drive solve brings the 9 Hz ascent speed to its target",
                                      positive=True, default=0.001)
    drive_cap: float = quantity("uN*m", "largest drive a search may solve for (0: the range's high end)", min=0.0,
                                default=0.0)
    rated_torque: float = quantity("uN*m", "the quoted actuator's torque at the wing (blocked force / transmission "
                                   "ratio), against which every drive is reported", min=0.0, default=28e-6)
    front_low: float = quantity("cm/s", "lowest ascent speed of the 9 Hz front", positive=True, default=0.01)
    front_high: float = quantity("cm/s", "highest ascent speed of the 9 Hz front", positive=True, default=0.03)
    front_points: int = integer("ascent speeds of the front", min=1, max=1000, default=5)
    front_sets: int = integer("best sets (one per start) the front re-solves at each ascent speed", min=0,
                              max=10_000, default=6)
    lift_runs: int = integer("runs in air per reported set, the drive changed by up to lift_perturbation",
                             min=1, max=10_000, default=9)
    lift_perturbation: float = quantity("1", "largest relative drive change of those runs", min=0.0, max=1e-3,
                                        default=1e-9)
    mechanism_points: int = integer("levels of each unknown in tables/mechanism.csv (0: no table)", min=0,
                                    max=1000, default=5)
    pinned_fraction: float = quantity("1", "an unknown is pinned when the feasible points span less than this "
                                      "fraction of its range", positive=True, max=1.0, default=0.1)

    @property
    def front_speeds(self):
        return np.linspace(self.front_low, self.front_high, self.front_points)

    paper_solver: str = choice(*scenarios.METHODS, doc="solver of the paper's model (no wing added mass); the shipped "
                               "model uses `solver`", default="RK45")
    paper_rtol: float = quantity("1", "relative tolerance of paper_solver", positive=True, max=1e-2, default=1e-4)
    screen_rtol: float = quantity("1", "relative tolerance of the screening and refinement runs (both models); "
                                  "the reference reruns use rtol / paper_rtol", positive=True, max=1e-2, default=1e-2)
    screen_paper_solver: str = choice(*scenarios.METHODS, doc="solver of the paper's model in the screening and "
                                      "refinement runs (the shipped model keeps `solver`)", default="ROS34PW2")
    confirm_samples: int = integer("best screened sets per model rerun at the reference settings; the identified "
                                   "set is the best of those", min=1, max=10_000, default=10)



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


def model_settings(p, w: float, screen: bool = False):
    """The spec of one model: wing_added_mass = w, and for the paper's model (w = 0) its own solver and rtol.

    ``screen``: the settings of the screening and refinement runs (``screen_rtol``, and
    ``screen_paper_solver`` for the paper's model), whose error the reference reruns measure.
    """
    if screen:
        return replace(p, wing_added_mass=w, rtol=p.screen_rtol,
                       solver=p.screen_paper_solver if w == 0 else p.solver)
    if w == 0:
        return replace(p, wing_added_mass=w, solver=p.paper_solver, rtol=p.paper_rtol)
    return replace(p, wing_added_mass=w)


def physical_values(u: np.ndarray, names, unk, wing_mass: float) -> dict[str, float]:
    """The unknowns at unit point ``u`` in SI, every set physical: a wing's inertia about its pivot runs
    from the larger of its range's low end and the parallel-axis minimum m r^2 (of the point's own centre
    of mass) to its high end, so the unit cube holds no set the model must refuse."""
    d = {n: unk[n][0] + float(ui) * (unk[n][1] - unk[n][0]) for n, ui in zip(names, u)}
    for inertia, arm in (("wing_inertia_stroke", "wing_cm_span"), ("wing_inertia_pitch", "wing_cm_chord")):
        if inertia in d and arm in d:
            lo, hi = unk[inertia][0], unk[inertia][1]
            low = min(hi, max(lo, wing_mass * d[arm] ** 2 * (1 + 1e-6)))
            d[inertia] = low + float(u[names.index(inertia)]) * (hi - low)
    return d


def _pilot(ctx, p, names, unk, w):
    """A seeded Latin hypercube at the swim frequency alone (the drive sampled too): the sensitivity of the
    9 Hz pitch amplitude to each unknown, which picks the unknowns whose corners the starts visit."""
    U = smp.latin_hypercube([smp.Range(n, 0.0, 1.0, 0.0) for n in names], p.pilot_samples, [ctx.seed, 3])
    spec = model_settings(p, w, screen=True)
    jobs = []
    for u in U:
        vals = physical_values(u, names, unk, p.wing_mass)
        q = replace(spec, **vals, frequency=p.swim_frequency)
        jobs.append((q.robot_params(), q))
    rows = ctx.map(scenarios.run_point, jobs, stage="identify pilot")
    y = np.array([r["pitch_amplitude_deg"] if r["status"] == "ok" else np.nan for r in rows], float)
    y = np.where(np.isfinite(y), y, np.nanmax(y) if np.isfinite(y).any() else 0.0)
    s1 = smp.rbd_fast_indices([smp.Range(n, 0.0, 1.0, 0.0) for n in names], U, y, ctx.seed)["S1"]
    return U, rows, np.nan_to_num(np.asarray(s1, float))


def _point_rows(model, stage, names, unk, U, measured, p, sp, starts=None):
    """One row per evaluated point: its unknowns (display units), drive, objective, violations, feasibility."""
    rows = []
    for k, (u, m) in enumerate(zip(U, measured)):
        vals = physical_values(u, names, unk, p.wing_mass)
        row = {"model": model, "stage": stage, "start": -1 if starts is None else int(starts[k])}
        for n in names:
            row[n + slug(unk[n][2])] = vals[n] * from_si(1.0, unk[n][2])
        if m.get("status", "").startswith("invalid"):
            f, v = 10.0, {o: 1.0 for o in obs_mod.SEARCH_CONSTRAINTS + obs_mod.PREVIOUS_DESIGN}
        else:
            f, v = obs_mod.search_judgement(p, m, sp, p.duration)
        row["actuator_amplitude" + slug("uN*m")] = m.get("drive_used", np.nan) * from_si(1.0, "uN*m")
        row["drive_solved"] = bool(np.isfinite(m.get("drive", np.nan)))
        row["drive_runs"] = m.get("drive_runs", 0)
        row["objective"] = f
        row["pitch_amplitude_9hz_deg"] = m.get("pitch_amplitude_swim", np.nan) * from_si(1.0, "deg")
        row["ascent_speed_9hz_cm_s"] = m.get("ascent_speed_swim", np.nan) * from_si(1.0, "cm/s")
        for o in obs_mod.SEARCH_CONSTRAINTS + obs_mod.PREVIOUS_DESIGN:
            row["violation_" + o] = v[o]
        new = [v[o] for o in obs_mod.SEARCH_CONSTRAINTS]
        row["feasible"] = bool(np.all(np.isfinite(new)) and cs.feasible(f, np.nan_to_num(new, nan=1.0)))
        row["feasible_with_previous_design"] = bool(row["feasible"] and v[obs_mod.PREVIOUS_DESIGN[0]] == 0)
        row["status"] = m.get("status", "").split(":")[0]
        rows.append(row)
    return rows


def _constrained(ctx, p, model, w, names, unk):
    """Every step of the constrained search of one model: the pilot, CMA-ES from every start with the drive
    solved per point, the reference reruns of what it found, and the front at 9 Hz."""
    drive = unk["actuator_amplitude"]
    free = [n for n in names if n != "actuator_amplitude"]
    cap = min(drive[1], p.drive_cap) if p.drive_cap > 0 else drive[1]
    sp = obs_mod.SolvedPoint(p.drive_target_speed, p.speed_tolerance, drive[0], cap)
    spec = model_settings(p, w, screen=True)
    U0, pilot_rows, s1 = _pilot(ctx, p, free, unk, w)
    corner = [int(j) for j in np.argsort(-s1, kind="stable")[:p.corner_dimensions]]
    starts = cs.corner_starts(p.starts, len(free), corner, ctx.seed)
    log: list = []

    def evaluate(us, hints):
        jobs = [(spec, physical_values(u, free, unk, p.wing_mass), p, replace(sp, guess=h)) for u, h in zip(us, hints)]
        out = ctx.map(obs_mod.measure_solved, jobs, stage="identify search")
        res = []
        for u, m in zip(us, out):
            log.append((u, m))
            if m.get("status", "").startswith("invalid"):
                res.append((10.0, np.ones(len(obs_mod.SEARCH_CONSTRAINTS)), None))
                continue
            f, v = obs_mod.search_judgement(p, m, sp, p.duration)
            res.append((f, np.array([0.0 if not np.isfinite(v[o]) else v[o] for o in obs_mod.SEARCH_CONSTRAINTS]),
                        m.get("drive_used")))
        return res

    first, second = cs.multistart(evaluate, starts, sigma0=p.sigma0, popsize=p.popsize,
                                  max_evaluations=p.start_evaluations, refine_starts=p.refine_starts,
                                  refine_sigma=p.refine_sigma, refine_evaluations=p.refine_evaluations,
                                  seed=ctx.seed, stop_when_feasible=p.feasible_margin)
    n1 = len(first.runs)
    # one outcome over both phases: a refinement is start n1 + j, continuing first-phase start parents[j]
    outcome = cs.SearchOutcome(first.runs + (second.runs if second else []),
                               first.points + (second.points if second else []),
                               first.values + (second.values if second else []),
                               first.start_of + ([n1 + j for j in second.start_of] if second else []),
                               parents=[-1] * n1 + (list(second.parents) if second else []))
    pts = _point_rows(model, "search", free, unk, [u for u, _ in log], [m for _, m in log], p, sp,
                      starts=outcome.start_of)
    df = pd.DataFrame(pts)
    # the reference reruns: each start's best point at the reference settings, its drive as solved
    ref_spec = model_settings(p, w)
    fixed = replace(sp, solve=False, lazy_bound=np.inf)
    best_idx = []
    for i, r in enumerate(outcome.runs):
        cand = [k for k, s_ in enumerate(outcome.start_of) if s_ == i]
        best_idx.append(min(cand, key=lambda k: (cs.merit(*evaluate_cached(df, k)), k)) if cand else -1)
    order = sorted([k for k in best_idx if k >= 0], key=lambda k: (cs.merit(*evaluate_cached(df, k)), k))
    picks = order[:p.confirm_samples]
    jobs = []
    for k in picks:
        vals = physical_values(log[k][0], free, unk, p.wing_mass)
        vals["actuator_amplitude"] = log[k][1].get("drive_used", np.nan)
        jobs.append((ref_spec, vals, p, fixed))
    picks = [k for k, j in zip(picks, jobs) if np.isfinite(j[1]["actuator_amplitude"])]
    jobs = [j for j in jobs if np.isfinite(j[1]["actuator_amplitude"])]
    refm = ctx.map(obs_mod.measure_solved, jobs, stage="identify reference") if jobs else []
    ref = pd.DataFrame(_point_rows(model, "reference", free, unk, [log[k][0] for k in picks], refm, p, fixed,
                                   starts=[outcome.start_of[k] for k in picks]))
    if len(ref):
        ref["of_sample"] = picks
    # the front at 9 Hz: the smallest pitch amplitude at each ascent speed, over the best sets
    front_rows = []
    fsp = [replace(sp, target_speed=float(v), lazy_bound=0.0) for v in p.front_speeds]
    fjobs = [(spec, physical_values(log[k][0], free, unk, p.wing_mass), p, q) for k in order[:p.front_sets]
             for q in fsp]
    fm = ctx.map(obs_mod.measure_solved, fjobs, stage="identify front") if fjobs else []
    for i, (job, m) in enumerate(zip(fjobs, fm)):
        k = order[:p.front_sets][i // len(fsp)]  # the jobs run set by set, each over every speed
        front_rows.append({"model": model, "set_of_sample": k, "target_ascent_speed_cm_s": job[3].target_speed * from_si(1.0, "cm/s"),
                           "ascent_speed_cm_s": m.get("ascent_speed_swim", np.nan) * from_si(1.0, "cm/s"),
                           "actuator_amplitude" + slug("uN*m"): m.get("drive", np.nan) * from_si(1.0, "uN*m"),
                           "pitch_amplitude_deg": m.get("pitch_amplitude_swim", np.nan) * from_si(1.0, "deg"),
                           "drive_converged": bool(m.get("drive_converged", False))})
    pilot = pd.DataFrame({"model": model, "parameter": free, "S1_pitch_9hz": s1,
                          "corner_start": [j in corner for j in range(len(free))]})
    return {"outcome": outcome, "samples": df.assign(sample=np.arange(len(df)), of_sample=-1), "reference": ref,
            "front": pd.DataFrame(front_rows), "pilot": pilot, "free": free, "solved": sp,
            "pilot_points": len(pilot_rows)}


def evaluate_cached(df: pd.DataFrame, k: int) -> tuple[float, np.ndarray]:
    """(objective, violations of the search constraints) of row ``k`` of a search frame (NaN: 0)."""
    r = df.iloc[k]
    return float(r["objective"]), np.nan_to_num(np.array([r["violation_" + o] for o in obs_mod.SEARCH_CONSTRAINTS],
                                                         float), nan=0.0)


#: what each observation's row of tables/observations.csv shows of a set: (quantity of measure_solved, unit)
SHOWN = {"fig-s2a-ascent-2cm-s": ("ascent_speed_swim", "cm/s"), "fig-s2b-pitch-under-5deg": ("pitch_amplitude_swim", "deg"),
         "movie-s5-low-frequency-plunges": ("max_tilt_low", "deg"), "movie-s6-high-frequency-upright": ("max_tilt_high", "deg"),
         "movie-s6-high-frequency-ascends": ("ascent_speed_high", "cm/s"), "movie-s1-lift-carries-weight": ("lift_to_weight_air", "1")}
VIOLATIONS = obs_mod.SEARCH_CONSTRAINTS + obs_mod.PREVIOUS_DESIGN


def accuracy(samples: pd.DataFrame) -> pd.DataFrame:
    """The screening error, from each ``reference`` row and the screened row it reruns (``of_sample``).

    Columns: model, quantity, pairs, max_abs_error, median_abs_error, unit, verdict_flips (pairs whose
    feasibility differs).
    """
    rows = []
    cols = (("pitch_amplitude_9hz_deg", "deg"), ("ascent_speed_9hz_cm_s", "cm/s"), ("objective", "1"))
    for model, _ in MODELS:
        d = samples[samples["model"] == model]
        ref = d[d["stage"] == "reference"]
        scr = d.set_index("sample").loc[ref["of_sample"]] if len(ref) else d.iloc[:0]
        for col, unit in cols:
            e = np.abs(ref[col].to_numpy(float) - scr[col].to_numpy(float))
            e = e[np.isfinite(e)]
            flips = int(np.sum(ref["feasible"].to_numpy(bool) != scr["feasible"].to_numpy(bool)))
            rows.append({"model": model, "quantity": col, "pairs": int(len(ref)),
                         "max_abs_error": float(e.max()) if e.size else float("nan"),
                         "median_abs_error": float(np.median(e)) if e.size else float("nan"), "unit": unit,
                         "verdict_flips": flips})
    return pd.DataFrame(rows)


def _merit_of(df: pd.DataFrame) -> np.ndarray:
    V = np.nan_to_num(df[["violation_" + o for o in obs_mod.SEARCH_CONSTRAINTS]].to_numpy(float), nan=0.0)
    return df["objective"].to_numpy(float) + cs.PENALTY * V.sum(axis=1)


def _best_rows(samples, names, unk):
    """The identified set of each model: the reference rerun that is feasible with the largest margin (else
    the smallest merit), with the drive it was solved for."""
    rows = []
    for model, w in MODELS:
        d = samples[(samples["model"] == model) & (samples["stage"] == "reference")]
        if d.empty:
            continue
        k = int(np.lexsort((_merit_of(d), ~d["feasible"].to_numpy(bool)))[0])
        r = d.iloc[k]
        for n in ["actuator_amplitude"] + [n for n in names if n != "actuator_amplitude"]:
            f = from_si(1.0, unk[n][2])
            rows.append((model, n, float(f"{r[n + slug(unk[n][2])]:.10g}"), unk[n][2], unk[n][0] * f, unk[n][1] * f))
        rows.append((model, "wing_added_mass", w, "1", w, w))
    return pd.DataFrame(rows, columns=list(SET_COLUMNS))


def distinct_feasible(samples: pd.DataFrame, names, unk, min_distance: float = 0.05) -> pd.DataFrame:
    """The feasible reference reruns, one per distinct set: a set closer than ``min_distance`` (RMS over the
    unknowns of the unit cube) to one already listed is the same set."""
    out = []
    for model, _ in MODELS:
        d = samples[(samples["model"] == model) & (samples["stage"] == "reference") & samples["feasible"].astype(bool)]
        d = d.iloc[np.argsort(d["objective"].to_numpy(float), kind="stable")]
        kept: list[np.ndarray] = []
        for _, r in d.iterrows():
            u = np.array([(r[n + slug(unk[n][2])] * 1 / from_si(1.0, unk[n][2]) - unk[n][0]) /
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
    bound on the feasible region's extent); ``pinned`` when that span is under ``pinned_fraction`` of the
    range while other unknowns span more."""
    rows = []
    for model, _ in MODELS:
        d = samples[(samples["model"] == model) & (samples["stage"] == "search") & samples["feasible"].astype(bool)]
        for n in names:
            if n == "actuator_amplitude":
                col, unit = "actuator_amplitude" + slug("uN*m"), unk[n][2]
            else:
                col, unit = n + slug(unk[n][2]), unk[n][2]
            f = from_si(1.0, unit)
            lo, hi = unk[n][0] * f, unk[n][1] * f
            x = d[col].to_numpy(float)
            mn, mx = (float(x.min()), float(x.max())) if x.size else (float("nan"), float("nan"))
            span = (mx - mn) / (hi - lo) if x.size and hi > lo else float("nan")
            rows.append({"model": model, "parameter": n, "unit": unit, "range_low": lo, "range_high": hi,
                         "feasible_min": mn, "feasible_max": mx, "feasible_points": int(x.size),
                         "span_fraction": span, "pinned": bool(x.size > 1 and span < pinned_fraction)})
    return pd.DataFrame(rows)


def starts_table(samples: pd.DataFrame, stops: pd.DataFrame | None) -> pd.DataFrame:
    """One row per start and model: its best point (every unknown), the converged objective, every
    constraint's violation there, feasible, and how the start stopped (from the committed stops)."""
    d = samples[samples["stage"] == "search"]
    rows = []
    for (model, start), g in d.groupby(["model", "start"], sort=True):
        k = int(np.lexsort((_merit_of(g), ~g["feasible"].to_numpy(bool)))[0])
        r = g.iloc[k].to_dict()
        r.update({"evaluations": int(len(g)), "merit": float(_merit_of(g)[k])})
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
        parts = [_constrained(ctx, p, model, w, names, unk) for model, w in MODELS]
        samples = pd.concat([pd.concat([q["samples"], q["reference"].assign(
            sample=len(q["samples"]) + np.arange(len(q["reference"])))], ignore_index=True)
            for q in parts], ignore_index=True)
        n = 0
        fixed = []  # sample numbers unique over both models
        for q, (model, _) in zip(parts, MODELS):
            d = samples[samples["model"] == model]
            fixed.append(d.assign(sample=d["sample"] + n, of_sample=np.where(d["of_sample"] >= 0, d["of_sample"] + n, -1)))
            n += len(d)
        samples = pd.concat(fixed, ignore_index=True)
        stops = pd.DataFrame([{"model": model, "start": i, "stop": r.stop, "generations": r.generations,
                               "converged": r.converged, "refines": q["outcome"].parents[i]}
                              for q, (model, _) in zip(parts, MODELS) for i, r in enumerate(q["outcome"].runs)])
        front = pd.concat([q["front"] for q in parts], ignore_index=True)
        sens = pd.concat([q["pilot"] for q in parts], ignore_index=True)
        best = _best_rows(samples, names, unk)
    else:
        best, samples = _committed(ctx)
        missing = [n for n in names if n != "actuator_amplitude" and n + slug(unk[n][2]) not in samples.columns]
        if missing:
            raise ctx.data_error("samples", f"the committed identification has no column for {', '.join(missing)}, "
                                 "an unknown of this spec: rerun `beerepro identify swim`", key=missing[0])
        stops = ctx.data.get("starts")
        front = ctx.data.get("front", pd.DataFrame())
        sens = ctx.data.get("pilot", pd.DataFrame())
    sets = [(model, w, identified_values(best, model)) for model, w in MODELS if (best["model"] == model).any()]
    fixed_point = obs_mod.SolvedPoint(p.target_ascent_speed, p.speed_tolerance, 0.0, np.inf, lazy_bound=np.inf,
                                      solve=False)
    again = ctx.map(obs_mod.measure_solved, [(model_settings(p, w), v, p, fixed_point, True) for _, w, v in sets],
                    stage="identified sets")
    spread = ctx.map(obs_mod.lift_spread, [(model_settings(p, w), v, p,
                                            tuple(p.lift_perturbation * np.linspace(-1, 1, p.lift_runs)))
                                           for _, w, v in sets], stage="lift spread")
    res.add_table("samples", samples)
    res.add_table("best", best)
    res.add_table("starts", starts_table(samples, stops))
    res.add_table("feasible", distinct_feasible(samples, names, unk))
    res.add_table("extent", extent(samples, names, unk, p.pinned_fraction))
    res.add_table("front", front)
    res.add_table("sensitivity", sens)
    res.add_table("accuracy", accuracy(samples))
    res.add_table("mechanism", mechanism(ctx, p, sets, unk))
    _report(res, p, samples, sets, again, spread, front)
    return _calibrated(res)


#: the unknowns the 9 Hz pitch and ascent trade off through (issue: the drive, C_T r, the body pitch inertia and
#: the pivot height); C_T r moves with torque_coefficient, at the set's moment arm
MECHANISM = ("actuator_amplitude", "torque_coefficient", "body_inertia_yy", "pivot_height")


def mechanism(ctx, p, sets, unk) -> pd.DataFrame:
    """Why the 9 Hz pitch amplitude and ascent speed trade off: each identified set with one of
    :data:`MECHANISM` moved across its range (``mechanism_points`` levels), every other value held, at the
    screening settings.  Columns: model, parameter, level (fraction of the range), value, unit,
    pitch_amplitude_deg, ascent_speed_cm_s, status."""
    jobs, keys = [], []
    for model, w, vals in sets:
        spec = model_settings(p, w, screen=True)
        for name in MECHANISM:
            lo, hi, unit = unk[name]
            for level in np.linspace(0.0, 1.0, p.mechanism_points):
                q = replace(spec, **{**vals, name: lo + level * (hi - lo)}, frequency=p.swim_frequency)
                jobs.append((q.robot_params(), q))
                keys.append((model, name, float(level), (lo + level * (hi - lo)) * from_si(1.0, unit), unit))
    rows = ctx.map(scenarios.run_point, jobs, stage="identify mechanism") if jobs else []
    return pd.DataFrame([{"model": m, "parameter": n, "level": lv, "value": v, "unit": u,
                          "pitch_amplitude_deg": r["pitch_amplitude_deg"],
                          "ascent_speed_cm_s": r["mean_ascent_speed_mps"] * from_si(1.0, "cm/s"), "status": r["status"]}
                         for (m, n, lv, v, u), r in zip(keys, rows)],
                        columns=["model", "parameter", "level", "value", "unit", "pitch_amplitude_deg",
                                 "ascent_speed_cm_s", "status"])


def conclusion(feasible_sets: int, starts: int, converged: int, min_objective: float) -> float:
    """1: a set found and confirmed at the reference settings.  0, infeasible, only on converged evidence:
    every start stopped on CMA-ES's own criteria and none reached the bound.  Otherwise NaN: undecided, since
    a search that finds nothing has shown nothing."""
    if feasible_sets:
        return 1.0
    if starts and converged == starts and min_objective > 1.0:
        return 0.0
    return float("nan")


def _report(res: Result, p, samples, sets, again, spread, front) -> None:
    rows, traj = [], []
    sp = obs_mod.SolvedPoint(p.target_ascent_speed, p.speed_tolerance, 0.0, np.inf, lazy_bound=np.inf, solve=False)
    have = {model: (m, ls) for (model, _, _), m, ls in zip(sets, again, spread)}
    none = {"median": np.nan, "p05": np.nan, "p95": np.nan, "runs": 0}
    for model, _ in MODELS:
        m, ls = have.get(model, ({"status": "no set"}, none))
        key = model.replace("-", "_")
        m = dict(m)
        m["lift_to_weight_air_single"] = m.get("lift_to_weight_air", np.nan)
        m["lift_to_weight_air"] = ls["median"]  # judged on the median over tiny drive changes
        f, v = obs_mod.search_judgement(p, m, sp, p.duration)
        v["fig-s2b-pitch-under-5deg"] = max(0.0, f - 1.0)
        for o, (q, unit) in SHOWN.items():
            rows.append({"model": model, "observation": o, "value": m.get(q, np.nan) * from_si(1.0, unit),
                         "unit": unit, "violation": v[o], "satisfied": bool(v[o] == 0)})
            res.add_value(f"best_meets_{o.replace('-', '_')}_{key}", float(v[o] == 0), basis="calibrated")
        res.add_value(f"lift_median_{key}", ls["median"], description="lift/weight in air, median over tiny drive changes")
        res.add_value(f"lift_p05_{key}", ls["p05"])
        res.add_value(f"lift_p95_{key}", ls["p95"])
        for tag, fq in (("swim", p.swim_frequency), ("low", p.low_frequency), ("high", p.high_frequency)):
            sim = m.get("sims", {}).get(tag)
            if sim is not None:
                traj.append(pd.DataFrame({"model": model, "frequency_hz": fq, "t_s": sim.t,
                                          "z_mm": sim.q[:, 2] * from_si(1.0, "mm"),
                                          "pitch_deg": sim.q[:, ITHETA] * from_si(1.0, "deg")}))
        d = samples[samples["model"] == model]
        search_rows = d[d["stage"] == "search"]
        ref = d[d["stage"] == "reference"]
        nstarts = int(search_rows["start"].nunique())
        n_feas = int(ref["feasible"].astype(bool).sum())
        n_prev = int(ref["feasible_with_previous_design"].astype(bool).sum())
        st = res.tables["starts"]
        st = st[st["model"] == model]
        conv = int(st["stop"].map(cs.converged_stop).sum()) if "stop" in st else 0
        min_obj = float(st["objective"].min()) if len(st) else float("nan")
        decided = conclusion(n_feas, nstarts, conv, min_obj)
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
        ff = front[front["model"] == model] if len(front) else front
        if len(ff):
            fr = ff.groupby("target_ascent_speed_cm_s")["pitch_amplitude_deg"].min()
            at = fr.iloc[int(np.argmin(np.abs(fr.index.to_numpy(float) - p.target_ascent_speed * from_si(1.0, "cm/s"))))]
            res.add_value(f"front_pitch_at_target_{key}", float(at), "deg",
                          description="smallest 9 Hz pitch amplitude of the front's sets at the drive solved for the "
                          "target ascent speed")
        if n_feas:
            verdict = (f"{n_feas} of {len(ref)} sets rerun at the reference settings meet every observation of the "
                       f"new design ({n_prev} also Movie S5's 5 Hz plunge)")
        elif decided == 0.0:
            verdict = (f"no set found; every one of the {nstarts} starts converged, the smallest 9 Hz pitch amplitude "
                       f"over its bound is {min_obj:.3g}")
        else:
            verdict = (f"no set found, and {nstarts - conv} of {nstarts} starts stopped on their budget, so this "
                       f"shows nothing about whether one exists")
        evidence = (f"{nstarts} starts of CMA-ES ({len(search_rows)} points, the drive solved for "
                    f"{p.drive_target_speed * from_si(1.0, 'cm/s'):.3g} cm/s at each): {verdict}. Identified set: 9 Hz pitch amplitude "
                    f"{m.get('pitch_amplitude_swim', np.nan) * from_si(1.0, 'deg'):.3g} deg at "
                    f"{m.get('ascent_speed_swim', np.nan) * from_si(1.0, 'cm/s'):.3g} cm/s with a drive "
                    f"{drive / p.rated_torque:.2g} times the quoted actuator torque; lift/weight in air "
                    f"{ls['median']:.3g} (5-95 % {ls['p05']:.3g}-{ls['p95']:.3g} over {ls['runs']} drives within "
                    f"{p.lift_perturbation:.0e} of it).")
        res.note_claim(f"identify-feasible-{model}", evidence)
        res.notes.append(f"Model {model}: {evidence}")
    res.add_table("observations", pd.DataFrame(rows))
    res.add_table("trajectories", pd.concat(traj, ignore_index=True) if traj else pd.DataFrame(
        columns=["model", "frequency_hz", "t_s", "z_mm", "pitch_deg"]))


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


def _calibrated(res: Result) -> Result:
    """Every value here rests on a parameter set fitted to the paper's observations: basis ``calibrated``
    (the engine adds what it records on top: a user's data would still win), fitted to every observation
    the identification fits, so a claim of one of them is a round trip."""
    for v in res.values.values():
        if v.basis in ("paper", "assumed"):
            v.basis = "calibrated"
    res.fitted(obs_mod.FITTED)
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
