"""Text S7.1, eqs. 57–58: free fall with ż = −g t, in closed form, and the printed eq. 58 tested.

Eq. 57:  θ̈ + a θ̇ + b t² θ = 0  (ż = −g t: a = α2/I, b = c1 g² r / I)

Closed form (derived here, see docs/stability.md).  With θ = e^{−a t/2} u the damping
drops out, u'' + (b t² − a²/4) u = 0; with u = e^{−iω t²/2} w(s), ω = √b, s = iω t², w obeys
Kummer's equation s w'' + (½ − s) w' − κ w = 0 with κ = ¼ − i a²/(16 ω).  Hence

    θ(t) = e^{−a t/2 − i√b t²/2} [ C1 M(¼ − i a²/(16√b), ½, i√b t²)
                                 + C2 t M(¾ − i a²/(16√b), 3/2, i√b t²) ]

Both basis functions are real (Kummer's transformation M(κ, β, s) = e^s M(β−κ, β, −s)
maps each onto its complex conjugate), and θ(0) = C1, θ̇(0) = C2 − a C1/2.  SI units.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np


def eq57_coefficients(inertia: float, alpha2: float, drag_coefficient: float, gravity: float,
                      moment_arm: float) -> tuple[float, float]:
    """a = α2 / I (1/s) and b = c1 g² r / I (1/s⁴) of eq. 57."""
    return alpha2 / inertia, drag_coefficient * gravity ** 2 * moment_arm / inertia


def eq57_kummer_parameters(a: float, b: float) -> tuple[complex, complex]:
    """First Kummer parameters of the two basis solutions: (¼ − iκ, ¾ − iκ), κ = a²/(16√b)."""
    k = a * a / (16 * math.sqrt(b))
    return complex(0.25, -k), complex(0.75, -k)


def eq57_basis(t: float, a: float, b: float, *, dps: int = 30) -> tuple[float, float, float]:
    """The two real basis solutions (y1, y2) of eq. 57 at time ``t`` (derived closed form),
    and the size of their imaginary parts (≈ 0: a check that both are real).

    y1(0) = 1, y1'(0) = −a/2;  y2(0) = 0, y2'(0) = 1.
    """
    import mpmath as mp

    with mp.workdps(dps):
        tt = mp.mpf(t)
        sb = mp.sqrt(mp.mpf(b))
        k1, k2 = eq57_kummer_parameters(a, b)
        s = 1j * sb * tt ** 2
        pref = mp.exp(-mp.mpf(a) * tt / 2 - s / 2)
        y1 = pref * mp.hyp1f1(mp.mpc(k1), mp.mpf(1) / 2, s)
        y2 = pref * tt * mp.hyp1f1(mp.mpc(k2), mp.mpf(3) / 2, s)
        return float(mp.re(y1)), float(mp.re(y2)), float(abs(mp.im(y1)) + abs(mp.im(y2)))


def eq57_closed_form(t, a: float, b: float, theta0: float, thetadot0: float, *, dps: int = 30) -> np.ndarray:
    """θ(t) of eq. 57 from the closed form, with C1 = θ0, C2 = θ̇0 + a θ0/2 (rad)."""
    c1, c2 = theta0, thetadot0 + 0.5 * a * theta0
    out = []
    for ti in np.atleast_1d(np.asarray(t, dtype=float)):
        y1, y2, _ = eq57_basis(float(ti), a, b, dps=dps)
        out.append(c1 * y1 + c2 * y2)
    return np.array(out)


def eq57_numeric(t, a: float, b: float, theta0: float, thetadot0: float, *, rtol=1e-12) -> np.ndarray:
    """θ(t) of eq. 57 by numerical integration (DOP853)."""
    from scipy.integrate import solve_ivp

    t = np.asarray(t, dtype=float)
    sol = solve_ivp(lambda tt, y: [y[1], -a * y[1] - b * tt * tt * y[0]], (0.0, t[-1]), [theta0, thetadot0],
                    t_eval=t, method="DOP853", rtol=rtol, atol=1e-15 * max(1.0, abs(theta0) + abs(thetadot0)))
    if not sol.success:  # pragma: no cover
        raise RuntimeError(sol.message)
    return sol.y[0]


def eq58_variant(a: float, b: float, which: str, *, fix: frozenset = frozenset()):
    """A callable θ(t) (mpmath) for one basis solution of eq. 57, with selected printed
    (eq. 58) elements swapped in, to test each element of the printed form separately.

    ``which``: ``"y1"`` or ``"y2"``.  ``fix`` holds the printed elements to use:
      ``exponent``  e^{−½ t (a + i√(b t))} instead of e^{−a t/2 − i√b t²/2}
      ``argument``  1F1(…, i√(b t)) instead of 1F1(…, i√b t²)
      ``sign``      +i a²/(16√b) in the second function's first parameter
      ``second``    second parameter 3/4 instead of 3/2 in the second function
      ``factor``    no factor t before the second function
    """
    import mpmath as mp

    k = mp.mpf(a) ** 2 / (16 * mp.sqrt(b))

    def theta(t):
        t = mp.mpf(t) if not isinstance(t, mp.mpf) else t
        sb = mp.sqrt(b)
        if "exponent" in fix:
            ex = -0.5 * t * (a + 1j * mp.sqrt(b * t))
        else:
            ex = -a * t / 2 - 1j * sb * t ** 2 / 2
        arg = 1j * mp.sqrt(b * t) if "argument" in fix else 1j * sb * t ** 2
        if which == "y1":
            f = mp.hyp1f1(mp.mpf(1) / 4 - 1j * k, mp.mpf(1) / 2, arg)
        else:
            p1 = mp.mpf(3) / 4 + (1j * k if "sign" in fix else -1j * k)
            p2 = mp.mpf(3) / 4 if "second" in fix else mp.mpf(3) / 2
            f = mp.hyp1f1(p1, p2, arg) * (1 if "factor" in fix else t)
        return mp.exp(ex) * f

    return theta


def eq57_residual(theta_fn, a: float, b: float, t_grid, *, dps: int = 30) -> float:
    """Relative residual of eq. 57 for a candidate θ(t) (a complex mpmath callable).

    max_t |θ'' + a θ' + b t² θ| / max_t (|θ''| + |a θ'| + |b t² θ|): ≈ 0 for a solution.
    Both real and imaginary parts count (a real ODE's solutions stay solutions in each).
    """
    import mpmath as mp

    num, den = 0.0, 0.0
    with mp.workdps(dps):
        for t in t_grid:
            tt = mp.mpf(float(t))
            d0 = theta_fn(tt)
            d1 = mp.diff(theta_fn, tt, 1)
            d2 = mp.diff(theta_fn, tt, 2)
            r = d2 + a * d1 + b * tt ** 2 * d0
            num = max(num, float(abs(r)))
            den = max(den, float(abs(d2) + abs(a * d1) + abs(b * tt ** 2 * d0)))
    return num / den if den > 0 else float("inf")


# --------------------------------------------------------------------- eq. 58 as printed, element by element

#: the printed elements of eq. 58 tested one at a time: (key, basis solution, printed, derived)
PRINTED_ELEMENTS = (
    ("exponent", "y1", "e^{-0.5 t (a + i sqrt(b t))}", "e^{-a t/2 - i sqrt(b) t^2/2}"),
    ("argument", "y1", "1F1(..., i sqrt(b t))", "1F1(..., i sqrt(b) t^2)"),
    ("sign", "y2", "1F1(3/4 + i a^2/(16 sqrt b), ...)", "1F1(3/4 - i a^2/(16 sqrt b), ...)"),
    ("second", "y2", "1F1(..., 3/4, ...)", "1F1(..., 3/2, ...)"),
    ("factor", "y2", "C2 1F1(...)", "C2 t 1F1(...)"),
)

#: a relative residual below this counts as solving eq. 57
SOLVES_BELOW = 1e-6


@dataclass(frozen=True)
class PrintedElement:
    key: str
    basis_solution: str       # "y1" or "y2"
    printed: str
    derived: str
    residual_printed: float   # eq. 57 residual with this printed element swapped in
    residual_derived: float   # the derived basis solution's own residual

    @property
    def solves(self) -> bool:
        return self.residual_printed < SOLVES_BELOW


@dataclass(frozen=True)
class Eq58Check:
    elements: tuple[PrintedElement, ...]
    residual_as_printed: float   # every printed element at once (second basis solution)
    residual_derived: float      # the worse of the two derived basis solutions

    @property
    def as_printed_solves(self) -> bool:
        return self.residual_as_printed < SOLVES_BELOW

    @property
    def derived_solves(self) -> bool:
        return self.residual_derived < SOLVES_BELOW


def check_eq58(a: float = 1.0, b: float = 4.0, t_grid=None) -> Eq58Check:
    """Swap each printed element of eq. 58 into the derived solution alone, and all at once, and take
    the eq. 57 residual.  The default (a, b) = (1, 4) is a scale-free test problem (any a, b > 0 shows the same).
    The check depends on its arguments alone, so a repeat on the default grid is looked up (the result is frozen)."""
    if t_grid is None:
        return _check_eq58_default(float(a), float(b))
    return _check_eq58(a, b, t_grid)


@functools.lru_cache(maxsize=8)
def _check_eq58_default(a: float, b: float) -> Eq58Check:
    return _check_eq58(a, b, np.linspace(0.3, 3.0, 7))


def _check_eq58(a: float, b: float, grid) -> Eq58Check:
    base = {w: eq57_residual(eq58_variant(a, b, w), a, b, grid) for w in ("y1", "y2")}
    elements = tuple(
        PrintedElement(key, which, printed, derived,
                       eq57_residual(eq58_variant(a, b, which, fix=frozenset({key})), a, b, grid), base[which])
        for key, which, printed, derived in PRINTED_ELEMENTS)
    allp = eq57_residual(eq58_variant(a, b, "y2", fix=frozenset(k for k, *_ in PRINTED_ELEMENTS)), a, b, grid)
    return Eq58Check(elements, allp, max(base["y1"], base["y2"]))
