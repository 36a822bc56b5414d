"""Numerical resolution of the Text S5 simulator runs, shared by swim, hover and
swim-sweep: a rerun at a tighter solver tolerance and a finer output grid, the error estimate
|coarse − fine| of each summary number, and the Text S7.2 conditions read against it.

A condition whose margin is within resolution is ``flat``: it supports neither "holds" nor "fails",
so a claim resting on it is not reproduced (the verdict is ``discrepancy``) and the note says so.
"""
from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass, replace

import numpy as np

from beerepro.engine.claims import direction
from beerepro.engine.store.quantities import fmt_q
from ..physics.dynamics.simulate import UPRIGHT_LIMIT

#: the fine run's relative tolerance is the spec's rtol divided by this ...
RTOL_FACTOR = 10.0
#: ... and it samples its output this many times more densely (the summary's maxima are sampled)
SAMPLES_FACTOR = 2

#: the numeric summary entries (of the physics' summary and sweep rows) whose resolution is estimated -> their
#: SI unit (pint's spelling)
SUMMARY_SI = {"max_abs_pitch": "rad", "max_abs_roll": "rad", "pitch_amplitude": "rad", "pitch_bias": "rad",
              "mean_ascent_speed_mps": "m/s", "stroke_amplitude": "rad", "hinge_pitch_amplitude": "rad"}

#: a relative change of the drive whose effect on a run is part of the run's resolution: where the motion is
#: chaotic (the hinge beating on its stop), the last digits of the drive move a summary number by more than
#: the solver's error, and the number is known no better than that spread
PERTURBATION = 1e-9

HOW = (f"rerun at rtol/{RTOL_FACTOR:g} with {SAMPLES_FACTOR}x the output samples: |coarse - fine| plus the fine "
       f"run's relative tolerance times |fine|, or the change a drive {PERTURBATION:.0e} larger makes where "
       "that is more")


#: the timing label of the resolution reruns (the manifest's timings; benchmarks/bench_verdict_cost.py)
TIMING = "resolution_s"


def timed(ctx):
    """A block that times a resolution rerun into the run's ``timings`` (a no-op for a context without
    a clock, as some callers pass)."""
    return ctx.timed(TIMING) if hasattr(ctx, "timed") else contextlib.nullcontext()


def fine_settings(s):
    """The run settings ``s`` (a :class:`RunSettings` or a subclass) with the tighter tolerance and denser output."""
    return replace(s, rtol=s.rtol / RTOL_FACTOR, samples_per_period=min(1000, s.samples_per_period * SAMPLES_FACTOR))


def error(coarse: float, fine: float, rtol_fine: float) -> float:
    """|coarse − fine| + rtol_fine · |fine| (NaN when either is not finite)."""
    c, f = float(coarse), float(fine)
    if not (math.isfinite(c) and math.isfinite(f)):
        return math.nan
    return abs(c - f) + rtol_fine * abs(f)


def perturbed(P):
    """The robot ``P`` (a :class:`RobotParams`) with its drive larger by :data:`PERTURBATION`."""
    return replace(P, actuator_amplitude=P.actuator_amplitude * (1.0 + PERTURBATION))


def spread(value: float, other: float) -> float:
    """|value − other|, the run's sensitivity to a tiny change (NaN when either is not finite)."""
    a, b = float(value), float(other)
    return abs(a - b) if math.isfinite(a) and math.isfinite(b) else math.nan


def worse(*estimates) -> float:
    """The largest of several error estimates; NaN when any is NaN (not known is not small)."""
    xs = [float(x) for x in estimates]
    return math.nan if any(not math.isfinite(x) for x in xs) else max(xs)


def row_resolution(coarse: dict, fine: dict, rtol_fine: float, nearby: dict | None = None) -> dict[str, float]:
    """The error estimate of every numeric summary entry both rows have (SI, as the rows): the step to the
    fine rerun, or the spread to the ``nearby`` run (the drive :data:`PERTURBATION` larger) where larger."""
    out = {k: error(coarse[k], fine[k], rtol_fine) for k in SUMMARY_SI if k in coarse and k in fine}
    if nearby is not None:
        out = {k: worse(v, spread(coarse[k], nearby[k])) if k in nearby else v for k, v in out.items()}
    return out


#: each difference ``falls``, ``rises`` or is ``flat`` (within its threshold; NaN is flat): the claims' rule
classify = direction.steps


def margin(value: float, limit: float, resolution: float) -> str:
    """``above`` / ``below`` ``limit`` beyond ``resolution``, or ``flat`` (within it, or not computed)."""
    r = resolution if math.isfinite(resolution) else math.inf
    return {"rises": "above", "falls": "below", "flat": "flat"}[classify([value - limit], [r])[0]]


@dataclass(frozen=True)
class Conditions:
    """The two Text S7.2 conditions of one run, read against the run's resolution."""

    complete: bool
    upright: str   # "holds", "fails" or "flat"
    rising: str    # "holds", "fails" or "flat"
    text: str      # the margins, for a note

    @property
    def stable(self) -> str:
        """Both conditions: ``holds`` only when both hold beyond resolution; ``fails`` when one fails."""
        if not self.complete or "fails" in (self.upright, self.rising):
            return "fails"
        return "holds" if self.upright == self.rising == "holds" else "flat"


def conditions(row: dict, res: dict[str, float], complete: bool) -> Conditions:
    """Max |pitch|, |roll| < 90° and mean ascent speed > 0 of a summary ``row`` (SI: rad, m/s), each
    margin compared with its resolution ``res`` (SI)."""
    kinds = {}
    for k in ("max_abs_pitch", "max_abs_roll"):
        kinds[k] = {"below": "holds", "above": "fails", "flat": "flat"}[
            margin(row[k], UPRIGHT_LIMIT, res.get(k, math.nan))]
    up = "fails" if "fails" in kinds.values() else ("flat" if "flat" in kinds.values() else "holds")
    v, rv = row["mean_ascent_speed_mps"], res.get("mean_ascent_speed_mps", math.nan)
    rising = {"above": "holds", "below": "fails", "flat": "flat"}[margin(v, 0.0, rv)]
    text = (f"max |pitch| {fmt_q(row['max_abs_pitch'], 'deg', '.4g')} ± "
            f"{fmt_q(res.get('max_abs_pitch', math.nan), 'deg', '.2g')} and max |roll| "
            f"{fmt_q(row['max_abs_roll'], 'deg', '.3g')} ± {fmt_q(res.get('max_abs_roll', math.nan), 'deg', '.2g')} "
            f"against {fmt_q(UPRIGHT_LIMIT, 'deg', 'g')} (upright: {up}); mean ascent speed {fmt_q(v, 'cm/s', '+.4g', bare=True)} ± "
            f"{fmt_q(rv, 'cm/s', '.2g')} "
            f"(rising: {rising})")
    if not complete:
        text += "; the run did not complete"
    return Conditions(complete, up, rising, text)


def plunges(c: Conditions, tipped_over: bool = False) -> tuple[float, str]:
    """Movie S5's "unstable and plunging", a claim of two parts that holds only when both do: the robot
    tips past the upright bound (Text S7.2's first condition fails beyond resolution, or the run stopped
    because it tipped over) *and* it sinks (its mean ascent speed is below zero beyond resolution).

    Returns (1 both parts hold, 0 a part is settled against it, NaN a part within resolution) and a sentence
    saying how each part stands."""
    tips = "fails" if tipped_over else c.upright
    parts = {"tips over": {"fails": "yes", "holds": "no"}.get(tips, "within resolution"),
             "sinks": {"fails": "yes", "holds": "no"}.get(c.rising, "within resolution")}
    if all(v == "yes" for v in parts.values()):
        value = 1.0
    elif "no" in parts.values():
        value = 0.0
    else:
        value = math.nan
    said = "; ".join(f"{k}: {v}" for k, v in parts.items())
    verdict = "has both" if value == 1 else "lacks one" if value == 0 else "settles neither"
    return value, f"A plunge needs both parts, and this run {verdict} ({said})"


def flat_sentence(c: Conditions) -> str:
    """A sentence for a note when a condition is within resolution ("" otherwise)."""
    flat = [n for n, k in (("upright", c.upright), ("rising", c.rising)) if k == "flat"]
    if not flat or c.stable == "fails":
        return ""
    return (f"Flat: the {' and '.join(flat)} margin is within the numerical resolution, so the run supports "
            "neither the claim nor its negation. ")


def monotone(values, resolutions) -> list[str]:
    """Each step of ``values`` classified against the sum of its two ends' resolutions."""
    y, r = np.asarray(values, float), np.asarray(resolutions, float)
    if y.size < 2:
        return []
    r = np.where(np.isfinite(r), r, np.inf)
    return classify(np.diff(y), r[:-1] + r[1:])


def counts_text(kinds: list[str], what: str) -> str:
    n = {k: kinds.count(k) for k in ("falls", "rises", "flat")}
    return (f"of {len(kinds)} steps of {what}, {n['falls']} fall, {n['rises']} rise and {n['flat']} are flat "
            "(within the numerical resolution)")
