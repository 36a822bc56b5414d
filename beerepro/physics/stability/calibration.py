"""Text S7.2: the factor of three between the pitch amplitudes at 5 and 10 Hz, searched for.

The paper states neither R, R' nor α0 of eq. 62.  :func:`calibrate_ratio` searches a box of
plausible values for the steady amplitude ratio amp(f_low)/amp(f_high) = target, and
:func:`stroke_exponent_for_ratio` finds how fast a stroke amplitude α0 ∝ f^−p would have to
fall with frequency to give it.  SI units.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from .eq62 import MODEL_FIELDS, PitchModel, steady_state


@dataclass(frozen=True)
class Wing:
    """The unstated wing terms of eq. 62 (SI): R (m), R' (m), α0 (rad) — or a number per term."""

    wing_span: float
    mean_chord: float
    stroke_amplitude: float


WING_FIELDS = tuple(f.name for f in dataclasses.fields(Wing))


@dataclass(frozen=True)
class WingBox:
    """The plausible box searched: each wing term from ``low`` to ``high``."""

    low: Wing
    high: Wing


@dataclass(frozen=True)
class CalibrationGrid:
    """Every searched point (flat arrays): R (m), R' (m), α0 (rad) and the steady ratio (NaN: no orbit)."""

    wing_span: np.ndarray
    mean_chord: np.ndarray
    stroke_amplitude: np.ndarray
    ratio: np.ndarray


@dataclass
class Calibration:
    """Result of the search for (R, R', α0) reproducing a target amplitude ratio."""

    target: float
    found: bool
    best: Wing                # the wing of the closest ratio
    best_ratio: float
    ratio_range: tuple        # (min, max) ratio over the searched box
    grid: CalibrationGrid
    sensitivity: Wing         # d ln(ratio) / d ln(x) at the nominal point, per wing term
    nominal_ratio: float


def amplitude_ratio(base: PitchModel, f_low: float, f_high: float, *, stroke_low=None, stroke_high=None,
                    n_steps: int = 200, **over) -> np.ndarray:
    """Steady pitch amplitude at ``f_low`` over that at ``f_high`` for arrays of overrides.

    ``base`` is a scalar :class:`PitchModel` (or extends it); ``over`` maps its field names to
    arrays (broadcast together); ``stroke_low``/``stroke_high`` replace the stroke amplitude at each
    frequency (for the torque-limited reading).  Returns the ratio (NaN where either orbit is not
    ``periodic``).
    """
    unknown = set(over) - set(MODEL_FIELDS)
    if unknown:
        raise TypeError(f"not a coefficient of eq. 62: {', '.join(sorted(unknown))}")
    arrs = np.broadcast_arrays(*[np.atleast_1d(np.asarray(v, float)) for v in over.values()]) if over else []
    shape = arrs[0].shape if arrs else (1,)
    cols = {k: np.full(shape, float(getattr(base, k))) for k in MODEL_FIELDS}
    for k, v in zip(over, arrs):
        cols[k] = np.array(v, float)
    lo, hi = dict(cols), dict(cols)
    lo["frequency"] = np.full(shape, float(f_low))
    hi["frequency"] = np.full(shape, float(f_high))
    if stroke_low is not None:
        lo["stroke_amplitude"] = np.broadcast_to(stroke_low, shape).astype(float)
    if stroke_high is not None:
        hi["stroke_amplitude"] = np.broadcast_to(stroke_high, shape).astype(float)
    both = {k: np.concatenate([lo[k].ravel(), hi[k].ravel()]) for k in MODEL_FIELDS}
    ss = steady_state(PitchModel(**both), n_steps=n_steps)
    n = int(np.prod(shape))
    ok = (ss.status[:n] == "periodic") & (ss.status[n:] == "periodic")
    ratio = np.where(ok, ss.amplitude[:n] / np.where(ok, ss.amplitude[n:], 1.0), np.nan)
    return ratio.reshape(shape)


def calibrate_ratio(base: PitchModel, box: WingBox, *, target: float = 3.0, f_low: float = 5.0,
                    f_high: float = 10.0, n: int = 9, rel_tol: float = 0.05, n_steps: int = 200) -> Calibration:
    """Search ``box`` of (wing_span, mean_chord, stroke_amplitude) for a steady amplitude ratio
    amp(f_low)/amp(f_high) equal to ``target``.

    Eq. 62 contains R and α0 only through R α0 (with R' apart), so the search runs over
    (R α0, R') on an n × n log grid; each product is mapped back to an (R, α0) inside its
    ranges.  ``found`` when the closest ratio is within ``rel_tol`` of the target.
    Sensitivities are central differences (±5 %) of ln ratio at the nominal ``base``.
    """
    r0, r1 = box.low.wing_span, box.high.wing_span
    c0, c1 = box.low.mean_chord, box.high.mean_chord
    a0, a1 = box.low.stroke_amplitude, box.high.stroke_amplitude
    prod = np.geomspace(r0 * a0, r1 * a1, n)
    chord = np.geomspace(c0, c1, n)
    P, C = np.meshgrid(prod, chord, indexing="ij")
    # split R α0 = P: prefer the nominal R, clipped into its range
    R = np.clip(np.full_like(P, base.wing_span), np.maximum(r0, P / a1), np.minimum(r1, P / a0))
    A = P / R
    ratio = amplitude_ratio(base, f_low, f_high, wing_span=R, mean_chord=C, stroke_amplitude=A, n_steps=n_steps)
    err = np.abs(np.log(np.where(np.isfinite(ratio), ratio, np.inf) / target))
    i = np.unravel_index(np.nanargmin(err), err.shape) if np.isfinite(err).any() else (0, 0)
    best = Wing(float(R[i]), float(C[i]), float(A[i]))
    over = {k: np.array([getattr(base, k)] * (2 * len(WING_FIELDS) + 1), float) for k in WING_FIELDS}
    for j, k in enumerate(WING_FIELDS):
        over[k][1 + 2 * j] *= 1.05
        over[k][2 + 2 * j] /= 1.05
    rs = amplitude_ratio(base, f_low, f_high, n_steps=n_steps, **over)
    sens = Wing(*[float((math.log(rs[1 + 2 * j]) - math.log(rs[2 + 2 * j])) / (2 * math.log(1.05)))
                  for j in range(len(WING_FIELDS))])
    fin = ratio[np.isfinite(ratio)]
    best_ratio = float(ratio[i]) if np.isfinite(ratio[i]) else float("nan")
    return Calibration(target, bool(np.isfinite(best_ratio) and abs(best_ratio / target - 1) <= rel_tol), best,
                       best_ratio, (float(fin.min()), float(fin.max())) if fin.size else (math.nan, math.nan),
                       CalibrationGrid(R.ravel(), C.ravel(), A.ravel(), ratio.ravel()), sens, float(rs[0]))


def stroke_exponent_for_ratio(base: PitchModel, target: float, f_low: float, f_high: float, *, n_steps: int = 200,
                              p_max: float = 4.0, rtol: float = 1e-4, max_iter: int = 8) -> float:
    """Exponent p of a stroke amplitude α0 ∝ f^−p (α0 at ``f_high`` = base value) that makes the
    steady amplitude ratio amp(f_low)/amp(f_high) equal ``target`` (NaN when there is none with a
    periodic orbit, a stroke up to 180° and p ≤ ``p_max``).

    p = 1 is a fixed torque against quadratic drag, p = 2 a fixed force on an inertia-dominated
    stroke.  The amplitude is close to proportional to α0, so a fixed-point iteration
    p ← p + ln(target / ratio) / ln(f_high / f_low) converges in a few steps.
    """
    a_hi = float(base.stroke_amplitude)
    lf = math.log(f_high / f_low)
    p_cap = min(p_max, math.log(math.pi / a_hi) / lf) if a_hi < math.pi else 0.0
    p = min(math.log(target) / lf, p_cap)
    for _ in range(max_iter):
        r = float(amplitude_ratio(base, f_low, f_high, stroke_low=a_hi * (f_high / f_low) ** p, stroke_high=a_hi,
                                  n_steps=n_steps)[0])
        if not math.isfinite(r) or r <= 0:
            return float("nan")
        if abs(r / target - 1) < rtol:
            return p
        p_new = p + math.log(target / r) / lf
        if p_new > p_cap + 1e-12 and p >= p_cap - 1e-12:
            return float("nan")
        p = min(p_new, p_cap)
    return float("nan")
