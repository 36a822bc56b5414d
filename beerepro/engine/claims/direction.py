"""Whether a computed quantity rises, falls or is flat: the rule a direction or monotonicity claim rests on.

A change counts only when it is settled by everything that could move it:

- **resolution**: its size is beyond the numerical error of the numbers it is the difference of (a NaN
  error, or a NaN change, settles nothing);
- **assumptions**: it has the same sign at every corner of the box of plausible values of the unstated
  inputs (a corner where the quantity could not be computed, NaN, settles nothing);
- **visibility**: the whole change is at least a given share of the quantity's level, so that a reader of
  the figure could see it.

Anything else is ``flat``: it supports neither the claim nor its negation.  Any analysis can use this for
any series: it knows numbers, never what they are.  The analysis turns a decision into the yes/no value a
claim's ``computed:`` names, and the claim compares it with the paper's.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

FALLS, RISES, FLAT = "falls", "rises", "flat"
KINDS = (FALLS, RISES, FLAT)


def steps(diffs, thresholds) -> list[str]:
    """Each difference ``falls`` or ``rises`` when its size is beyond its threshold, else ``flat`` (NaN is flat)."""
    return [FLAT if not abs(d) > t else (FALLS if d < 0 else RISES) for d, t in zip(diffs, thresholds)]


def over_box(diffs, thresholds, corner_diffs) -> list[str]:
    """:func:`steps`, where a fall or a rise stands only if the same difference has its sign at every corner
    of the plausible box (row i of ``corner_diffs`` for difference i); else it is ``flat``."""
    out = []
    for d, t, dc in zip(diffs, thresholds, np.atleast_2d(corner_diffs)):
        kind = steps([d], [t])[0]
        if (kind == FALLS and not np.all(dc < 0)) or (kind == RISES and not np.all(dc > 0)):
            kind = FLAT
        out.append(kind)
    return out


def visible(change: float, level: float, share: float) -> bool:
    """A ``change`` of a quantity at ``level`` is one a reader could see: at least ``share`` of |level|."""
    return math.isfinite(change) and math.isfinite(level) and abs(change) >= share * abs(level)


#: why a change is flat: within the numerical error, corners of the box disagreeing, too small to see
WITHIN_RESOLUTION, CORNERS_DISAGREE, NOT_VISIBLE = "resolution", "corners", "not visible"


@dataclass(frozen=True)
class Change:
    """The direction of one difference (between two points of a curve)."""

    kind: str   # falls, rises or flat
    why: str    # for a flat one: WITHIN_RESOLUTION, CORNERS_DISAGREE or NOT_VISIBLE; "" otherwise


def change(diff: float, threshold: float, corner_diffs, level: float, share: float) -> Change:
    """The direction of ``diff`` (numerical error ``threshold``, the same difference at each box corner
    ``corner_diffs``) on a curve at ``level``, where a change shows from ``share`` of the level."""
    kind = over_box([diff], [threshold], [corner_diffs])[0]
    if kind == FLAT:
        return Change(FLAT, WITHIN_RESOLUTION if not abs(diff) > threshold else CORNERS_DISAGREE)
    if not visible(diff, level, share):
        return Change(FLAT, NOT_VISIBLE)
    return Change(kind, "")


@dataclass(frozen=True)
class Trend:
    """A curve's intervals, each judged by :func:`over_box`, and its whole change against its level."""

    kinds: list[str]          # one per interval
    within_resolution: int    # the flat intervals whose size is within their numerical error
    total: float              # last value - first value (NaN without values)
    level: float              # the mean value (NaN without values)
    seen: bool                # the whole change is visible (:func:`visible`)

    def count(self, kind: str) -> int:
        return self.kinds.count(kind)

    def monotonic(self, kind: str, *, complete: bool = True) -> bool:
        """Every interval goes ``kind`` (falls or rises), by a visible whole change; ``complete``: the
        curve has every point it should (a curve with a point missing settles nothing)."""
        return complete and all(k == kind for k in self.kinds) and self.seen


def trend(values, resolutions, corner_values, share: float) -> Trend:
    """The intervals of the curve ``values`` (numerical error ``resolutions`` per point; an interval's
    threshold is the sum of its two ends'), with ``corner_values`` (points x corners) the same curve at each
    corner of the plausible box; a whole change shows from ``share`` of the curve's mean level."""
    y, r = np.asarray(values, dtype=float), np.asarray(resolutions, dtype=float)
    thresholds = r[:-1] + r[1:]
    diffs = np.diff(y)
    kinds = over_box(diffs, thresholds, np.diff(np.asarray(corner_values, dtype=float), axis=0))
    noise = sum(not abs(d) > t for d, t in zip(diffs, thresholds))
    total = y[-1] - y[0] if y.size else math.nan  # a numpy float: a share of a zero level is inf, not an error
    level = float(np.mean(y)) if y.size else math.nan
    return Trend(kinds, noise, total, level, visible(total, level, share))
