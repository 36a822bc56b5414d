"""Text S6 on a labelled video: the pose of every frame, per-point residuals and the pitch amplitude, as one
:func:`solve` of :class:`PoseParams` and :class:`PoseData`."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...params import choice, integer, quantity
from .amplitude import periodic_pitch_fit, pitch_amplitude_extremes
from .pose import PoseFit, fit_orientations
from .projection import image_vectors, project
from .uncertainty import STATUS


@dataclass(frozen=True)
class PoseParams:
    """Inputs of the Text S6 pose fit (SI; the scale in metres per pixel)."""

    scale: float = quantity("mm", "s of eq. 51: length per pixel (e.g. '0.05 mm'); the scale experiment measures it",
                            positive=True, symbol="s")
    view: str = choice("paper", "side", doc="paper: image u, v = rows 1-2 of R (eq. 49); side: u = x, v = -z")
    loss: str = choice("squares", "paper",
                       doc="squares: sum of squared distances; paper: eq. 49 as printed (unsquared)")
    centroid: str = choice("fitted", "labelled",
                           doc="fitted: the labelled centroid is one more noisy observation and its image position "
                               "is fitted too; labelled: x_c taken as exact (eq. 51 literally)")
    pixel_noise: float = quantity("1", "labelling noise per coordinate in pixels; 0 = estimate it from the residuals",
                                  min=0)
    frame_rate: float = quantity("Hz", "video frames per second (frame number / frame rate = time)", positive=True)
    flapping_frequency: float = quantity("Hz", "frequency of the periodic pitch fit (refined within ±15 %)",
                                         positive=True)
    spread_starts: int = integer("spread starting rotations besides the closed-form one and its mirror", min=0,
                                 max=24)
    ambiguity_chi2: float = quantity("1", "a different minimum within this Δχ² of the best makes a frame "
                                     "'ambiguous'", positive=True)
    min_periodic_frames: int = integer("fewest usable frames for the periodic pitch fit", min=5)


@dataclass(frozen=True)
class PoseData:
    """Checked labels: frame numbers (F,), labelled centroid (F, 2) and reference points (F, n, 2) in pixels
    (NaN where unlabelled), and the body-frame points (n, 3) [m] named ``names``."""

    frames: np.ndarray
    centroid_px: np.ndarray
    pixels: np.ndarray
    body_points: np.ndarray
    names: tuple[str, ...]


@dataclass(frozen=True)
class PoseResult:
    fit: PoseFit
    time: np.ndarray              # (F,) [s]
    centroid_fit_px: np.ndarray   # (F, 2) fitted image position of the centroid
    model_px: np.ndarray          # (F, n, 2) fitted model projected into the image (NaN when degenerate)
    point_frames: np.ndarray      # (n,) usable frames that label each point
    point_rms_px: np.ndarray      # (n,) rms residual of each point over them
    counts: dict                  # frames per status
    median_rms_px: float          # over frames that are not degenerate
    noise_px: float               # label noise used for the ambiguity test
    extremes: dict | None         # pitch_amplitude_extremes over ok frames (indices into them), if ≥ 2
    periodic: dict | None         # periodic_pitch_fit over ok frames, if ≥ min_periodic_frames
    extreme_frames: tuple[int, ...]  # frame indices (into frames) of the extremes, or (0,) without them

    @property
    def ok(self) -> np.ndarray:
        return self.fit.status == "ok"

    @property
    def pitch_amplitude(self) -> float:
        """The periodic fit's amplitude when there are enough frames, else the extreme-frame method's."""
        if self.periodic:
            return self.periodic["amplitude"]
        return self.extremes["amplitude"] if self.extremes else float("nan")


def solve(p: PoseParams, data: PoseData, *, spread: str = "flagged") -> PoseResult:
    """Eqs. 49-51 for every frame, the per-point residuals and both pitch amplitudes (see ``fit_orientations``
    for ``spread``)."""
    S, px, cen, scale = data.body_points, data.pixels, data.centroid_px, float(p.scale)
    r = image_vectors(px, cen, scale)
    noise = None if p.pixel_noise == 0 else p.pixel_noise * scale
    fit = fit_orientations(S, r, view=p.view, loss=p.loss, noise=noise, centroid=p.centroid,
                           n_spread=int(p.spread_starts), ambiguity_chi2=float(p.ambiguity_chi2), spread=spread)
    t = data.frames / p.frame_rate
    # per-point residuals: a mislabelled point stands out here
    pred = project(np.nan_to_num(fit.angles), S, p.view) + fit.offset[:, None, :]
    e2 = np.sum((pred - r) ** 2, -1)
    okf = fit.status != "degenerate"
    lab = np.isfinite(px[..., 0]) & okf[:, None]
    e2 = np.where(lab, e2, np.nan)
    point_rms = np.sqrt(np.sum(np.where(lab, e2, 0.0), axis=0) / np.maximum(lab.sum(0), 1)) / scale
    model_px = np.where(np.isfinite(fit.angles).all(1)[:, None, None], pred / scale + cen[:, None, :], np.nan)
    ok = fit.status == "ok"
    ext = per = None
    if ok.sum() >= 2:
        ext = pitch_amplitude_extremes(fit.angles[ok, 1], fit.stderr[ok, 1])
    if ok.sum() >= int(p.min_periodic_frames):
        per = periodic_pitch_fit(t[ok], fit.angles[ok, 1], p.flapping_frequency, stderr=fit.stderr[ok, 1])
    fo = np.flatnonzero(ok)
    pick = (0,) if ext is None else (int(fo[ext["i_max"]]), int(fo[ext["i_min"]]))
    return PoseResult(
        fit=fit, time=t, centroid_fit_px=cen + fit.offset / scale, model_px=model_px, point_frames=lab.sum(0),
        point_rms_px=point_rms, counts={s: int(np.sum(fit.status == s)) for s in STATUS},
        median_rms_px=float(np.median(fit.rms_residual[okf] / scale)) if okf.any() else np.nan,
        noise_px=fit.noise / scale, extremes=ext, periodic=per, extreme_frames=pick)
