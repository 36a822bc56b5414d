"""Text S4, eqs. 2–8 as one solve: the impulse budget of a take-off, solved for the water's momentum p_w.

A *case* is one robot (with micro-openings, or the sealed reference) with its exit time,
exit speed, mass and the paper's p_w.  :func:`solve_case` integrates every force of eq. 2
over [0, t_exit] for every velocity profile, and for the comparison masses;
:func:`stated_balance` checks the paper's own numbers, which need no data.  SI units.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...params import choice, integer, quantity
from .impulses import PROFILES, ImpulseBudget, impulse_budget, trajectory_velocity, velocity_profile
from .pressure import PressureEvents, detect_pressure_events
from .signals import DataError, check_time, trapezoid_between

TERMS = ("explosion", "viscous", "drag", "surface_tension", "gravity")
# masses compared in the mass sensitivity (kg): Table S2; the hovering robot (Movie S1);
# each with the 20 mg FR4 plate of the reinforced sealed chamber (Text S4)
MASSES = {"Table S2": 170e-6, "robot (Movie S1)": 175e-6, "Table S2 + FR4 plate": 190e-6,
          "robot + FR4 plate": 195e-6}
FIRST_MS = 1e-3  # the "first millisecond" of the explosion force


@dataclass(frozen=True)
class MomentumParams:
    """Eq. 2 for the robot with micro-openings and (``reference_*``) the sealed reference (SI)."""

    exit_time: float = quantity("ms", "t_exit: time from ignition until the robot has left the water",
                                positive=True, symbol="t_exit")
    exit_speed: float = quantity("m/s", "v_exit: robot speed on leaving the water", symbol="v_exit")
    robot_mass: float = quantity("mg", "m_r = m: robot mass", positive=True, symbol="m")
    stated_water_momentum: float = quantity("mN*s", "the paper's p_w for this case (only for the 10 % check)",
                                            min=0, symbol="p_w")
    reference_exit_time: float = quantity("ms", "t_exit of the reference case", positive=True, symbol="t_exit")
    reference_exit_speed: float = quantity("m/s", "v_exit of the reference case", symbol="v_exit")
    reference_robot_mass: float = quantity("mg", "robot mass of the reference case", positive=True, symbol="m")
    reference_stated_water_momentum: float = quantity("mN*s", "the paper's p_w for the reference case", min=0,
                                                      symbol="p_w")
    ignition_time: float = quantity("ms", "time of ignition on the pressure trace's clock (t = 0 of eq. 2)")
    velocity_profile: str = choice("auto", "impulse", "linear", "constant", "trajectory",
                                   doc="u(t) for eqs. 4–5; auto: the trajectory if given, else impulse")
    trajectory_smoothing: int = integer("samples in the local straight-line fit giving dz/dt of a trajectory",
                                        min=2, max=101)
    top_area: float = quantity("mm^2", "A_t: top plate area (Table S2)", positive=True, symbol="A_t")
    wetted_area: float = quantity("mm^2", "A_w: wetted area (Table S2)", min=0, symbol="A_w")
    viscosity: float = quantity("mPa*s", "μ: water viscosity (Table S2)", min=0, symbol="μ")
    kinematic_viscosity: float = quantity("mm^2/s", "ν: kinematic viscosity (Table S2)", positive=True, symbol="ν")
    water_density: float = quantity("kg/m^3", "ρ: water density", positive=True, symbol="ρ")
    drag_coefficient: float = quantity("1", "C_D: drag coefficient (Table S2)", min=0, symbol="C_D")
    surface_tension: float = quantity("mN/m", "γ: soapy-water surface tension (Table S2)", min=0, symbol="γ")
    beam_length: float = quantity("mm", "L: balance beam length (Table S2)", min=0, symbol="L")
    gravity: float = quantity("m/s^2", "g (Table S2)", min=0, symbol="g")

    def case(self, reference: bool = False) -> "Case":
        if reference:
            return Case(self.reference_exit_time, self.reference_exit_speed, self.reference_robot_mass,
                        self.reference_stated_water_momentum)
        return Case(self.exit_time, self.exit_speed, self.robot_mass, self.stated_water_momentum)

    @property
    def forces(self) -> dict[str, float]:
        """The constants of eqs. 3–7, as keyword arguments of :func:`impulse_budget`."""
        return dict(top_area=self.top_area, wetted_area=self.wetted_area, viscosity=self.viscosity,
                    kinematic_viscosity=self.kinematic_viscosity, water_density=self.water_density,
                    drag_coefficient=self.drag_coefficient, surface_tension=self.surface_tension,
                    beam_length=self.beam_length, gravity=self.gravity)


@dataclass(frozen=True)
class Case:
    exit_time: float
    exit_speed: float
    robot_mass: float
    stated_water_momentum: float


@dataclass(frozen=True)
class StatedBalance:
    """What the paper's own numbers (m, v_exit, t_exit, p_w) imply, with no data."""

    momentum_fraction: float      # m v / (m v + p_w)
    mean_explosion_force: float   # (m v + p_w) / t_exit
    mass_for_10pct: float         # largest m for which the fraction is <= 10 % (NaN if v_exit <= 0)


def stated_balance(c: Case, mass: float | None = None) -> StatedBalance:
    m = c.robot_mass if mass is None else mass
    pm, pw, te, ve = m * c.exit_speed, c.stated_water_momentum, c.exit_time, c.exit_speed
    return StatedBalance(pm / (pm + pw), (pm + pw) / te, pw / (9 * ve) if ve > 0 else float("nan"))


def stated_robot_fraction(c: Case, mass: float) -> float:
    """m v_exit / (m v_exit + p_w) with the paper's p_w, for another mass."""
    return mass * c.exit_speed / (mass * c.exit_speed + c.stated_water_momentum)


def trajectory_profile(t, z, *, smoothing: int, exit_time: float):
    """u(t) of a tracked trajectory that must cover [0, t_exit] (raises :class:`DataError`)."""
    u = trajectory_velocity(t, z, smooth_samples=smoothing)
    t = np.asarray(t, dtype=float)
    if t[-1] < exit_time:
        raise DataError(f"the trajectory ends at {t[-1] * 1e3:.4g} ms, before the exit time {exit_time * 1e3:.4g} ms")
    return u


@dataclass(frozen=True)
class MassRow:
    name: str
    mass: float
    budget: ImpulseBudget
    stated_robot_fraction: float


@dataclass(frozen=True)
class CaseResult:
    """Eq. 2 for one case, under every velocity profile and comparison mass."""

    case: Case
    t: np.ndarray                       # from ignition
    pressure: np.ndarray                # baseline-corrected
    events: PressureEvents
    profiles: dict                      # profile name -> u(t) callable
    budgets: dict[str, ImpulseBudget]   # profile name -> budget
    used: str                           # the profile the result uses
    masses: tuple[MassRow, ...]
    impulse_first_ms: float             # A_t ∫P dt over the first millisecond (N·s)

    @property
    def budget(self) -> ImpulseBudget:
        return self.budgets[self.used]

    @property
    def eq8_exit_speed(self) -> float:
        """v_exit from eq. 8 with the p_w of eq. 2: (∫F_expl dt − p_w) / m."""
        b = self.budget
        return (b.terms["explosion"] - b.water_momentum) / self.case.robot_mass

    @property
    def profile_spread(self) -> tuple[float, float]:
        """Smallest and largest p_w over the velocity profiles."""
        w = [bb.water_momentum for bb in self.budgets.values()]
        return min(w), max(w)

    @property
    def other_terms_over_explosion(self) -> float:
        b = self.budget
        return sum(abs(v) for k, v in b.terms.items() if k != "explosion") / b.terms["explosion"]

    @property
    def mean_explosion_force_first_ms(self) -> float:
        return self.impulse_first_ms / FIRST_MS

    @property
    def stated(self) -> StatedBalance:
        return stated_balance(self.case)


def chosen_profile(requested: str, have_trajectory: bool) -> str:
    """The profile ``auto`` stands for: the trajectory when one is given, else the impulse profile."""
    if requested == "auto":
        return "trajectory" if have_trajectory else "impulse"
    return requested


def solve_case(p: MomentumParams, case: Case, t, pressure, trajectory=None) -> CaseResult:
    """Eq. 2 over [0, t_exit] for one pressure trace (t on the trace's clock); ``trajectory`` is an
    optional u(t) callable (see :func:`trajectory_profile`).  Raises :class:`DataError` for a bad trace."""
    t = check_time(np.asarray(t, dtype=float) - p.ignition_time)
    pr = np.asarray(pressure, dtype=float)
    te, ve = case.exit_time, case.exit_speed
    ev = detect_pressure_events(t, pr, ignition_time=0.0)
    if not (0 < te <= t[-1]) or t[0] > 0:
        raise DataError(f"exit time {te * 1e3:.4g} ms is outside the trace, which covers "
                        f"{t[0] * 1e3:.4g} to {t[-1] * 1e3:.4g} ms after ignition")
    q = pr - ev.baseline
    profiles = {kind: velocity_profile(kind, exit_time=te, exit_speed=ve, t=t, pressure=q) for kind in PROFILES}
    if trajectory is not None:
        profiles["trajectory"] = trajectory
    used = chosen_profile(p.velocity_profile, trajectory is not None)
    if used not in profiles:
        raise ValueError(f"velocity profile {used!r} needs a trajectory")
    forces = p.forces
    budgets = {k: impulse_budget(t, q, u, exit_time=te, exit_speed=ve, mass=case.robot_mass, **forces)
               for k, u in profiles.items()}
    masses = tuple(MassRow(name, m, impulse_budget(t, q, profiles[used], exit_time=te, exit_speed=ve, mass=m,
                                                   **forces), stated_robot_fraction(case, m))
                   for name, m in MASSES.items())
    first = p.top_area * trapezoid_between(t, q, 0.0, min(FIRST_MS, t[-1]))
    return CaseResult(case, t, q, ev, profiles, budgets, used, masses, first)
