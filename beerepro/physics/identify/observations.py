"""The observations of the swimming and flying robot that the supplement reports, as model targets.

Each :class:`Observation` names one measured quantity of the Text S5 model (:func:`measure`), what
the paper shows for it and a dimensionless residual that is 0 when the model agrees:

- Fig. S2 A: the new design at 9 Hz swims toward the surface at 2 cm/s;
- Fig. S2 B: flapping at 9 Hz its pitch amplitude is smaller than 5°;
- Movie S5: the (previous) design at 5 Hz is unstable and plunges downward;
- Movies S5, S6: at 11 Hz it is upright and swims upward (ascends);
- Movie S1, Fig. S8: in air at 265 wingbeats per second the robot hovers (lift >= weight).

The paper gives no parameters for the previous design, so the one modelled design stands in for both.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ...params import choice, quantity
from ..dynamics import runs
from ..dynamics.simulate import METHODS, summarize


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


FAILED = 10.0  # residual of an observation whose run failed or could not be built


def residual(obs: Observation, x: float, measured: dict | None = None) -> float:
    """0 when ``x`` agrees with the observation, else the shortfall in units of ``obs.scale``.

    The plunge at low frequency also holds when the robot tips over (not upright) there.
    """
    if not np.isfinite(x):
        return FAILED
    if obs.sense == "near":
        r = abs(x - obs.target) - obs.tolerance
    elif obs.sense == "below":
        r = x - obs.target
        if obs.quantity == "ascent_speed_low" and measured is not None and measured.get("max_tilt_low", 0) >= np.pi / 2:
            r = 0.0
    else:
        r = obs.target - x
    return max(0.0, float(r)) / obs.scale


def residuals(obs: tuple[Observation, ...], measured: dict) -> np.ndarray:
    return np.array([residual(o, measured.get(o.quantity, np.nan), measured) for o in obs])


def _swim(P, s, f: float, keep: bool) -> tuple[dict, object]:
    sim = runs.run(replace(P, frequency=f), s)
    summ = summarize(sim, s.steady_periods)
    tilt = np.radians(max(summ["max_abs_pitch_deg"], summ["max_abs_roll_deg"]))
    ok = sim.status == "ok"
    out = {"ascent_speed": summ["mean_ascent_speed_mps"] if ok else np.nan,
           "pitch_amplitude": np.radians(summ["pitch_amplitude_deg"]) if ok else np.nan,
           "max_tilt": tilt if ok or sim.status == "tipped-over" else np.nan}
    return out, (sim if keep else None)


def measure(job: tuple) -> dict:
    """Every observed quantity of one parameter set: ``job = (spec, values, settings[, keep])``.

    ``spec`` is a :class:`~..dynamics.params.RobotSpec` that is also a :class:`~..dynamics.runs.RunSettings`
    (the swim experiment's parameters), ``values`` replaces some of its fields (SI), ``settings`` is an
    :class:`ObservationSettings`.  The result depends on the job alone (module level, so every sweep executor
    can ship it).  With ``keep`` the swimming runs' trajectories come back under ``"sims"``.
    """
    spec, values, o = job[:3]
    keep = len(job) > 3 and job[3]
    s = replace(spec, **values)
    try:
        P = s.robot_params()
    except ValueError as exc:
        return {"status": f"invalid: {exc}"}
    out: dict = {"status": "ok"}
    sims = {}
    for tag, f in (("swim", o.swim_frequency), ("low", o.low_frequency), ("high", o.high_frequency)):
        m, sim = _swim(P, s, f, keep)
        out.update({f"{k}_{tag}": v for k, v in m.items()})
        sims[tag] = sim
    air = replace(P, frequency=o.flight_frequency, fluid_density=o.air_density)
    h = runs.hover(air, replace(s, duration=o.flight_duration, solver=o.flight_solver, rtol=o.flight_rtol),
                   clamp_body=True)
    out["lift_to_weight_air"] = h.lift_to_weight if h.complete else np.nan
    if keep:
        out["sims"] = sims
    return out
