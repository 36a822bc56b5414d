"""Periodic orbits of a periodically driven second-order system by shooting (Text S7.2 machinery).

The system is any *kernel*: an object with per-point arrays ``omega`` (drive, rad/s) and
``period`` (s), ``acc(θ, θ̇, cos ωt) -> (θ̈, cache)`` and ``jac(θ, cache) -> (∂θ̈/∂θ, ∂θ̈/∂θ̇)``,
vectorised over points.  A kernel may also offer ``integrate_periods(θ, θ̇, N, periods, jacobian,
record)`` (a compiled route with the same arithmetic, returning ``None`` when it cannot run);
this module knows no particular model.

The periodic response is a fixed point of the one-period map P(θ, θ̇), solved by Newton's
method with the monodromy matrix from the variational equations; its eigenvalues (Floquet
multipliers) confirm the orbit attracts.  The integrator is classical RK4 with a fixed number
of steps per drive period, vectorised over points: each point's arithmetic is element-wise and
its step size depends only on its own period, so a point's result does not depend on which
other points share its batch.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np

# RK4 stage phases as fractions of a step; the drive is tabulated at these phases
_STAGES = (0.0, 0.5, 0.5, 1.0)


def drive_table(n_steps: int) -> np.ndarray:
    """cos(2π (k + c)/N) for step k and RK4 stage offset c: shape (N, 4).

    The drive phase at every stage depends only on N (fixed steps per period), so
    it is the same table for every point and batch.
    """
    k = np.arange(n_steps)[:, None] + np.array(_STAGES)[None, :]
    return np.cos(2 * np.pi * k / n_steps)


def integrate_periods(th, om, kern, n_steps: int, n_periods: int, *, jacobian: bool = False,
                      record: bool = False):
    """Advance (θ, θ̇) by whole drive periods with RK4, N = ``n_steps`` per period.

    Returns (θ, θ̇, Φ, samples): Φ is the monodromy matrix of the last period (shape
    (n, 2, 2), rows (θ, θ̇), columns (θ0, θ̇0)) when ``jacobian``; ``samples`` is θ at the
    N+1 step points of the last period (shape (N+1, n)) when ``record``.
    """
    fused = getattr(kern, "integrate_periods", None)
    if fused is not None:
        out = fused(th, om, n_steps, n_periods, jacobian, record)
        if out is not None:
            return out
    return integrate_periods_numpy(th, om, kern, n_steps, n_periods, jacobian=jacobian, record=record)


def integrate_periods_numpy(th, om, kern, n_steps: int, n_periods: int, *, jacobian: bool = False,
                            record: bool = False):
    """:func:`integrate_periods` through the kernel's numpy ``acc``/``jac``, one step for all points at a time."""
    table = drive_table(n_steps)
    h = kern.period / n_steps
    th = np.array(th, dtype=float)
    om = np.array(om, dtype=float)
    n = th.shape[0]
    phi = None
    samples = None
    for period in range(n_periods):
        last = period == n_periods - 1
        do_j = jacobian and last
        if do_j:
            # columns: (δθ, δθ̇) for unit initial perturbations in θ and in θ̇
            p_th = np.array([np.ones(n), np.zeros(n)])
            p_om = np.array([np.zeros(n), np.ones(n)])
        if record and last:
            samples = np.empty((n_steps + 1, n))
            samples[0] = th
        for k in range(n_steps):
            cs = table[k]
            a1, c1 = kern.acc(th, om, cs[0])
            t2, o2 = th + 0.5 * h * om, om + 0.5 * h * a1
            a2, c2 = kern.acc(t2, o2, cs[1])
            t3, o3 = th + 0.5 * h * o2, om + 0.5 * h * a2
            a3, c3 = kern.acc(t3, o3, cs[2])
            t4, o4 = th + h * o3, om + h * a3
            a4, c4 = kern.acc(t4, o4, cs[3])
            if do_j:
                # variational equations δθ̈ = J_θ δθ + J_θ̇ δθ̇ with the same RK4 stages
                jt, jo = kern.jac(th, c1)
                l1t, l1o = p_om, jt * p_th + jo * p_om
                q2t, q2o = p_th + 0.5 * h * l1t, p_om + 0.5 * h * l1o
                jt, jo = kern.jac(t2, c2)
                l2t, l2o = q2o, jt * q2t + jo * q2o
                q3t, q3o = p_th + 0.5 * h * l2t, p_om + 0.5 * h * l2o
                jt, jo = kern.jac(t3, c3)
                l3t, l3o = q3o, jt * q3t + jo * q3o
                q4t, q4o = p_th + h * l3t, p_om + h * l3o
                jt, jo = kern.jac(t4, c4)
                l4t, l4o = q4o, jt * q4t + jo * q4o
                p_th = p_th + h / 6 * (l1t + 2 * l2t + 2 * l3t + l4t)
                p_om = p_om + h / 6 * (l1o + 2 * l2o + 2 * l3o + l4o)
            th = th + h / 6 * (om + 2 * o2 + 2 * o3 + o4)
            om = om + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
            if samples is not None:
                samples[k + 1] = th
        if do_j:
            phi = np.empty((n, 2, 2))
            phi[:, 0, 0], phi[:, 0, 1] = p_th[0], p_th[1]
            phi[:, 1, 0], phi[:, 1, 1] = p_om[0], p_om[1]
    return th, om, phi, samples


def simulate(kern, duration: float, *, n_steps: int = 200, theta0=0.0, thetadot0=0.0):
    """θ(t) of the kernel ``kern`` from (θ0, θ̇0) for ``duration`` seconds (rounded up to whole periods), every point.

    Returns (t, θ) with t of shape (M, n) and θ of shape (M, n), M = periods·N + 1.
    """
    c = kern
    n = c.omega.shape[0]
    periods = np.ceil(duration / c.period - 1e-9).astype(int)
    m = int(periods.max())
    th = np.full(n, float(theta0))
    om = np.full(n, float(thetadot0))
    ths = np.empty((m * n_steps + 1, n))
    ths[0] = th
    for j in range(m):
        th, om, _, smp = integrate_periods(th, om, c, n_steps, 1, record=True)
        ths[j * n_steps + 1:(j + 1) * n_steps + 1] = smp[1:]
    ts = (np.arange(m * n_steps + 1) / n_steps)[:, None] * np.asarray(c.period, dtype=float)[None, :]
    return ts, ths


STATUSES = ("periodic", "unstable-orbit", "not-converged", "inaccurate", "tumbling", "diverged")


@dataclass
class SteadyState:
    """The periodic response per point (arrays of length n)."""

    theta: np.ndarray            # rad, θ at phase 0 on the orbit
    thetadot: np.ndarray         # rad/s
    amplitude: np.ndarray        # rad, half the peak-to-peak of θ over one period
    bias: np.ndarray             # rad, period mean of θ
    max_abs: np.ndarray          # rad, max |θ| over the period
    multipliers: np.ndarray      # (n, 2) complex Floquet multipliers
    residual: np.ndarray         # rad, |P(y) − y| in θ (and θ̇ / ω), max of the two
    iterations: np.ndarray       # Newton iterations used
    status: np.ndarray           # one of STATUSES
    samples: np.ndarray | None = None  # (N+1, n) θ over the steady period (one step count only)
    steps: np.ndarray | None = None     # RK4 steps per period used for each point
    accuracy: np.ndarray | None = None  # estimated error of the fixed point (rad), from the 2N check


def _peak(samples: np.ndarray, sign: float) -> np.ndarray:
    """Max of ``sign``·θ over periodic samples, refined by a parabola through the best three."""
    y = sign * samples[:-1]  # drop the duplicate end point (periodic)
    n = y.shape[0]
    i = np.argmax(y, axis=0)
    cols = np.arange(y.shape[1])
    ym, y0, yp = y[(i - 1) % n, cols], y[i, cols], y[(i + 1) % n, cols]
    den = ym - 2 * y0 + yp
    with np.errstate(divide="ignore", invalid="ignore"):
        delta = np.where(den < 0, 0.5 * (ym - yp) / den, 0.0)
    return sign * (y0 - 0.25 * (ym - yp) * delta)


def _subset(kern, idx):
    """The kernel restricted to the points ``idx`` (every per-point array is indexed)."""
    sub = copy.copy(kern)
    n = kern.omega.shape[0]
    for k, v in vars(kern).items():
        if isinstance(v, np.ndarray) and v.shape[:1] == (n,):
            setattr(sub, k, v[idx])
    return sub


def _column_mean(samples: np.ndarray) -> np.ndarray:
    """Mean over the rows, accumulated row by row (the same bits whatever the number of columns)."""
    acc = np.zeros(samples.shape[1])
    for row in samples:
        acc = acc + row
    return acc / samples.shape[0]


def _shoot(c, n_steps, warmup_periods, max_newton, tol, theta0, thetadot0, max_angle):
    n = c.omega.shape[0]
    th = np.broadcast_to(np.asarray(theta0, float), (n,)).copy()
    om = np.broadcast_to(np.asarray(thetadot0, float), (n,)).copy()
    with np.errstate(all="ignore"):
        th, om, _, _ = integrate_periods(th, om, c, n_steps, warmup_periods)
        done = np.zeros(n, bool)
        nonfinite = ~np.isfinite(th) | ~np.isfinite(om)
        bad = nonfinite | (np.abs(th) > max_angle)
        iters = np.zeros(n, int)
        resid = np.full(n, np.inf)
        for it in range(max_newton):
            active = ~done & ~bad
            if not active.any():
                break
            th1, om1, phi, _ = integrate_periods(th, om, c, n_steps, 1, jacobian=True)
            fth, fom = th1 - th, om1 - om
            r = np.maximum(np.abs(fth), np.abs(fom) / c.omega)
            resid = np.where(active, r, resid)
            conv = active & (r < tol)
            done |= conv
            iters = np.where(active, it + 1, iters)
            step = active & ~conv
            dth, dom = _newton_step(phi, fth, fom)
            # damped Newton: a step over 0.3 rad in θ is shortened to 0.3 rad (same direction);
            # a singular step falls back to one period of plain simulation
            ok = np.isfinite(dth) & np.isfinite(dom)
            scale = np.where(np.abs(dth) > 0.3, 0.3 / np.where(ok, np.abs(dth), 1.0), 1.0)
            nth = np.where(ok, th + scale * dth, th1)
            nom = np.where(ok, om + scale * dom, om1)
            th = np.where(step, nth, th)
            om = np.where(step, nom, om)
            nf = step & (~np.isfinite(th) | ~np.isfinite(om))
            nonfinite |= nf
            bad |= nf | (step & (np.abs(th) > max_angle))
        # final, checked period on the orbit
        th1, om1, phi, smp = integrate_periods(th, om, c, n_steps, 1, jacobian=True, record=True)
        final = np.maximum(np.abs(th1 - th), np.abs(om1 - om) / c.omega)
        resid = np.where(done, final, resid)
        mult = np.linalg.eigvals(np.where(np.isfinite(phi), phi, 0.0))
        amp = 0.5 * (_peak(smp, 1.0) - _peak(smp, -1.0))
        bias = _column_mean(smp[:-1])  # periodic trapezoid rule
        mx = np.max(np.abs(smp), axis=0)
        # accuracy: how far the fixed point moves with twice the steps (one Newton step on P_2N)
        th2, om2, _, _ = integrate_periods(th, om, c, 2 * n_steps, 1)
        dth, dom = _newton_step(phi, th2 - th, om2 - om)
        acc = np.maximum(np.abs(dth), np.abs(dom) / c.omega)
    status = np.where(nonfinite, "diverged", np.where(bad, "tumbling", np.where(~done, "not-converged",
                      np.where(np.max(np.abs(mult), axis=1) < 1.0, "periodic", "unstable-orbit"))))
    # a converged orbit must also pass the check on the final period
    status = np.where((status == "periodic") & ~(final < 10 * tol), "not-converged", status)
    acc = np.where(np.isfinite(acc), acc, np.inf)
    return SteadyState(th, om, amp, bias, mx, mult, resid, iters, status.astype(object), smp,
                       np.full(n, n_steps), acc)


def _at(start, idx):
    """A start given per point, at the points ``idx``; a scalar start as it is."""
    return start if np.ndim(start) == 0 else np.asarray(start, float)[idx]


def _newton_step(phi, fth, fom):
    """Δ solving (Φ − I) Δ = −F for every point (2 × 2, by Cramer's rule)."""
    m00, m01 = phi[:, 0, 0] - 1, phi[:, 0, 1]
    m10, m11 = phi[:, 1, 0], phi[:, 1, 1] - 1
    det = m00 * m11 - m01 * m10
    return (-fth * m11 + m01 * fom) / det, (-m00 * fom + m10 * fth) / det


def steady_state(kern, *, n_steps: int = 200, warmup_periods: int = 20, max_newton: int = 30,
                 tol: float = 1e-9, accuracy: float = 1e-5, max_refine: int = 3, theta0: float = 0.0,
                 thetadot0: float = 0.0, max_angle: float = 2 * math.pi, tumble_periods: int = 200,
                 record: bool = False) -> SteadyState:
    """Periodic response of the kernel ``kern`` by shooting on the one-period map.

    From (θ0, θ̇0) the system runs ``warmup_periods`` periods, then Newton's method solves
    P(y) = y with the monodromy matrix Φ; a step larger than 0.3 rad in θ is shortened to
    0.3 rad, and a singular one is replaced by a plain period of simulation.  A point is
    converged when |Δθ| < ``tol`` rad and |Δθ̇|/ω < ``tol`` over one period, and is then
    frozen, so its result does not depend on the other points of the batch.

    Accuracy is checked, not assumed: one period with 2N steps from the orbit, turned into
    the shift of the fixed point by one Newton step, must be below ``accuracy`` (rad, and
    rad/ω for θ̇); a point that fails is solved again with 2N, 4N, ... steps (up to
    ``max_refine`` doublings; each point on its own), starting from its coarser orbit, and a
    point whose integration blew up starts again from (θ0, θ̇0).

    Status: ``periodic`` when all Floquet multipliers (eigenvalues of Φ at the fixed point)
    lie inside the unit circle, ``unstable-orbit`` otherwise; ``not-converged`` when Newton
    fails in ``max_newton`` iterations; ``inaccurate`` when the step check still fails after
    the last refinement; ``tumbling`` when |θ| passes ``max_angle`` rad (the body turns over
    and over: no periodic orbit in θ), during the search or within ``tumble_periods`` further
    periods of simulation after Newton failed; ``diverged`` for a non-finite state at every
    step count.
    """
    args = (warmup_periods, max_newton, tol, theta0, thetadot0, max_angle)
    out = _shoot(kern, n_steps, *args)

    def needs(ss):
        return (ss.status == "diverged") | ((ss.status == "periodic") & ~(ss.accuracy < accuracy))

    need = needs(out)
    for level in range(1, max_refine + 1):
        if not need.any():
            break
        # an orbit found with fewer steps is a good start (no warm-up); a blown-up one starts from rest
        warm = need & np.isfinite(out.theta) & np.isfinite(out.thetadot) & (out.status != "diverged")
        new_need = np.zeros_like(need)
        for idx, start in ((np.where(warm)[0], True), (np.where(need & ~warm)[0], False)):
            if not idx.size:
                continue
            if start:
                sub = _shoot(_subset(kern, idx), n_steps * 2 ** level, 0, max_newton, tol, out.theta[idx],
                             out.thetadot[idx], max_angle)
            else:  # from the given start again (a start per point is taken at these points)
                sub = _shoot(_subset(kern, idx), n_steps * 2 ** level, warmup_periods, max_newton, tol,
                             _at(theta0, idx), _at(thetadot0, idx), max_angle)
            for name in ("theta", "thetadot", "amplitude", "bias", "max_abs", "residual", "iterations", "status",
                         "steps", "accuracy"):
                getattr(out, name)[idx] = getattr(sub, name)
            out.multipliers[idx] = sub.multipliers
            new_need[idx] = needs(sub)
        out.samples = None  # mixed step counts: no common sample grid
        need = new_need
    out.status[need & (out.status == "periodic")] = "inaccurate"
    # a point without a fixed point: does the body turn over?  Simulate on from the last state.
    idx = np.where(out.status == "not-converged")[0]
    if idx.size:
        sub = _subset(kern, idx)
        th, om = out.theta[idx].copy(), out.thetadot[idx].copy()
        steps = int(out.steps[idx].max())
        over = np.zeros(idx.size, bool)
        with np.errstate(all="ignore"):
            for _ in range(tumble_periods):
                th, om, _, _ = integrate_periods(th, om, sub, steps, 1)
                over |= ~(np.abs(th) <= max_angle)
                if over.all():
                    break
        out.status[idx[over]] = "tumbling"
    if not record:
        out.samples = None
    return out

