"""Model constants of the Text S5 model, in SI, and the wing planform.

Frames (a convention of this implementation; Fig. S11A is only drawn):
  inertial   z up, gravity along -z.
  body       origin at the body's centre of mass (wings excluded); z_b up when upright,
             y_b along the line of the two wing roots (the right wing on +y_b), x_b = y_b x z_b.
             Roll phi is about x_b, pitch theta about y_b, yaw psi about z_b; R_b = R_z(psi) R_y(theta) R_x(phi) (eq. 20).
  right wing R_r = R_b R_z(alpha_r) R_y(beta_r) (eq. 21), origin at the stroke pivot (0, +pivot_offset, pivot_height)_b.
  left wing  R_l = R_b R_f R_z(alpha_l) R_y(beta_l) (eq. 24), R_f = R_z(180 deg), pivot at (0, -pivot_offset, pivot_height)_b.
  In its own frame a wing's leading edge (its pitch axis) runs along +y from the pivot, the membrane
  spans r in [root_offset, root_offset + wing_length], the chord hangs along -z and the wing normal is +x.
  With R_f a proper rotation, the mirror image (y -> -y) of a right-wing state (alpha, beta) is the
  left-wing state (-alpha, -beta): a mirror-symmetric stroke has alpha_l = -alpha_r and
  beta_l = -beta_r, and the symmetric drive is A_l = -A_r.
"""
from __future__ import annotations

import math

from dataclasses import dataclass, field, fields, replace

import numpy as np

from ...params import integer, quantity


@dataclass(frozen=True)
class Planform:
    """Chord distribution c(r)/c_mean against span fraction r_hat (piecewise linear)."""

    span: tuple[float, ...]
    chord: tuple[float, ...]

    def validate(self) -> None:
        """Raise ValueError unless the outline runs root (0) to tip (1) and closes at the tip."""
        s = np.asarray(self.span, float)
        c = np.asarray(self.chord, float)
        if s.shape != c.shape or s.size < 2:
            raise ValueError("a planform needs at least two (span, chord) stations of equal count")
        if not (np.all(np.isfinite(s)) and np.all(np.isfinite(c))):
            raise ValueError("planform stations must be finite numbers")
        if abs(s[0]) > 1e-9 or abs(s[-1] - 1.0) > 1e-9:
            raise ValueError(f"planform span fractions must run from 0 (root) to 1 (tip); got {s[0]:g} to {s[-1]:g}")
        if np.any(np.diff(s) <= 0):
            raise ValueError("planform span fractions must increase strictly")
        if np.any(c < 0):
            raise ValueError("planform chords must be >= 0")
        if abs(c[-1]) > 1e-9:
            raise ValueError(f"the planform does not close: the chord at the tip is {c[-1]:g}, not 0")
        if np.trapezoid(c, s) <= 0:
            raise ValueError("the planform has zero area")

    def normalized(self) -> "Planform":
        """The same outline scaled so its mean chord (area / length) is 1."""
        s = np.asarray(self.span, float)
        c = np.asarray(self.chord, float)
        m = np.trapezoid(c, s)
        return Planform(tuple(s), tuple(c / m))

    def chord_at(self, r_hat):
        """c(r)/c_mean at span fractions r_hat (mean chord normalised to 1)."""
        n = self.normalized()
        return np.interp(r_hat, n.span, n.chord)


def default_planform() -> Planform:
    """A RoboBee-like outline (chord / mean chord at span fractions; straight leading edge).

    Stations after the CAD planform of the standard RoboBee wing as tabulated in public RoboBee
    models (see experiments/swim.yaml, assumption `planform`): widest near 43 % span, closing at the tip.
    """
    return Planform((0.0, 0.2, 0.43, 0.6, 0.85, 0.95, 1.0), (0.64, 1.09, 1.22, 1.16, 0.82, 0.50, 0.0))


Q = quantity


@dataclass(frozen=True)
class ModelConstants:
    """The constants a spec and the model share name for name (SI), each declared once with its unit and bounds.

    Defaults: see the `assumptions` of experiments/swim.yaml.  :class:`RobotParams` (what the model
    integrates) and :class:`RobotSpec` (the robot as a spec states it) both extend it.
    """

    # fluid and gravity
    fluid_density: float = Q("kg/m^3", "ρ: 1000 water (swimming), 1.2 air (flight)", min=0.0, symbol="ρ",
                             default=1000.0)
    gravity: float = Q("m/s^2", "g (Table S2)", min=0.0, symbol="g", default=9.8)
    # body (wings excluded)
    displaced_volume: float = Q("mm^3", "V_disp of eq. 30", min=0.0, symbol="V_disp",
                                default=43.75e-9)  # 25 % of the weight in water, Text S5.3.1
    buoyancy_height: float = Q("mm", "centre of buoyancy above the COM", min=-20e-3, max=20e-3,
                               default=2e-3)  # along z_b (l of eq. 62)
    pressure_height: float = Q("mm", "centre of body drag above the COM", min=-20e-3, max=20e-3, default=2e-3)
    body_drag_coefficient: float = Q("1", "C_d of eq. 28", min=0.0, symbol="C_d", default=1.0)  # Table S2
    torque_coefficient: float = Q("1", "C_T of eq. 29", min=0.0, symbol="C_T", default=1.0)
    wetted_area: float = Q("mm^2", "S_w of eq. 29 (Table S2)", min=0.0, symbol="S_w", default=180e-6)
    moment_arm: float = Q("mm", "r of eq. 29", min=0.0, symbol="r", default=3e-3)
    added_mass_length: float = Q("mm", "l of eq. 31", min=0.0, symbol="l", default=5e-3)  # robot width
    # wing geometry (each wing)
    pivot_offset: float = Q("mm", "lateral offset of each stroke pivot from the COM", min=0.0, default=1.0e-3)
    pivot_height: float = Q("mm", "stroke pivots above the COM", min=-30e-3, max=30e-3, default=10e-3)
    root_offset: float = Q("mm", "stroke pivot to membrane root", min=0.0, default=2.4e-3)
    wing_length: float = Q("mm", "membrane length R", positive=True, symbol="R", default=7.8e-3)
    mean_chord: float = Q("mm", "wing area / R", positive=True, default=2.82e-3)
    strips: int = integer("N blade elements per wing", min=1, max=400, symbol="N", default=20)
    # wing inertia (each wing)
    wing_mass: float = Q("mg", "each wing with its hinge (Table S1)", positive=True, default=1e-6)
    wing_cm_span: float = Q("mm", "wing COM from the pivot along the span", min=0.0, default=4.0e-3)
    wing_cm_chord: float = Q("mm", "wing COM behind (below) the leading edge", min=0.0, default=0.5e-3)
    wing_inertia_stroke: float = Q("mg*mm^2", "wing inertia about the stroke axis", positive=True,
                                   default=21.6e-12)  # through the pivot
    wing_inertia_pitch: float = Q("mg*mm^2", "wing inertia about the pitch axis", positive=True,
                                  default=0.52e-12)  # the leading edge
    actuator_inertia: float = Q("mg*mm^2", "actuator mass reflected to the stroke axis (m_a/T²)", min=0.0,
                                default=3.5e-12)
    # aerodynamics (eqs. 34, 35, 41)
    lift_coefficient: float = Q("1", "C_L0 of eq. 34", min=0.0, symbol="C_L0", default=1.8)
    drag_coefficient_min: float = Q("1", "C_D0 of eq. 35", min=0.0, symbol="C_D0", default=0.4)
    drag_coefficient_max: float = Q("1", "C_Dmax of eq. 35", min=0.0, symbol="C_Dmax", default=3.4)
    cop_gamma: float = Q("1", "γ of eq. 41", positive=True, symbol="γ", default=5.0)
    wing_added_mass: float = Q("1", "factor on strip-theory wing added mass (0 = the paper's model)", min=0.0,
                               max=10.0, default=0.0)
    # flexures, transmission, actuator (eqs. 43-48)
    hinge_stiffness: float = Q("uN*m/rad", "K_h of eqs. 43-44", positive=True, symbol="K_h", default=4e-6)
    hinge_damping: float = Q("nN*m*s/rad", "D_h of eqs. 43-44", min=0.0, symbol="D_h", default=1e-9)
    hinge_stop: float = Q("deg", "|β| beyond which the hinge meets its stop (absent: no stop, the paper's model)",
                          positive=True, default=float("inf"))  # not in the paper; a departure (docs/dynamics.md)
    hinge_stop_stiffness: float = Q("uN*m/rad", "stiffness of the one-sided stop spring beyond hinge_stop "
                                    "(0: no stop, the paper's model)", min=0.0, default=4e-3)
    transmission_stiffness: float = Q("uN*m/rad", "K_t of eqs. 47-48", min=0.0, symbol="K_t", default=7e-5)
    transmission_damping: float = Q("nN*m*s/rad", "D_t of eqs. 47-48", min=0.0, symbol="D_t", default=5e-9)
    actuator_amplitude: float = Q("uN*m", "A of eqs. 45-46 (right +A, left -A); 0 = no drive", min=0.0,
                                  symbol="A", default=2.8e-5)  # mirror-symmetric drive
    actuator_asymmetry: float = Q("1", "(|A_l| - |A_r|)/A, a drive imbalance; 0 = symmetric", min=-1.0, max=1.0,
                                  default=0.0)  # a manufacturing imbalance
    frequency: float = Q("Hz", "f, drive frequency (eqs. 45-46)", positive=True, max=2000.0, symbol="f",
                         default=10.0)


@dataclass(frozen=True)
class RobotParams(ModelConstants):
    """Every constant of the model (SI): the shared constants plus the body as the equations use it."""

    body_mass: float = 173e-6              # kg: 175 mg robot minus two 1 mg wings (Table S1)
    body_inertia: tuple[float, float, float] = (8.1e-9, 8.0e-9, 5.4e-9)  # kg m^2 about the COM, body axes
    body_areas: tuple[float, float, float] = (120e-6, 120e-6, 94e-6)  # frontal areas S_x, S_y, S_z, m^2
    planform: Planform = field(default_factory=default_planform)

    def validate(self) -> None:
        """Raise ValueError naming the first constant that makes no physical sense."""
        if not self.fluid_density >= 0:
            raise ValueError(f"fluid_density must be >= 0, got {self.fluid_density!r}")
        if not self.frequency > 0:
            raise ValueError(f"frequency must be > 0, got {self.frequency!r}")
        for name in ("body_mass", "wing_mass", "wing_length", "mean_chord", "wing_inertia_stroke",
                     "wing_inertia_pitch"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be > 0, got {v!r}")
        for name in ("gravity", "displaced_volume", "hinge_stiffness", "hinge_damping", "transmission_stiffness",
                     "transmission_damping", "actuator_inertia", "added_mass_length", "moment_arm",
                     "wetted_area", "root_offset", "wing_added_mass", "hinge_stop_stiffness"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"{name} must be >= 0, got {v!r}")
        if not self.hinge_stop > 0:
            raise ValueError(f"hinge_stop must be > 0 (absent or inf: no stop), got {self.hinge_stop!r}")
        if any(not (v > 0) for v in self.body_inertia):
            raise ValueError("body_inertia must be positive on every axis")
        if self.strips < 1:
            raise ValueError("strips must be >= 1")
        self.planform.validate()
        ci = self.wing_cm_inertia()
        # named first, so that the error is traced to the parameter (and to the override that gave it)
        for k, name, share in ((2, "wing_inertia_stroke", self.wing_mass * self.wing_cm_span ** 2),
                               (1, "wing_inertia_pitch", self.wing_mass * self.wing_cm_chord ** 2)):
            if ci[k] < -1e-30:
                raise ValueError(f"{name} must be >= {share:.3g} kg m^2: a wing's inertia about the pivot is at "
                                 "least its mass's own share m r^2 (parallel-axis theorem)")

    def wing_cm_inertia(self) -> np.ndarray:
        """Principal inertia of a wing about its own COM in wing axes (x normal, y span, z chord), kg m^2.

        From the stated inertias about the stroke (z) and pitch (y) axes by the parallel-axis theorem;
        the normal axis by the thin-plate rule I_x = I_y + I_z.
        """
        iy = self.wing_inertia_pitch - self.wing_mass * self.wing_cm_chord ** 2
        iz = self.wing_inertia_stroke - self.wing_mass * self.wing_cm_span ** 2
        return np.array([iy + iz, iy, iz])

    @property
    def total_mass(self) -> float:
        return self.body_mass + 2 * self.wing_mass

    def with_(self, **kw) -> "RobotParams":
        return replace(self, **kw)

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in fields(cls))


def body_added_inertia(fluid_density: float, body_length: float, area_x: float, area_y: float) -> tuple[float, float]:
    """The body's rotational added inertia in a fluid (kg m^2) about x_b (roll) and y_b (pitch): a model variant,
    not the paper's model, which has none (Text S5.3.1 gives the body translational added mass only).

    Each side of the body is taken as a flat plate of height ``body_length`` along z_b turning about its
    middle. In potential flow an ellipse of semi-axes a, b turning in its plane of motion carries an added
    moment of inertia (π/8) ρ (a² − b²)² per unit span (Newman, Marine Hydrodynamics, 1977: the ellipse's added-mass coefficients); a plate
    (b → 0) of chord L carries π ρ L⁴ / 128, so a plate of area S = L w carries π ρ L³ S / 128. Pitch (about
    y_b) moves the side normal to x_b (area S_x) broadside, roll moves the side normal to y_b (S_y).
    """
    k = math.pi * fluid_density * body_length ** 3 / 128.0
    return k * area_y, k * area_x


@dataclass(frozen=True)
class RobotSpec(ModelConstants):
    """The robot as a spec states it: the whole robot's mass, and body inertia and areas axis by axis."""

    robot_mass: float = Q("mg", "whole robot (body + 2 wings)", positive=True, symbol="m", default=175e-6)
    body_inertia_xx: float = Q("kg*m^2", "body inertia about x_b (roll)", positive=True, default=8.1e-9)
    body_inertia_yy: float = Q("kg*m^2", "body inertia about y_b (pitch)", positive=True, default=8.0e-9)
    body_inertia_zz: float = Q("kg*m^2", "body inertia about z_b (yaw)", positive=True, default=5.4e-9)
    body_area_x: float = Q("mm^2", "frontal area normal to x_b", min=0.0, default=120e-6)
    body_area_y: float = Q("mm^2", "frontal area normal to y_b", min=0.0, default=120e-6)
    body_area_z: float = Q("mm^2", "frontal area normal to z_b (top plate, Table S2)", min=0.0, symbol="S_z",
                           default=94e-6)

    def robot_params(self, planform: Planform | None = None) -> RobotParams:
        """The model's constants (body mass = robot_mass - 2 wing_mass), checked: ValueError naming the
        first constant that makes no physical sense."""
        if self.robot_mass <= 2 * self.wing_mass:
            raise ValueError("robot_mass must exceed the two wings' mass (2 × wing_mass)")
        shared = {f.name: getattr(self, f.name) for f in fields(ModelConstants)}
        P = RobotParams(**shared, body_mass=self.robot_mass - 2 * self.wing_mass,
                        body_inertia=(self.body_inertia_xx, self.body_inertia_yy, self.body_inertia_zz),
                        body_areas=(self.body_area_x, self.body_area_y, self.body_area_z),
                        planform=planform or default_planform())
        P.validate()
        return P
