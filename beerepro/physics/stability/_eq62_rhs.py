"""The right-hand side of eq. 62 and its partial derivatives, written once for both integration routes.

    θ̈ = -(A1 |x| x + A2 |θ̇| θ̇ + F_b,b l sin θ + τ_o) / A0,   x = R α̇ + R' θ̇ = R α0 ω cos ωt + R' θ̇

Plain Python on numpy operations, so the same source serves two routes: :class:`.eq62.Eq62Kernel` calls
these functions with arrays (one entry per point, the numpy route), and ``_eq62_rk4`` compiles them with
numba for one point's floats (the compiled route).  Both routes then run the same operations in the same
order, which is what lets ``tests/physics/test_stability.py`` ask them to agree bit for bit.  Nothing here
imports numba.  The coefficients arrive as eq62's kernel holds them: ``invA0`` = 1/A0, ``Fl`` = F_b,b l,
``Ra0w`` = R α0 ω, ``Rp`` = R'; ``cs`` is cos ωt.
"""
from __future__ import annotations

import numpy as np


def acceleration(A1, A2, invA0, Fl, tau, Ra0w, Rp, th, om, cs):
    """(θ̈, |x|, |θ̇|) of eq. 62 at pitch ``th``, pitch rate ``om`` and drive ``cs`` = cos ωt; the two
    magnitudes are what :func:`jacobian` needs at the same state."""
    x = Ra0w * cs + Rp * om  # wing chord speed R α̇ + R' θ̇ (eq. 60)
    ax = np.abs(x)
    aw = np.abs(om)
    a = -(A1 * ax * x + A2 * aw * om + Fl * np.sin(th) + tau) * invA0
    return a, ax, aw


def jacobian(A1, A2, invA0, Fl, Rp, th, ax, aw):
    """(∂θ̈/∂θ, ∂θ̈/∂θ̇) of eq. 62 at ``th``, with ``ax`` = |x| and ``aw`` = |θ̇| from :func:`acceleration`."""
    return -Fl * np.cos(th) * invA0, -(2 * A1 * ax * Rp + 2 * A2 * aw) * invA0
