"""Compiled kernels of the Text S5 model, part 3: the step of scipy's RK45 (Dormand-Prince 5(4)).

The step only: step-size control, sampling and the tip-over event are the driver's
(``kernel_integrate.integrate``).  Import through ``kernels`` (which places numba's cache by a hash of
every kernel source file).
"""
from __future__ import annotations

import os

import numpy as np

from .._numba import njit
from .kernel_loads import rhs

ERROR_ORDER = 4   # order of the embedded solution whose difference is the error estimate
FAC_MAX = 10.0    # the largest step growth (scipy's MAX_FACTOR)


def _scipy_tableau():
    from scipy.integrate._ivp.rk import RK45  # function-local for start-up time: scipy.integrate costs ~0.4 s

    return tuple(np.ascontiguousarray(m, float) for m in (RK45.A, RK45.B, RK45.C, RK45.E, RK45.P))


def _stored_tableau_path() -> str:
    """Where scipy's tableau is kept between processes: beside numba's cache (NUMBA_CACHE_DIR, else the
    package's ``__pycache__``), named by the installed scipy's version, whose tableau it is."""
    from importlib.metadata import version  # function-local for start-up time

    root = os.environ.get("NUMBA_CACHE_DIR") or os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                             "__pycache__")
    return os.path.join(root, f"rk45-tableau-scipy-{version('scipy')}.npz")


def tableau():
    """scipy's RK45 (Dormand-Prince 5(4)) coefficients: A, B, C, E, P (dense output).

    They are read from scipy (so the compiled step is scipy's to the bit) once per scipy version, and then
    from a copy kept beside numba's cache: importing scipy.integrate for five small arrays was a third of
    a short run's start-up. A copy that cannot be written or read is no error: scipy is asked again."""
    path = _stored_tableau_path()
    try:
        with np.load(path) as z:
            return tuple(np.ascontiguousarray(z[k], float) for k in _TABLEAU_KEYS)
    except (OSError, KeyError, ValueError):
        pass
    arrays = _scipy_tableau()
    try:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        tmp = f"{path}.tmp-{os.getpid()}.npz"
        np.savez(tmp, **dict(zip(_TABLEAU_KEYS, arrays)))
        os.replace(tmp, path)  # whole or not at all, for a process reading it at the same time
    except OSError:
        pass
    return arrays


_TABLEAU_KEYS = ("A", "B", "C", "E", "P")


@njit(cache=True)
def step(t, y, f, hh, K, c, rs, chords, M6, TA, TB, TC, TE):
    """One Dormand-Prince step of size ``hh`` from (t, y) with f = f(t, y): (y_new, error estimate, f(t + hh,
    y_new)); the seven stage derivatives are left in K (7, n) for :func:`dense`.  Six right-hand sides."""
    n = y.size
    K[0] = f
    for s in range(1, 6):
        dy = np.zeros(n)
        for j in range(s):
            dy += TA[s, j] * K[j]
        K[s] = rhs(t + TC[s] * hh, y + hh * dy, c, rs, chords, M6)
    y_new = y.copy()
    for j in range(6):
        y_new += hh * TB[j] * K[j]
    f_new = rhs(t + hh, y_new, c, rs, chords, M6)
    K[6] = f_new
    err = np.zeros(n)
    for j in range(7):
        err += K[j] * TE[j]
    err *= hh
    return y_new, err, f_new


@njit(cache=True)
def dense(yo, K, P, h, x):
    """The dense output at t + x h of the step whose stages are K (scipy's RkDenseOutput)."""
    n = yo.size
    out = yo.copy()
    for i in range(n):
        s = 0.0
        xp = x
        for j in range(P.shape[1]):
            q = 0.0
            for st in range(K.shape[0]):
                q += K[st, i] * P[st, j]
            s += q * xp
            xp *= x
        out[i] += h * s
    return out
