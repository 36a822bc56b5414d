"""The length per pixel s of eq. 51 from two labelled points a known distance apart (Text S6: the aquarium)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...params import quantity, text


def scale_from_points(p_a, p_b, known_length: float) -> dict:
    """Length per pixel from two points a known distance apart, one pair per frame (eq. 51's s).

    p_a, p_b (F, 2) pixels; known_length [m].  The scale is known_length over
    the mean pixel distance; its standard error from the spread over frames.
    """
    if not (np.isfinite(known_length) and known_length > 0):
        raise ValueError("the known length must be positive")
    d = np.hypot(*(np.asarray(p_b, float) - np.asarray(p_a, float)).T)
    d = np.atleast_1d(d)
    if np.any(d <= 0):
        raise ValueError("the two points coincide in a frame; they must be apart to give a scale")
    mean = float(d.mean())
    sd_mean = float(d.std(ddof=1) / np.sqrt(len(d))) if len(d) > 1 else float("nan")
    s = known_length / mean
    return {"scale": s, "stderr": s * sd_mean / mean, "distance_px": d, "mean_distance_px": mean}


@dataclass(frozen=True)
class ScaleParams:
    """Inputs of the scale of eq. 51 (SI)."""

    known_length: float = quantity("cm", "true distance between the two points (e.g. the aquarium's 30 cm)",
                                   positive=True)
    point_a: str = text("name of the first point in the labels file")
    point_b: str = text("name of the second point in the labels file")


@dataclass(frozen=True)
class ScaleResult:
    frames: np.ndarray          # (F,) frames that label both points
    distance_px: np.ndarray     # (F,) their distance in each frame
    frame_scale: np.ndarray     # (F,) known length / distance [m/px], one estimate per frame
    mean_distance_px: float
    scale: float                # [m/px]
    stderr: float               # [m/px], NaN from a single frame
    pixels_per_mm: float


def solve(p: ScaleParams, frames, p_a, p_b) -> ScaleResult:
    """Eq. 51's s from the pixel positions (F, 2) of ``point_a`` and ``point_b`` in each of ``frames``."""
    out = scale_from_points(p_a, p_b, p.known_length)
    return ScaleResult(np.asarray(frames), out["distance_px"], p.known_length / out["distance_px"],
                       out["mean_distance_px"], out["scale"], out["stderr"], 1e-3 / out["scale"])
