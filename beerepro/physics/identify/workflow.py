"""The Text S5 identification, step by step, for one model: the pilot, CMA-ES from many starts, the reference
reruns of what it found, the front at 9 Hz, and (for the identified sets) the mechanism and the conclusion.

1. the pilot: a seeded design over the unit cube of the unknowns at 9 Hz, the drive sampled too, ranks the
   unknowns by the first-order sensitivity of the pitch amplitude (:func:`pilot`);
2. CMA-ES from every start (:func:`~.constrained.corner_starts`: corners and faces of the most sensitive
   unknowns, then a Sobol' set), each point measured with the drive solved for the 9 Hz ascent target
   (:func:`~.observations.measure_solved`) and judged once (:func:`judge`);
3. each start's best point is run again at the reference settings, with its drive as solved; only those
   reruns can be feasible sets or the identified set;
4. the front: the best sets with the drive solved across the Fig. S2 A band.

Nothing here knows how runs are executed: every batch goes through ``run_map(function, jobs, stage=...)``
(the caller's executor: serially, a process pool or a Dask cluster), and the pilot's design and its
sensitivity analysis are the caller's too (``design``, ``first_order``).  Values are SI; the rows hold
the unknowns in SI under their names, and what a table shows of them is the caller's choice.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable, Sequence

import numpy as np

from ...params import choice, integer, quantity
from ..dynamics import scenarios
from . import constrained as cs
from . import observations as obs
from .observations import PREVIOUS_DESIGN, SEARCH_CONSTRAINTS, SolvedPoint, measure_solved, search_judgement

#: ``run_map(function, jobs, stage=label) -> results``, in the order of ``jobs``
RunMap = Callable[..., list]
#: unknown name -> (low, high) in SI and the unit it is declared in
Box = dict[str, tuple[float, float, str]]
DRIVE = "actuator_amplitude"
VIOLATIONS = SEARCH_CONSTRAINTS + PREVIOUS_DESIGN


@dataclass(frozen=True, kw_only=True)
class SearchSettings:
    """How the constrained search runs (SI)."""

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
    tolfun: float = quantity("1", "CMA-ES's convergence in merit: a start has converged when its population's merits "
                             "and its recent best merits each span less than this (cma's tolfun); to be "
                             "reachable it must not be below the screening error of the objective (tables/accuracy.csv)",
                             positive=True, max=1.0, default=1e-3)
    tolx: float = quantity("1", "CMA-ES's convergence in the unknowns: every step below this fraction of its range "
                           "(cma's tolx)", positive=True, max=1.0, default=1e-4)
    plateau_generations: int = integer("a start has converged when its best merit improved by less than "
                                       "plateau_tolerance over this many generations (0: off; cma's own criteria "
                                       "alone)", min=0, max=1_000_000, default=0)
    plateau_tolerance: float = quantity("1", "that improvement, in merit (the 9 Hz pitch amplitude over its bound)",
                                        min=0.0, max=1.0, default=0.0)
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
    fit_on: str = choice(*obs.FITS, doc="which observations the search fits (observations.FITS): all of the new "
                         "design, Fig. S2 at 9 Hz alone, or Movies S1, S5 and S6 alone; the others are predicted",
                         default="all")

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


def physical_values(u: np.ndarray, names, unk: Box, wing_mass: float) -> dict[str, float]:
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


def judge(p, m: dict) -> tuple[float, dict]:
    """(objective, violation of every observation) of one measured point; a point whose set the model
    refused scores the failed objective and a whole tolerance on every observation."""
    if m.get("status", "").startswith("invalid"):
        return 10.0, {o: 1.0 for o in VIOLATIONS}
    return search_judgement(p, m, p.duration)


@dataclass(frozen=True)
class Pilot:
    design: np.ndarray       # unit points, one row per run
    runs: list               # scenarios.run_point of each
    first_order: np.ndarray  # S1 of the 9 Hz pitch amplitude per unknown (NaN: 0)


def pilot(run_map: RunMap, p, names, unk: Box, w: float, design: np.ndarray,
          first_order: Callable[[np.ndarray, np.ndarray], Sequence[float]]) -> Pilot:
    """The runs of ``design`` (unit points over ``names``) at the swim frequency alone, and the sensitivity
    ``first_order(design, y)`` of their 9 Hz pitch amplitude ``y``, which picks the unknowns whose corners the
    starts visit.  A failed run counts as the largest amplitude seen."""
    spec = model_settings(p, w, screen=True)
    jobs = []
    for u in design:
        q = replace(spec, **physical_values(u, names, unk, p.wing_mass), frequency=p.swim_frequency)
        jobs.append((q.robot_params(), q))
    rows = run_map(scenarios.run_point, jobs, stage="identify pilot")
    y = np.array([r["pitch_amplitude"] if r["status"] == "ok" else np.nan for r in rows], float)
    y = np.where(np.isfinite(y), y, np.nanmax(y) if np.isfinite(y).any() else 0.0)
    return Pilot(design, rows, np.nan_to_num(np.asarray(first_order(design, y), float)))


@dataclass(frozen=True)
class Point:
    """One evaluated point: its unit coordinates, what :func:`~.observations.measure_solved` returned, and
    its judgement (objective, violation per observation)."""

    u: np.ndarray
    measured: dict
    objective: float
    violations: dict
    fit: str = "all"  # which observations feasibility is judged on (observations.FITS)

    @property
    def fit_objective(self) -> float:
        """The merit's objective under the fit: the 9 Hz pitch over its bound when the fit holds it, else 0."""
        return self.objective if obs.holds_objective(self.fit) else 0.0

    @property
    def fit_violations(self) -> np.ndarray:
        """The violations of the fit's constraints (observations.fit_constraints), in that order; under a bound
        (observations.BOUNDS), the drive solve's shortfall of its target last."""
        v = [self.violations[o] for o in obs.fit_constraints(self.fit)]
        if self.fit in obs.BOUNDS:
            v.append(obs.drive_shortfall(self.measured))
        return np.array(v, float)

    @property
    def search_violations(self) -> np.ndarray:
        """The fit's violations as CMA-ES ranks them. A NaN (a run the point skipped) counts 0 under a fit with
        the pitch objective, whose value then ranks the point (skipped runs are those of points far above the
        pitch bound); under a fit without it, it counts a whole tolerance, since nothing else would tell a
        skipped or failed run from a met observation."""
        return np.nan_to_num(self.fit_violations, nan=0.0 if obs.holds_objective(self.fit) else 1.0)

    @property
    def feasible(self) -> bool:
        """Meets every observation the fit holds (NaN, a run skipped, is not met)."""
        new = self.fit_violations
        return bool(np.all(np.isfinite(new)) and cs.feasible(self.fit_objective, np.nan_to_num(new, nan=1.0)))


def point_row(model: str, stage: str, start: int, values: dict[str, float], pt: Point) -> dict:
    """The row of one point (SI): the unknowns by name, the drive it was measured at, the objective, every
    violation, feasibility (with and without the previous design's plunge) and the run's status."""
    m, v = pt.measured, pt.violations
    row = {"model": model, "stage": stage, "start": start, **values}
    row.update({"drive_used": m.get("drive_used", np.nan), "drive_solved": bool(np.isfinite(m.get("drive", np.nan))),
                "drive_runs": m.get("drive_runs", 0), "objective": pt.objective,
                "pitch_amplitude_swim": m.get("pitch_amplitude_swim", np.nan),
                "ascent_speed_swim": m.get("ascent_speed_swim", np.nan)})
    row.update({"violation_" + o: v[o] for o in VIOLATIONS})
    if pt.fit in obs.BOUNDS:  # a bound's constraint: whether the drive solve reached its target
        row["drive_shortfall"] = obs.drive_shortfall(m)
    row["feasible"] = pt.feasible
    row["feasible_with_previous_design"] = bool(row["feasible"] and v[PREVIOUS_DESIGN[0]] == 0)
    row["status"] = m.get("status", "").split(":")[0]
    return row


@dataclass
class ModelSearch:
    """Everything the search of one model produced (rows SI, unknowns by name)."""

    model: str
    free: list[str]                 # the unknowns searched (all but the drive, which is solved)
    solved: SolvedPoint
    outcome: cs.SearchOutcome       # both phases as one: a refinement is start n1 + j
    samples: list[dict]             # every search point, in the order evaluated
    reference: list[dict]           # the reference reruns; ``of_sample``: the search point each reruns
    front: list[dict]
    pilot: Pilot
    corner: list[int]               # the unknowns (indices into ``free``) whose corners the starts took
    best_of_start: list[int] = field(default_factory=list)  # per start: index of its best point in samples


def _joined(first: cs.SearchOutcome, second: cs.SearchOutcome | None) -> tuple[cs.SearchOutcome, list[int]]:
    """Both phases as one outcome (a refinement is start n1 + j, continuing first-phase start parents[j]),
    and each start's best point as an index into the joined points."""
    n1, p1 = len(first.runs), len(first.points)
    s = second
    outcome = cs.SearchOutcome(first.runs + (s.runs if s else []), first.points + (s.points if s else []),
                               first.values + (s.values if s else []),
                               first.start_of + ([n1 + j for j in s.start_of] if s else []),
                               parents=[-1] * n1 + (list(s.parents) if s else []))
    best = [r.best_at for r in first.runs] + [r.best_at + p1 if r.best_at >= 0 else -1 for r in (s.runs if s else [])]
    # a start whose every point had an infinite merit: its first point stands for it
    best = [b if b >= 0 else next((k for k, j in enumerate(outcome.start_of) if j == i), -1)
            for i, b in enumerate(best)]
    return outcome, best


def search_model(run_map: RunMap, p, model: str, w: float, names, unk: Box, seed: int, *,
                 design: Callable[[list[str]], np.ndarray],
                 first_order: Callable[[list[str], np.ndarray, np.ndarray], Sequence[float]]) -> ModelSearch:
    """Every step of the constrained search of one model (wing_added_mass ``w``): the pilot (``design(free)``
    and ``first_order(free, design, y)``), CMA-ES from every start with the drive solved per point, the
    reference reruns of each start's best point, and the front at 9 Hz."""
    drive = unk[DRIVE]
    solve = obs.solves_drive(p.fit_on)
    free = [n for n in names if n != DRIVE or not solve]  # a fit that does not solve the drive searches it
    cap = min(drive[1], p.drive_cap) if p.drive_cap > 0 else drive[1]
    if not solve and p.drive_cap > 0:
        unk = {**unk, DRIVE: (drive[0], max(drive[0], cap), drive[2])}
    sp = SolvedPoint(p.drive_target_speed, p.speed_tolerance, drive[0], cap, solve=solve,
                     lazy_bound=obs.lazy_bound(p.fit_on))
    spec = model_settings(p, w, screen=True)
    pl = pilot(run_map, p, free, unk, w, design(free), lambda U, y: first_order(free, U, y))
    corner = [int(j) for j in np.argsort(-pl.first_order, kind="stable")[:p.corner_dimensions]]
    starts = cs.corner_starts(p.starts, len(free), corner, seed)
    log: list[Point] = []

    def evaluate(us, hints):
        jobs = [(spec, physical_values(u, free, unk, p.wing_mass), p, replace(sp, guess=h)) for u, h in zip(us, hints)]
        out = []
        for u, m in zip(us, run_map(measure_solved, jobs, stage="identify search")):
            pt = Point(u, m, *judge(p, m), fit=p.fit_on)
            log.append(pt)
            v = pt.search_violations
            out.append((pt.fit_objective, v, None if m.get("status", "").startswith("invalid") else m.get("drive_used")))
        return out

    first, second = cs.multistart(evaluate, starts, sigma0=p.sigma0, popsize=p.popsize,
                                  max_evaluations=p.start_evaluations, refine_starts=p.refine_starts,
                                  refine_sigma=p.refine_sigma, refine_evaluations=p.refine_evaluations,
                                  seed=seed, stop_when_feasible=p.feasible_margin, tolfun=p.tolfun,
                                  tolx=p.tolx, plateau=(p.plateau_generations, p.plateau_tolerance))
    outcome, best_of_start = _joined(first, second)
    samples = [point_row(model, "search", int(s_), physical_values(pt.u, free, unk, p.wing_mass), pt)
               for pt, s_ in zip(log, outcome.start_of)]
    # the best starts first (by merit, ties by the point's order), at most confirm_samples of them
    merit = {k: r.best_merit if r.best_at >= 0 else math.inf for k, r in zip(best_of_start, outcome.runs) if k >= 0}
    order = sorted(merit, key=lambda k: (merit[k], k))
    reference = _reference(run_map, p, model, w, free, unk, sp, log, outcome, order[:p.confirm_samples])
    front = _front(run_map, p, model, spec, free, unk, sp, log, order[:p.front_sets]) if solve else []
    return ModelSearch(model, free, sp, outcome, samples, reference, front, pl, corner, best_of_start)


def _reference(run_map, p, model, w, free, unk, sp, log, outcome, picks) -> list[dict]:
    """Each picked point rerun at the reference settings with the drive it was measured at."""
    ref_spec = model_settings(p, w)
    fixed = replace(sp, solve=False, lazy_bound=np.inf)
    jobs, kept = [], []
    for k in picks:
        vals = physical_values(log[k].u, free, unk, p.wing_mass)
        vals[DRIVE] = log[k].measured.get("drive_used", np.nan)
        if np.isfinite(vals[DRIVE]):
            jobs.append((ref_spec, vals, p, fixed))
            kept.append(k)
    measured = run_map(measure_solved, jobs, stage="identify reference") if jobs else []
    rows = []
    for k, m in zip(kept, measured):
        pt = Point(log[k].u, m, *judge(p, m), fit=p.fit_on)
        row = point_row(model, "reference", int(outcome.start_of[k]), physical_values(pt.u, free, unk, p.wing_mass), pt)
        rows.append(dict(row, of_sample=k))
    return rows


def _front(run_map, p, model, spec, free, unk, sp, log, sets) -> list[dict]:
    """The 9 Hz front: each of ``sets`` (indices of points) with the drive solved at every front speed."""
    speeds = [replace(sp, target_speed=float(v), lazy_bound=0.0) for v in p.front_speeds]
    jobs = [(spec, physical_values(log[k].u, free, unk, p.wing_mass), p, q) for k in sets for q in speeds]
    measured = run_map(measure_solved, jobs, stage="identify front") if jobs else []
    rows = []
    for i, (job, m) in enumerate(zip(jobs, measured)):
        rows.append({"model": model, "set_of_sample": sets[i // len(speeds)],  # set by set, each over every speed
                     "target_ascent_speed": job[3].target_speed, "ascent_speed": m.get("ascent_speed_swim", np.nan),
                     "drive": m.get("drive", np.nan), "pitch_amplitude": m.get("pitch_amplitude_swim", np.nan),
                     "drive_converged": bool(m.get("drive_converged", False))})
    return rows


#: the unknowns the 9 Hz pitch and ascent trade off through (the drive, C_T r, the body pitch inertia and the
#: pivot height); C_T r moves with torque_coefficient, at the set's moment arm
MECHANISM = ("actuator_amplitude", "torque_coefficient", "body_inertia_yy", "pivot_height")


def mechanism(run_map: RunMap, p, sets, unk: Box) -> list[dict]:
    """Why the 9 Hz pitch amplitude and ascent speed trade off: each identified set ``(model, w, values)``
    with one of :data:`MECHANISM` moved across its range (``mechanism_points`` levels), every other value
    held, at the screening settings.  Rows (SI): model, parameter, level (fraction of the range), value,
    unit (the unknown's declared unit), pitch_amplitude, ascent_speed, status."""
    jobs, keys = [], []
    for model, w, vals in sets:
        spec = model_settings(p, w, screen=True)
        for name in MECHANISM:
            lo, hi, unit = unk[name]
            for level in np.linspace(0.0, 1.0, p.mechanism_points):
                q = replace(spec, **{**vals, name: lo + level * (hi - lo)}, frequency=p.swim_frequency)
                jobs.append((q.robot_params(), q))
                keys.append((model, name, float(level), lo + level * (hi - lo), unit))
    rows = run_map(scenarios.run_point, jobs, stage="identify mechanism") if jobs else []
    return [{"model": m, "parameter": n, "level": lv, "value": v, "unit": u,
             "pitch_amplitude": r["pitch_amplitude"], "ascent_speed": r["mean_ascent_speed_mps"],
             "status": r["status"]} for (m, n, lv, v, u), r in zip(keys, rows)]


def conclusion(feasible_sets: int, starts: int, converged: int, min_objective: float, margin: float = 0.0,
               confirms: bool = True) -> float:
    """1: a set found and confirmed at the reference settings (only where the search can confirm one:
    ``confirms`` is False for a bound, whose sets sit below Fig. S2 A's band by construction).  0, infeasible,
    only on converged evidence: every start stopped on CMA-ES's own criteria, and the smallest merit any start
    reached is above the bound by more than ``margin`` (the largest screening error of the objective the
    reference reruns measured, so that no screened minimum within that error of the bound decides anything).
    Otherwise NaN: undecided, since a search that finds nothing has shown nothing."""
    if feasible_sets:
        return 1.0 if confirms else float("nan")
    if not (math.isfinite(margin) and margin >= 0.0):
        return float("nan")
    if starts and converged == starts and min_objective - margin > 1.0:
        return 0.0
    return float("nan")
