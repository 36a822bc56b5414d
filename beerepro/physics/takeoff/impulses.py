"""Text S4, eqs. 2–8: the velocity history u(t) during take-off and the impulse of each force.

Time is from ignition; pressure is gauge (baseline-corrected).  SI: N·s, m/s, Pa.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import integrate

from .signals import DataError, check_time, trapezoid_between

PROFILES = ("impulse", "linear", "constant")


def cumulative_impulse(t, p) -> np.ndarray:
    """∫_{t0}^{t} p dt at every sample (trapezoid)."""
    return integrate.cumulative_trapezoid(p, t, initial=0.0)


def velocity_profile(kind: str, *, exit_time: float, exit_speed: float, t=None, pressure=None):
    """The robot's velocity u(t) during [0, t_exit] (t from ignition), as a callable.

    ``impulse``: u(t) = v_exit · I(t) / I(t_exit), with I(t) = ∫₀ᵗ P dt the explosion impulse so far
    (eq. 8 with the water taking a fixed share of the impulse: the robot gains speed as the impulse
    arrives, and slows if the pressure turns negative); needs the trace ``t``, ``pressure``.
    ``linear``: u = v_exit t / t_exit (constant acceleration).
    ``constant``: u = v_exit from t = 0 (an upper bound on drag).
    """
    if kind == "linear":
        return lambda s: exit_speed * np.clip(np.asarray(s, dtype=float) / exit_time, 0.0, None)
    if kind == "constant":
        return lambda s: exit_speed * np.ones_like(np.asarray(s, dtype=float))
    if kind == "impulse":
        if t is None or pressure is None:
            raise ValueError("the impulse profile needs the pressure trace")
        t = np.asarray(t, dtype=float)
        keep = t >= 0
        tt = np.concatenate([[0.0], t[keep]]) if t[keep][0] > 0 else t[keep]
        pp = np.interp(tt, t, pressure)
        I = cumulative_impulse(tt, pp)
        Ie = float(np.interp(exit_time, tt, I))
        if not Ie > 0:
            raise DataError("the explosion impulse before exit is not positive: the impulse profile is undefined",
                            "pressure")
        return lambda s: exit_speed * np.interp(s, tt, I, left=0.0) / Ie
    raise ValueError(f"unknown velocity profile {kind!r}")


def local_slope(t: np.ndarray, y: np.ndarray, n: int) -> np.ndarray:
    """dy/dt at every sample: slope of a straight line fitted to the ``n`` samples centred on it
    (fewer, one-sided, at the ends); exact for straight lines, any sample spacing."""
    h = max(1, n // 2)
    out = np.empty_like(t)
    for i in range(t.size):
        lo, hi = max(0, i - h), min(t.size, i + h + 1)
        if hi - lo < 2:
            lo, hi = max(0, hi - 2), min(t.size, lo + 2)
        tt = t[lo:hi] - t[i]
        yy = y[lo:hi]
        tm = tt.mean()
        out[i] = float(((tt - tm) * (yy - yy.mean())).sum() / ((tt - tm) ** 2).sum())
    return out


def trajectory_velocity(t, z, *, smooth_samples: int = 7):
    """u(t) = dz/dt of a tracked trajectory (t from ignition), as a callable.

    The slope at each sample is that of a straight line fitted to ``smooth_samples``
    samples around it (pixel noise at 10 kHz would otherwise dominate u²);
    u = 0 before the first sample.
    """
    t = check_time(t)
    z = np.asarray(z, dtype=float)
    if t.size < 3:
        raise DataError(f"a trajectory needs at least 3 points to give a velocity; it has {t.size}")
    u = local_slope(t, z, max(2, smooth_samples))
    return lambda s: np.interp(s, t, u, left=0.0, right=float(u[-1]))


def viscous_impulse(u, exit_time: float, *, wetted_area: float, viscosity: float, kinematic_viscosity: float,
                    method: str = "simpson", n: int = 4001) -> float:
    """∫₀^{t_exit} F_visc dt with eq. 4's F_visc = −A_w μ u / √(π ν t) (N·s).

    The 1/√t singularity at t = 0 is removed by the substitution t = σ² (dt/√t = 2 dσ),
    so the integrand 2 u(σ²) is bounded; it is integrated by composite Simpson on ``n``
    points (``method="simpson"``, robust for sampled, kinked u) or adaptively by
    ``scipy.integrate.quad`` (``method="quad"``, for smooth analytic u).
    """
    root = np.sqrt(exit_time)
    if method == "quad":
        val, _ = integrate.quad(lambda sg: 2.0 * float(u(sg * sg)), 0.0, root, limit=400)
    else:
        sg = np.linspace(0.0, root, n)
        val = float(integrate.simpson(2.0 * np.asarray(u(sg * sg), dtype=float), x=sg))
    return float(-wetted_area * viscosity * val / np.sqrt(np.pi * kinematic_viscosity))


def drag_impulse(u, exit_time: float, *, water_density: float, drag_coefficient: float, area: float,
                 n: int = 4001) -> float:
    """∫₀^{t_exit} F_drag dt with eq. 5's F_drag = −½ ρ C_D u|u| A_t (N·s), on a fine grid."""
    s = np.linspace(0.0, exit_time, n)
    uu = np.asarray(u(s), dtype=float)
    return float(-0.5 * water_density * drag_coefficient * area * np.trapezoid(uu * np.abs(uu), s))


@dataclass
class ImpulseBudget:
    """Eq. 2 integrated over [0, t_exit] and solved for the water momentum (N·s)."""

    terms: dict[str, float]
    robot_momentum: float
    net_impulse: float
    water_momentum: float
    eq8_water_momentum: float

    @property
    def robot_fraction(self) -> float:
        """m v_exit / net impulse."""
        return self.robot_momentum / self.net_impulse


def impulse_budget(t, pressure, u, *, exit_time: float, exit_speed: float, mass: float, top_area: float,
                   wetted_area: float, viscosity: float, kinematic_viscosity: float, water_density: float,
                   drag_coefficient: float, surface_tension: float, beam_length: float,
                   gravity: float) -> ImpulseBudget:
    """Impulse of each force of eq. 2 (eqs. 3–7) over [0, t_exit], and p_w from eq. 2 and eq. 8.

    ``t`` (from ignition) and ``pressure`` (baseline-corrected) are the trace; ``u`` the velocity
    history (callable).  p_w = Σ impulses − m v_exit (eq. 2); eq. 8 keeps only the explosion.
    """
    t = check_time(t)
    if exit_time <= 0 or exit_time > t[-1] or t[0] > 0:
        raise DataError(f"exit time {exit_time * 1e3:.4g} ms is outside the trace "
                        f"({t[0] * 1e3:.4g}–{t[-1] * 1e3:.4g} ms after ignition)")
    terms = {
        "explosion": top_area * trapezoid_between(t, np.asarray(pressure, float), 0.0, exit_time),
        "viscous": viscous_impulse(u, exit_time, wetted_area=wetted_area, viscosity=viscosity,
                                   kinematic_viscosity=kinematic_viscosity),
        "drag": drag_impulse(u, exit_time, water_density=water_density, drag_coefficient=drag_coefficient,
                             area=top_area),
        "surface_tension": -2.0 * surface_tension * beam_length * exit_time,
        "gravity": -mass * gravity * exit_time,
    }
    net = float(sum(terms.values()))
    pm = mass * exit_speed
    return ImpulseBudget(terms, pm, net, net - pm, terms["explosion"] - pm)
