"""The observations of the swimming and flying robot that the supplement reports, as model targets.

Each :class:`Observation` names one observation of the Text S5 model, what the paper shows for it and
where; :func:`measure_solved` measures a parameter set for all of them, with the drive solved for the
9 Hz ascent target, and :func:`search_judgement` turns that into the constrained search's objective and
one violation per observation (0 when met):

- Fig. S2 A: the new design at 9 Hz swims toward the surface at about 2 cm/s (1-3 cm/s);
- Fig. S2 B: flapping at 9 Hz its pitch amplitude is smaller than 5° (the objective, over its bound);
- Movie S5 part 1: the previous design at 5 Hz is unstable and plunges downward: it tips over and ends lower
  than it started;
- Movies S5, S6: at 11 Hz it stays upright (does not tip over) and swims upward (ascends);
- Movie S1, Fig. S8: in air at 265 wingbeats per second the robot hovers: lift at least its weight, read
  as the median over tiny changes of the drive (:func:`lift_spread`), since the hinge beats on its stop.

The paper gives no parameters for the previous design, so the one modelled design stands in for both, and
the search judges Movie S5 part 1 beside the others (:data:`PREVIOUS_DESIGN`) rather than in its merit.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ...params import choice, quantity
from ..dynamics import scenarios
from ..dynamics.simulate import METHODS, summarize
from .constrained import solve_drive


@dataclass(frozen=True, kw_only=True)
class ObservationSettings:
    """Where and how each observation is taken (SI)."""

    swim_frequency: float = quantity("Hz", "Fig. S2 / Movie S5 part 2: the new design at its resonant frequency",
                                     positive=True, default=9.0)
    target_ascent_speed: float = quantity("cm/s", "Fig. S2 A: ascent speed toward the surface", positive=True,
                                          default=0.02)
    ascent_tolerance: float = quantity("cm/s", "how far from that speed still counts as 'about' it", positive=True,
                                       default=0.01)
    pitch_limit: float = quantity("deg", "Fig. S2 B: the pitch amplitude at 9 Hz is smaller than this",
                                  positive=True, default=np.radians(5.0))
    low_frequency: float = quantity("Hz", "Movie S5: unstable and plunges downward at this frequency",
                                    positive=True, default=5.0)
    high_frequency: float = quantity("Hz", "Movies S5, S6: upright and ascending at this frequency", positive=True,
                                     default=11.0)
    flight_frequency: float = quantity("Hz", "Movie S1 / Fig. S8: wingbeats per second in hover", positive=True,
                                       default=265.0)
    air_density: float = quantity("kg/m^3", "ρ of air for the flight observation", positive=True, default=1.2)
    flight_duration: float = quantity("s", "length of the (tethered) run in air", positive=True, default=0.0755)
    flight_solver: str = choice(*METHODS, doc="solver of the run in air (not stiff there), whatever the swimming "
                                "runs use", default="RK45")
    flight_rtol: float = quantity("1", "relative tolerance of the run in air", positive=True, max=1e-2, default=1e-4)


@dataclass(frozen=True)
class Observation:
    id: str             # a claim-like name
    quantity: str       # key of measure()'s dict
    sense: str          # "near": |x - target| <= tolerance; "below": x < target; "above": x >= target
    target: float       # SI
    tolerance: float    # SI (0 for one-sided targets)
    scale: float        # SI: the residual is the shortfall divided by this
    unit: str           # display unit
    where: str          # the paper's figure or movie


def observations(o: ObservationSettings) -> tuple[Observation, ...]:
    v = o.ascent_tolerance
    return (
        Observation("fig-s2a-ascent-2cm-s", "ascent_speed_swim", "near", o.target_ascent_speed, v, v, "cm/s",
                    "Fig. S2 A legend"),
        Observation("fig-s2b-pitch-under-5deg", "pitch_amplitude_swim", "below", o.pitch_limit, 0.0, o.pitch_limit,
                    "deg", "Fig. S2 B legend"),
        Observation("movie-s5-low-frequency-plunges", "ascent_speed_low", "below", 0.0, 0.0, v, "cm/s",
                    "Movie S5 legend (part 1)"),
        Observation("movie-s6-high-frequency-upright", "max_tilt_high", "below", np.pi / 2, 0.0, np.pi / 2, "deg",
                    "Movies S5, S6 legends"),
        Observation("movie-s6-high-frequency-ascends", "ascent_speed_high", "above", 0.0, 0.0, v, "cm/s",
                    "Movies S5, S6 legends"),
        Observation("movie-s1-lift-carries-weight", "lift_to_weight_air", "above", 1.0, 0.0, 1.0, "1",
                    "Movie S1 legend; Fig. S8"),
    )


def observation_ids() -> tuple[str, ...]:
    """The ids of the observations an identification fits (they do not depend on the settings)."""
    return tuple(o.id for o in observations(ObservationSettings()))


#: the observation a drive calibrated to the ascent target is fitted to, when the target is the paper's
ASCENT = "fig-s2a-ascent-2cm-s"


def fitted_to_ascent(target_speed: float) -> tuple[str, ...]:
    """The observations a drive calibrated to ``target_speed`` (m/s) is fitted to: Fig. S2 A's when the
    target is its speed, none when a user aims elsewhere (then a claim of Fig. S2 A is a prediction)."""
    paper = ObservationSettings().target_ascent_speed
    return (ASCENT,) if abs(target_speed - paper) <= 1e-9 * paper else ()


FAILED = 10.0  # objective of a point whose 9 Hz run failed or could not be built


def _swim(P, s, f: float, keep: bool) -> tuple[dict, object]:
    sim = scenarios.run(replace(P, frequency=f), s)
    summ = summarize(sim, s.steady_periods)
    tilt = max(summ["max_abs_pitch"], summ["max_abs_roll"])
    ok = sim.status == "ok"
    out = {"ascent_speed": summ["mean_ascent_speed_mps"] if ok else np.nan,
           "pitch_amplitude": summ["pitch_amplitude"] if ok else np.nan,
           "max_tilt": tilt if ok or sim.status == "tipped-over" else np.nan}
    return out, (sim if keep else None)


# ----------------------------------------------------------------------------- the constrained search's point


@dataclass(frozen=True)
class SolvedPoint:
    """How a point of the constrained search is measured (SI): the drive is solved for the ascent target."""

    target_speed: float      # the 9 Hz ascent speed the drive is solved for
    speed_tol: float         # how close the solved speed must come to it
    drive_low: float         # the drive's range (actuator amplitude, N m)
    drive_high: float
    lazy_bound: float = 2.0  # the other observations are run only where pitch / limit is at most this
    max_runs: int = 10       # runs of the 1-D drive solve
    solve: bool = True       # False: the drive is the point's own actuator_amplitude (a rerun of a found set)
    guess: float | None = None  # first drive the solve tries (None: the spec's actuator_amplitude, if in range)


#: the observations a constrained search's merit holds (the 9 Hz ascent is met by the drive solve, and the
#: 9 Hz pitch amplitude is the objective); Movie S5 part 1's 5 Hz run, of the previous design, is measured
#: at every point the others are, and judged beside
SEARCH_CONSTRAINTS = ("fig-s2a-ascent-2cm-s", "movie-s6-high-frequency-upright", "movie-s6-high-frequency-ascends",
                      "movie-s1-lift-carries-weight")
PREVIOUS_DESIGN = ("movie-s5-low-frequency-plunges",)
#: what the search fits (its merit): the constraints and the 9 Hz pitch bound, not the previous design's plunge
FITTED = SEARCH_CONSTRAINTS + ("fig-s2b-pitch-under-5deg",)
#: the observation whose shortfall is the merit's objective when a fit holds it (else the objective is 0)
OBJECTIVE = "fig-s2b-pitch-under-5deg"
#: what each reading of the identification fits; the observations it leaves out it predicts (issue 23, item 6):
#: ``all`` fits every observation of the new design (the previous design's 5 Hz plunge is judged beside);
#: ``fig-s2`` fits Fig. S2 at 9 Hz alone (ascent and pitch) and predicts Movies S1, S5 and S6; ``movies`` fits
#: Movies S1, S5 and S6 (5 Hz, 11 Hz and air) with the drive a free unknown, and predicts Fig. S2
FITS = {
    "all": FITTED,
    "fig-s2": (ASCENT, OBJECTIVE),
    "movies": ("movie-s5-low-frequency-plunges", "movie-s6-high-frequency-upright",
               "movie-s6-high-frequency-ascends", "movie-s1-lift-carries-weight"),
    "pitch-bound": (OBJECTIVE,),
}
#: fits that are bounds, not fits: the drive is solved for ``drive_target_speed`` (below Fig. S2 A's band, so
#: that every point rises no faster than the band's lower edge) without holding the band itself, the 9 Hz
#: pitch amplitude is the objective, and the one constraint is that the solve reached its target
#: (:func:`drive_shortfall`). Their converged minimum can show that no set meets Fig. S2, never that one does
BOUNDS = ("pitch-bound",)
#: the observations that need the runs at 5 Hz, 11 Hz and in air (the rest are read from the 9 Hz run)
OTHER_RUNS = ("movie-s5-low-frequency-plunges", "movie-s6-high-frequency-upright", "movie-s6-high-frequency-ascends",
              "movie-s1-lift-carries-weight")


def fit_constraints(fit: str) -> tuple[str, ...]:
    """The observations a fit holds as constraints: all it fits but the objective, in the order of
    SEARCH_CONSTRAINTS + PREVIOUS_DESIGN."""
    held = set(FITS[fit]) - {OBJECTIVE}
    return tuple(o for o in SEARCH_CONSTRAINTS + PREVIOUS_DESIGN if o in held)


def holds_objective(fit: str) -> bool:
    """Whether the fit's merit has the 9 Hz pitch objective (else its objective is 0 and it is constraints
    alone)."""
    return OBJECTIVE in FITS[fit]


def solves_drive(fit: str) -> bool:
    """A fit that holds Fig. S2 A's ascent solves the drive for it at every point, and so does a bound
    (:data:`BOUNDS`); one that does not (``movies``) leaves the drive a free unknown, since the ascent target is
    what it predicts."""
    return ASCENT in FITS[fit] or fit in BOUNDS


def drive_shortfall(m: dict) -> float:
    """How far a point's drive solve fell short of its target: the solved 9 Hz ascent speed below
    ``target_speed`` less ``speed_tol`` (both recorded by :func:`measure_solved`), in units of ``speed_tol``;
    0 when it reached the target or ended above it (at the drive range's low end); a failed 9 Hz run counts 1.
    Under a bound this is the merit's
    constraint: a point that cannot rise at the target even at the highest drive cannot rise in Fig. S2 A's
    band either (the speed grows with the drive), so it is no candidate."""
    target, tol = m.get("target_speed", np.nan), m.get("speed_tol", np.nan)
    speed = m.get("ascent_speed_swim", np.nan)
    if not (np.isfinite(target) and np.isfinite(tol) and tol > 0):
        return 0.0  # the drive was not solved (a rerun at a given drive): nothing to fall short of
    if not np.isfinite(speed):
        return 1.0
    return max(0.0, target - tol - speed) / tol


def lazy_bound(fit: str) -> float:
    """Where a search point runs 5 Hz, 11 Hz and air (pitch amplitude at most this many times its limit): a fit
    with the pitch objective and one of those observations runs them near the bound (2); a fit that holds none
    of them never runs them while searching (0: the reference reruns still do, as predictions); a fit without
    the pitch objective runs them everywhere."""
    others = any(o in FITS[fit] for o in OTHER_RUNS)
    if not holds_objective(fit):
        return float("inf")
    return 2.0 if others else 0.0


def measure_solved(job: tuple) -> dict:
    """One point of the constrained search: ``job = (spec, values, settings, solved)``.

    ``values`` replaces fields of ``spec`` (SI) but not the drive: the actuator amplitude is solved in
    [drive_low, drive_high] so that the mean ascent speed at the swim frequency is ``target_speed``
    (:func:`~.constrained.solve_drive`).  At that drive, the pitch amplitude is measured, and where it is at
    most ``lazy_bound`` times its limit, the runs at low and high frequency and in air too (elsewhere the
    point is far from feasible and those stay NaN).  Module level, so every executor can ship it.
    """
    spec, values, o, sp = job[:4]
    keep = len(job) > 4 and job[4]
    if sp.solve:
        values = {k: v for k, v in values.items() if k != "actuator_amplitude"}
    s = replace(spec, **values)
    try:
        P = s.robot_params()
    except ValueError as exc:
        return {"status": f"invalid: {exc}"}
    seen: dict[float, tuple[dict, object]] = {}

    def speed(a: float) -> float:
        m, _ = _swim(replace(P, actuator_amplitude=a), s, o.swim_frequency, False)
        seen[a] = (m, None)
        return m["ascent_speed"]

    if sp.solve:
        guess = sp.guess if sp.guess is not None else P.actuator_amplitude
        guess = guess if sp.drive_low <= guess <= sp.drive_high else None
        sol = solve_drive(speed, sp.target_speed, sp.drive_low, sp.drive_high, guess=guess, tol=sp.speed_tol,
                          max_runs=sp.max_runs)
        out: dict = {"status": "ok", "drive": sol.drive, "drive_runs": len(sol.tried),
                     "drive_converged": sol.converged, "target_speed": sp.target_speed, "speed_tol": sp.speed_tol}
        a = sol.drive if np.isfinite(sol.drive) else (sp.drive_high if sol.value < sp.target_speed else sp.drive_low)
        out["drive_used"] = a  # where the point was measured: the solved drive, or the end of the range it stopped at
    else:
        a = P.actuator_amplitude
        out = {"status": "ok", "drive": a, "drive_used": a, "drive_runs": 0, "drive_converged": True}
    sims = {}
    if keep:
        m, sims["swim"] = _swim(replace(P, actuator_amplitude=a), s, o.swim_frequency, True)
    else:
        if a not in seen:
            speed(a)
        m = seen[a][0]
    out.update({f"{k}_swim": v for k, v in m.items()})
    nan = float("nan")
    out.update({"ascent_speed_low": nan, "max_tilt_low": nan, "final_rise_low": nan, "ascent_speed_high": nan,
                "max_tilt_high": nan, "lift_to_weight_air": nan, "others_run": False})
    pitch = m["pitch_amplitude"]
    # lazy_bound inf (a fit without the pitch objective) runs them everywhere, a failed 9 Hz run included
    if sp.lazy_bound == np.inf or (np.isfinite(pitch) and pitch <= sp.lazy_bound * o.pitch_limit):
        Pa = replace(P, actuator_amplitude=a)
        for tag, f in (("low", o.low_frequency), ("high", o.high_frequency)):
            mm, sim = _swim(Pa, s, f, True)
            sims[tag] = sim
            out.update({f"{k}_{tag}": v for k, v in mm.items()})
            if tag == "low":
                out["final_rise_low"] = float(sim.q[-1, 2] - sim.q[0, 2]) if sim.q.size else nan
        air = replace(Pa, frequency=o.flight_frequency, fluid_density=o.air_density)
        h = scenarios.hover(air, replace(s, duration=o.flight_duration, solver=o.flight_solver, rtol=o.flight_rtol),
                       clamp_body=True)
        out["lift_to_weight_air"] = h.lift_to_weight if h.complete else nan
        out["others_run"] = True
    if keep:
        out["sims"] = sims
    return out


def lift_spread(job: tuple) -> dict:
    """The lift-to-weight ratio in air under tiny changes of the drive: ``job = (spec, values, settings,
    relative changes)``.  Where the hinge beats on its stop, no periodic state exists and one run's ratio
    depends on the last digit of the drive; the median and the 5-95 % range over the changes are the
    reading that does not.  Module level, so every executor can ship it."""
    spec, values, o, changes = job
    s = replace(spec, **values)
    P = s.robot_params()
    flight = replace(s, duration=o.flight_duration, solver=o.flight_solver, rtol=o.flight_rtol)
    ratios = []
    for c in changes:
        air = replace(P, frequency=o.flight_frequency, fluid_density=o.air_density,
                      actuator_amplitude=P.actuator_amplitude * (1.0 + float(c)))
        h = scenarios.hover(air, flight, clamp_body=True)
        ratios.append(h.lift_to_weight if h.complete else float("nan"))
    r = np.asarray(ratios, float)
    f = r[np.isfinite(r)]
    if not f.size:
        return {"median": float("nan"), "p05": float("nan"), "p95": float("nan"), "runs": len(r), "failed": len(r)}
    return {"median": float(np.median(f)), "p05": float(np.percentile(f, 5)), "p95": float(np.percentile(f, 95)),
            "runs": len(r), "failed": int(len(r) - f.size)}


def search_judgement(o: ObservationSettings, m: dict, duration: float) -> tuple[float, dict]:
    """The objective and the violation of every observation at one point of :func:`measure_solved`.

    objective: the 9 Hz pitch amplitude over its limit (feasible at most 1; 10 when the run failed).
    Violations (0 when met, else the shortfall in units of the observation's tolerance; 1 for a run that
    tipped over or failed where the observation needs a complete run):

    - fig-s2a-ascent-2cm-s: the solved 9 Hz ascent speed outside target ± tolerance;
    - movie-s6-high-frequency-upright: the robot tips over at 11 Hz (the model stops a run when |pitch|
      reaches 85°; Text S7.2's stability bound is 90°), or its tilt exceeds 90°;
    - movie-s6-high-frequency-ascends: the 11 Hz mean ascent speed is not positive;
    - movie-s1-lift-carries-weight: the cycle-mean lift in air falls short of the weight;
    - movie-s5-low-frequency-plunges: unstable *and* downward at 5 Hz: the robot must tip over (tilt
      short of 90°, in units of 90°) and end lower than it started (any rise, in units of the ascent
      tolerance times the run's duration).

    NaN for the runs :func:`measure_solved` skipped (the point is far from feasible there).
    """
    v = o.ascent_tolerance
    nan = float("nan")
    pitch = m.get("pitch_amplitude_swim", nan)
    objective = pitch / o.pitch_limit if np.isfinite(pitch) else FAILED
    speed = m.get("ascent_speed_swim", nan)
    out = {"fig-s2a-ascent-2cm-s": max(0.0, abs(speed - o.target_ascent_speed) - v) / v if np.isfinite(speed) else 1.0}
    if not m.get("others_run", False):
        out.update({k: nan for k in SEARCH_CONSTRAINTS[1:] + PREVIOUS_DESIGN})
        return float(objective), out
    half = np.pi / 2
    tilt_h = m.get("max_tilt_high", nan)
    out["movie-s6-high-frequency-upright"] = (max(0.0, tilt_h - half) / half + (1.0 if tilt_h >= half else 0.0)
                                              if np.isfinite(tilt_h) else 1.0)
    vh = m.get("ascent_speed_high", nan)
    out["movie-s6-high-frequency-ascends"] = max(0.0, -vh) / v if np.isfinite(vh) else 1.0
    lw = m.get("lift_to_weight_air", nan)
    out["movie-s1-lift-carries-weight"] = max(0.0, 1.0 - lw) if np.isfinite(lw) else 1.0
    tilt_l, rise = m.get("max_tilt_low", nan), m.get("final_rise_low", nan)
    out["movie-s5-low-frequency-plunges"] = ((max(0.0, half - tilt_l) / half if np.isfinite(tilt_l) else 1.0)
                                             + (max(0.0, rise) / (v * duration) if np.isfinite(rise) else 1.0))
    return float(objective), out
