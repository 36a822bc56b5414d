"""Text S7.2, eqs. 59–62: the simplified pitch model under water and its periodic response.

Eq. 62:  A0 θ̈ + A1 |x| x + A2 |θ̇| θ̇ + F_bb l sin θ + τ_o = 0,
         x = R α̇ + R' θ̇,  α = α0 sin(2π f t)  (eq. 61)

:class:`PitchModel` holds the coefficients (a float or an array per point), :class:`Eq62Kernel`
is θ̈ and its derivatives for the shooting solver of :mod:`.shooting`, which finds the
periodic orbit.  SI units: angles in rad, rates in rad/s, torques in N·m.
"""
from __future__ import annotations

import contextlib
import dataclasses
import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ...params import integer, quantity
from beerepro.physics.held_signals import HeldSignals as _HeldSignals
import beerepro.physics.stability._eq62_rhs as _eq62_rhs
import beerepro.physics.stability.memo as memo
import beerepro.physics.stability.shooting as shooting
from .shooting import SteadyState


@dataclass(frozen=True)
class PitchModel:
    """Coefficients of eq. 62 and the drive of eq. 61, each a float or an array (one per point)."""

    A0: object = quantity("kg*m^2", "A0, pitch inertia coefficient of eq. 62", positive=True, symbol="A0")
    A1: object = quantity("kg", "A1, wing drag coefficient of eq. 62 (½ ρw C_D S0, eq. 60)", min=0, symbol="A1")
    A2: object = quantity("kg*m^2", "A2, body rotational drag of eq. 62 (eq. 59)", min=0, symbol="A2")
    buoyancy_force: object = quantity("mN", "F_b,b, buoyancy force", min=0, symbol="F_b,b")
    buoyancy_arm: object = quantity("mm", "l, centre of mass to centre of buoyancy", min=0, symbol="l")
    bias_torque: object = quantity("N*m", "τ_o, constant pitch disturbance", symbol="τ_o")
    wing_span: object = quantity("mm", "R of eq. 60 (set to the wing span)", positive=True, symbol="R")
    mean_chord: object = quantity("mm", "R' of eq. 60 (set to the mean chord)", positive=True, symbol="R'")
    stroke_amplitude: object = quantity("deg", "α0 of eq. 61", min=0, max=math.pi, symbol="α0")
    frequency: object = quantity("Hz", "f of eq. 61", positive=True, symbol="f")

    def arrays(self) -> dict[str, np.ndarray]:
        names = MODEL_FIELDS
        vals = np.broadcast_arrays(*[np.atleast_1d(np.asarray(getattr(self, n), dtype=float)) for n in names])
        return {n: np.array(v, dtype=float) for n, v in zip(names, vals)}


#: the coefficients of eq. 62, in declaration order
MODEL_FIELDS = tuple(f.name for f in dataclasses.fields(PitchModel))

#: the values Text S7.2 prints for eq. 62's coefficients (SI): fig-s12 and stability-map state them as their
#: assumptions, and the Text S5 sweep sets eq. 62 beside the 10-DOF model with them
PRINTED = {"A0": 1e-9, "A1": 2e-4, "A2": 5e-8, "buoyancy_force": 0.2e-3, "buoyancy_arm": 2e-3, "bias_torque": 1e-7}


def stack(models: Sequence[PitchModel]) -> PitchModel:
    """One vectorised :class:`PitchModel` from scalar ones (or anything with its fields, e.g. a
    params dataclass that extends it), one point each."""
    return PitchModel(**{k: np.array([float(getattr(m, k)) for m in models]) for k in MODEL_FIELDS})


def natural_frequency(model: PitchModel) -> float:
    """ω0 = √(F_b,b l / A0) (rad/s): above it the inertia, wing- and body-drag terms of eq. 62,
    which all scale with f² at a fixed α0, outweigh the buoyancy restoring torque."""
    return math.sqrt(model.buoyancy_force * model.buoyancy_arm / model.A0)


def torque_limited_stroke(stroke_amplitude, frequency, reference_frequency):
    """Stroke amplitude under a fixed actuator torque against quadratic wing drag (rad).

    Drag torque ∝ (α0 ω)², so a fixed drive torque gives α0 ∝ 1/f:
    α0(f) = α0(f_ref) · f_ref / f (a reading of the torque drive of Text S5, eq. 45).
    """
    return np.asarray(stroke_amplitude) * reference_frequency / np.asarray(frequency)


class Eq62Kernel:
    """θ̈ of eq. 62 and its partial derivatives, vectorised over points (the functions of ``_eq62_rhs``,
    which the compiled route compiles).

    ``acc(θ, θ̇, cos ωt)`` returns (θ̈, cache); ``jac(θ, cache)`` returns (∂θ̈/∂θ, ∂θ̈/∂θ̇).
    ``integrate_periods`` is the same RK4 compiled with numba (None without numba).
    """

    def __init__(self, arr: dict[str, np.ndarray], *, compiled: bool = True):
        w = 2 * np.pi * arr["frequency"]
        self.omega = w
        self.period = 1.0 / arr["frequency"]
        self.A1, self.A2, self.invA0 = arr["A1"], arr["A2"], 1.0 / arr["A0"]
        self.Fl = arr["buoyancy_force"] * arr["buoyancy_arm"]
        self.tau = arr["bias_torque"]
        self.Ra0w = arr["wing_span"] * arr["stroke_amplitude"] * w  # R α0 ω (m/s)
        self.Rp = arr["mean_chord"]
        self.compiled = compiled  # numba is imported on the first integration, not here
        self._tables: dict[int, np.ndarray] = {}  # the drive table per step count, built once

    def acc(self, th, om, cs):
        a, ax, aw = _eq62_rhs.acceleration(self.A1, self.A2, self.invA0, self.Fl, self.tau, self.Ra0w, self.Rp,
                                           th, om, cs)
        return a, (ax, aw)

    def jac(self, th, cache):
        ax, aw = cache
        return _eq62_rhs.jacobian(self.A1, self.A2, self.invA0, self.Fl, self.Rp, th, ax, aw)

    def _table(self, n_steps: int) -> np.ndarray:
        if n_steps not in self._tables:
            self._tables[n_steps] = shooting.drive_table(n_steps)
        return self._tables[n_steps]

    def integrate_periods(self, th, om, n_steps: int, n_periods: int, jacobian: bool, record: bool):
        """:func:`.shooting.integrate_periods` for this kernel, compiled (None when numba is missing)."""
        if not self.compiled:
            return None
        _eq62_rk4 = compiled_kernels()
        if not _eq62_rk4.available():
            return None
        th = np.ascontiguousarray(th, dtype=float)
        om = np.ascontiguousarray(om, dtype=float)
        if n_periods < 1:
            return th.copy(), om.copy(), None, None
        c = np.ascontiguousarray
        coeffs = [c(v) for v in (self.A1, self.A2, self.invA0, self.Fl, self.tau, self.Ra0w, self.Rp, self.period)]
        table = self._table(n_steps)
        # in pieces that return to Python often (a signal lands between them): points are independent, and a
        # run of periods is the same arithmetic as its parts in turn, so the pieces give the same bits
        per_call = max(1, _STEPS_PER_CALL // n_steps)  # point-periods per call
        points = max(1, per_call // n_periods)
        periods = max(1, min(n_periods, per_call))
        parts = []
        with _HeldSignals() as held:
            for a in range(0, max(th.shape[0], 1), points):
                sl = slice(a, a + points)
                t, o = th[sl], om[sl]
                args = [v[sl] for v in coeffs]
                left = n_periods
                while left > periods:
                    t, o, _, _ = _eq62_rk4.integrate(t, o, *args, table, periods, False, False)
                    left -= periods
                    held.deliver()
                parts.append(_eq62_rk4.integrate(t, o, *args, table, left, bool(jacobian), bool(record)))
                held.deliver()
        if len(parts) == 1:
            th1, om1, phi, smp = parts[0]
        else:
            th1, om1, phi = (np.concatenate([q[j] for q in parts]) for j in range(3))
            smp = np.concatenate([q[3] for q in parts], axis=1)
        return th1, om1, (phi if jacobian else None), (smp if record else None)


_KERNELS: list = []

#: RK4 steps (of one point) per call of a compiled kernel, about 20–50 ms: a Ctrl-C or SIGTERM waits at most that
_STEPS_PER_CALL = 200_000


def compiled_kernels():
    """The numba kernels of eq. 62 (module ``_eq62_rk4``), imported once with numba's cache in a folder named
    by a hash of their source (``_numba.cache_dir``), so an edit compiles them afresh; when this machine
    has no compiled copy yet, stderr says how far along the compilation is (``_numba.compile_progress``).  Import them through here, not directly."""
    if not _KERNELS:
        import beerepro.physics._numba as _numba  # start-up time

        cache = _numba.cache_dir(__file__, ("_eq62_rk4.py", "_eq62_rhs.py"))  # an edit of either compiles afresh
        fresh = _numba.available() and not (_numba.cached(cache, "_eq62_rk4.integrate-")
                                            and _numba.cached(cache, "_eq62_rk4.window-"))
        with _numba.caching_in(cache):
            import beerepro.physics.stability._eq62_rk4 as _eq62_rk4  # start-up time
        if _numba.available():  # compile (or load) both now, in this process, before any worker forks
            with (_numba.compile_progress("eq. 62 kernels", (_eq62_rk4, _eq62_rhs)) if fresh else contextlib.nullcontext()):
                one = np.ones(1)
                table = shooting.drive_table(20)
                _eq62_rk4.integrate(one * 0, one * 0, one, one, one, one, one, one, one, one, table, 1, True, True)
                _eq62_rk4.window(one, one, one, one, one, one, one, one, table, np.ones(1, dtype=np.int64), one)
        _KERNELS.append(_eq62_rk4)
    return _KERNELS[0]


def kernel_for(model, *, compiled: bool = True):
    """The integration kernel of a :class:`PitchModel` (any other kernel is passed through)."""
    return Eq62Kernel(model.arrays(), compiled=compiled) if isinstance(model, PitchModel) else model


def steady_state(model, **options) -> SteadyState:
    """Periodic response of eq. 62 for every point of ``model`` (see :func:`.shooting.steady_state`
    for the options and statuses); a kernel is solved as it is.  A model solved before with the same
    options in this process is looked up (:mod:`.memo`: the same bits)."""
    if not isinstance(model, PitchModel):
        return shooting.steady_state(model, **options)
    arr = model.arrays()
    return memo.cached(memo.key("steady_state", arr, sorted(options.items())),
                       lambda: shooting.steady_state(Eq62Kernel(arr), **options))


def simulate(model, duration: float, *, n_steps: int = 200, theta0=0.0, thetadot0=0.0):
    """θ(t) of eq. 62 from (θ0, θ̇0) for ``duration`` s (whole periods): (t, θ), each (M, n)."""
    return shooting.simulate(kernel_for(model), duration, n_steps=n_steps, theta0=theta0, thetadot0=thetadot0)


def window_amplitude(model: PitchModel, duration: float, *, n_steps: int = 200):
    """A fixed-length simulation from rest (another reading of Fig. S12 D/E).

    Each point runs for ``duration`` rounded up to its own whole periods (points with the same count
    are integrated together).  Returns (half peak-to-peak over the whole window, over its last
    period, window mean) in rad.  The mean is that of the period-averaged pitch over exactly
    ``duration`` (a last, partial period weighted by its fraction), so it follows the slow drift
    smoothly in f and is not stepped by where the window cuts an oscillation.  Looked up when this
    process has read the same model before (:mod:`.memo`).
    """
    arr = model.arrays()
    return memo.cached(memo.key("window_amplitude", arr, float(duration), int(n_steps)),
                       lambda: _window(arr, duration, n_steps))


def _window(arr: dict, duration: float, n_steps: int):
    periods = np.ceil(duration * arr["frequency"] - 1e-9).astype(int)
    kern = Eq62Kernel(arr)
    _eq62_rk4 = compiled_kernels()
    if kern.compiled and _eq62_rk4.available():  # read on the fly, nothing recorded (the same arithmetic)
        c = np.ascontiguousarray
        args = [c(v) for v in (kern.A1, kern.A2, kern.invA0, kern.Fl, kern.tau, kern.Ra0w, kern.Rp, kern.period)]
        x = c(duration * arr["frequency"])
        table = kern._table(n_steps)
        # a few points per call, so that a signal lands between calls (each point's arithmetic is its own)
        done = np.concatenate([[0], np.cumsum(periods * n_steps)])  # steps before each point, and in all
        out = []
        with _HeldSignals() as held:
            a = 0
            while a == 0 or a < len(periods):
                b = max(a + 1, int(np.searchsorted(done, done[a] + _STEPS_PER_CALL, side="right")) - 1)
                out.append(_eq62_rk4.window(*[v[a:b] for v in args], table, c(periods[a:b]), x[a:b]))
                held.deliver()
                a = b
        if len(out) == 1:
            return out[0]
        return tuple(np.concatenate([q[j] for q in out]) for j in range(3))
    return _window_from_samples(arr, periods, duration, n_steps)


def _window_from_samples(arr: dict, periods: np.ndarray, duration: float, n_steps: int):
    """:func:`window_amplitude` from recorded θ samples (the route without numba, and its reference)."""
    whole, last, mean = (np.full(periods.shape, np.nan) for _ in range(3))
    for m in np.unique(periods):
        idx = np.flatnonzero(periods == m)
        _, th = simulate(Eq62Kernel({k: v[idx] for k, v in arr.items()}), m / arr["frequency"][idx].max(),
                         n_steps=n_steps)
        tail = th[-(n_steps + 1):]
        whole[idx], last[idx] = 0.5 * (th.max(0) - th.min(0)), 0.5 * (tail.max(0) - tail.min(0))
        ends = th[::n_steps]  # θ at the start of each period and at the end of the last, (m + 1, points)
        # trapezoid per period; cumsum adds in sample order whatever the batch (a sum may pair differently)
        left = np.cumsum(th[:-1].reshape(m, n_steps, -1), axis=1)[:, -1]
        per = (left + 0.5 * (ends[1:] - ends[:-1])) / n_steps
        x = duration * arr["frequency"][idx]  # periods inside the window
        k = np.minimum(np.floor(x + 1e-9).astype(int), m)
        full = np.vstack([np.zeros((1, len(idx))), np.cumsum(per, axis=0)])[k, np.arange(len(idx))]
        part = np.where(k < m, (x - k) * per[np.minimum(k, m - 1), np.arange(len(idx))], 0.0)
        mean[idx] = (full + part) / x
    return whole, last, mean


# --------------------------------------------------------------------- sweeps


@dataclass(frozen=True)
class ShootingOptions:
    """How the periodic orbit of eq. 62 is found (:func:`.shooting.steady_state`)."""

    steps_per_period: int = integer("RK4 steps per drive period", min=20, max=20000)
    tolerance: float = quantity("rad", "shooting tolerance on the period-to-period change of θ and θ̇/ω",
                                positive=True)
    warmup_periods: int = integer("periods simulated from rest before shooting", min=0, max=100000)

    def solver(self) -> dict:
        return {"n_steps": self.steps_per_period, "tol": self.tolerance, "warmup_periods": self.warmup_periods}


def solve_points(points: Sequence[PitchModel], options: ShootingOptions, *, record: bool = False) -> SteadyState:
    """The periodic response of eq. 62 at each of ``points`` (scalar models), solved together.
    A point's result does not depend on the other points."""
    return steady_state(stack(points), record=record, **options.solver())
