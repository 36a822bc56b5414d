"""Sampled-signal helpers shared by Text S4's fits: time checks, interval integrals, smoothing.

Problems with the data raise :class:`DataError` (a ``ValueError``) with a message meant
for a person and ``signal`` naming which series is at fault (``"time"``, ``"pressure"``,
``"position"``), so the layer that read the file can point at the right column.
"""
from __future__ import annotations

import numpy as np


class DataError(ValueError):
    """A problem with measured data; ``signal`` is the series it concerns."""

    def __init__(self, message: str, signal: str = "time"):
        super().__init__(message)
        self.signal = signal


def check_time(t: np.ndarray, what: str = "time") -> np.ndarray:
    """``t`` as a float array; raises if it is not strictly increasing."""
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size == 0:
        raise DataError(f"{what}: no samples")
    d = np.diff(t)
    if np.any(d <= 0):
        i = int(np.flatnonzero(d <= 0)[0])
        raise DataError(f"{what} is not strictly increasing (sample {i + 2}: {t[i + 1]:.9g} s after {t[i]:.9g} s)")
    return t


def trapezoid_between(t: np.ndarray, y: np.ndarray, a: float, b: float) -> float:
    """∫_a^b y dt of the piecewise-linear interpolant of (t, y); a, b inside [t0, tN]."""
    if b <= a:
        return 0.0
    inside = (t > a) & (t < b)
    tt = np.concatenate([[a], t[inside], [b]])
    yy = np.concatenate([[np.interp(a, t, y)], y[inside], [np.interp(b, t, y)]])
    return float(np.trapezoid(yy, tt))


#: above this many multiply-adds (samples x window) the moving average is taken from running sums, in time
#: linear in the trace, instead of the direct sum: a million samples with a window of thousands would be
#: minutes. The two agree to about 1e-12 of the signal's size (a test holds them to it)
DIRECT_WORK = 5e7


def moving_average(y: np.ndarray, n: int) -> np.ndarray:
    """Centred moving average over ``n`` samples (edges use the samples available)."""
    if n <= 1:
        return np.asarray(y, dtype=float).copy()
    y = np.asarray(y, dtype=float)
    if float(n) * y.size <= DIRECT_WORK:
        k = np.ones(n)
        num = np.convolve(y, k, mode="same")
        den = np.convolve(np.ones_like(y), k, mode="same")
        return num / den
    # the same centred window as np.convolve(..., mode="same"): samples i - n//2 .. i - n//2 + n - 1
    lo = np.arange(y.size) - n // 2
    hi = np.minimum(lo + n, y.size)
    lo = np.maximum(lo, 0)
    c = np.concatenate([[0.0], np.cumsum(y - y.mean())])  # centred: running sums of deviations lose less
    return (c[hi] - c[lo]) / (hi - lo) + y.mean()


def samples_in(t: np.ndarray, window: float, name: str = "window") -> int:
    """How many samples of ``t`` (median spacing) span ``window`` seconds; at least 1.  A window longer than
    the trace is a DataError naming ``name`` and both lengths."""
    if window <= 0 or t.size < 2:
        return 1
    n = max(1, int(round(window / float(np.median(np.diff(t))))))
    if n > t.size:
        raise DataError(f"{name} of {window * 1e3:.4g} ms spans {n} samples, more than the whole trace "
                        f"({t.size} samples, {(t[-1] - t[0]) * 1e3:.4g} ms)")
    return n
