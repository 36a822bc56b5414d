"""The pitch amplitude of a tracked sequence (Text S6, Fig. S2 B): the paper's two extreme frames, and a
periodic fit that uses every frame."""
from __future__ import annotations

import numpy as np


def pitch_amplitude_extremes(pitch, stderr) -> dict:
    """The paper's method (Text S6): the two frames of extreme pitch; amplitude = half their difference.

    pitch, stderr [rad] over usable frames.  Returns indices, amplitude and its
    standard error (the two frames' errors added in quadrature, halved).
    """
    pitch = np.asarray(pitch, float)
    stderr = np.asarray(stderr, float)
    ok = np.isfinite(pitch)
    if ok.sum() < 2:
        raise ValueError("need at least two frames with a pitch to take an amplitude")
    idx = np.flatnonzero(ok)
    i_max = int(idx[np.argmax(pitch[ok])])
    i_min = int(idx[np.argmin(pitch[ok])])
    amp = 0.5 * (pitch[i_max] - pitch[i_min])
    se = 0.5 * float(np.hypot(stderr[i_max], stderr[i_min]))
    return {"i_max": i_max, "i_min": i_min, "amplitude": float(amp), "stderr": se,
            "pitch_max": float(pitch[i_max]), "pitch_min": float(pitch[i_min])}


def periodic_pitch_fit(t, pitch, frequency: float, stderr=None, refine: bool = True) -> dict:
    """Fit θ(t) = θ0 + a cos ωt + b sin ωt by weighted least squares; amplitude √(a² + b²).

    Half the peak-to-peak of the fitted sinusoid: less biased by labelling
    noise than the two extreme frames.  With ``refine`` the frequency is
    refined by a grid scan within ±15 % of ``frequency`` [Hz] (best weighted
    residual).  Standard error of the amplitude by the delta method from the
    least-squares covariance scaled by the residual.
    """
    t = np.asarray(t, float)
    y = np.asarray(pitch, float)
    ok = np.isfinite(t) & np.isfinite(y)
    w = np.ones_like(y) if stderr is None else 1.0 / np.maximum(np.asarray(stderr, float), 1e-12) ** 2
    ok &= np.isfinite(w)
    t, y, w = t[ok], y[ok], w[ok]
    if len(t) < 5:
        raise ValueError("need at least 5 frames for a periodic fit")

    def solve(freq):
        om = 2 * np.pi * freq
        X = np.column_stack([np.ones_like(t), np.cos(om * t), np.sin(om * t)])
        sw = np.sqrt(w)
        beta, *_ = np.linalg.lstsq(X * sw[:, None], y * sw, rcond=None)
        res = y - X @ beta
        return float(np.sum(w * res ** 2)), beta, X, res

    f = float(frequency)
    if refine:
        grid = np.linspace(0.85 * f, 1.15 * f, 301)
        f = float(grid[int(np.argmin([solve(g)[0] for g in grid]))])
    chi2, beta, X, res = solve(f)
    dof = len(t) - 3
    cov = np.linalg.inv((X * w[:, None]).T @ X) * (chi2 / dof if dof > 0 else np.nan)
    a, b = beta[1], beta[2]
    amp = float(np.hypot(a, b))
    gvec = np.array([0.0, a / amp, b / amp]) if amp > 0 else np.array([0.0, 1.0, 0.0])
    se = float(np.sqrt(gvec @ cov @ gvec))
    return {"amplitude": amp, "stderr": se, "mean": float(beta[0]), "mean_stderr": float(np.sqrt(cov[0, 0])),
            "frequency": f, "phase": float(np.arctan2(-b, a)), "rms_residual": float(np.sqrt(np.mean(res ** 2))),
            "n": int(len(t))}
