"""numba's ``njit`` when numba is installed, else a decorator that leaves the function as plain Python.

The compiled kernels of Text S5 and of eq. 62 are written so that the same source runs either way;
``available()`` says which one runs.
"""
from __future__ import annotations

try:  # pragma: no cover - depends on the installation
    from numba import njit

    _HAVE_NUMBA = True
except ImportError:  # pragma: no cover
    _HAVE_NUMBA = False

    def njit(*a, **k):
        def deco(f):
            return f
        return deco(a[0]) if a and callable(a[0]) else deco


def available() -> bool:
    return _HAVE_NUMBA
