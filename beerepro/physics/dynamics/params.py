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

from dataclasses import dataclass, field, fields, replace

import numpy as np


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


@dataclass(frozen=True)
class RobotParams:
    """Every constant of the model (SI). Defaults: see the `assumptions` of experiments/swim.yaml."""

    # fluid and gravity
    fluid_density: float = 1000.0          # rho, kg/m^3
    gravity: float = 9.8                   # g, m/s^2 (Table S2)
    # body (wings excluded)
    body_mass: float = 173e-6              # kg: 175 mg robot minus two 1 mg wings (Table S1)
    body_inertia: tuple[float, float, float] = (8.1e-9, 8.0e-9, 5.4e-9)  # kg m^2 about the COM, body axes
    displaced_volume: float = 43.75e-9     # V_disp, m^3 (25 % of the weight in water, Text S5.3.1)
    buoyancy_height: float = 2e-3          # centre of buoyancy above the COM along z_b, m (l of eq. 62)
    pressure_height: float = 2e-3          # centre of body drag above the COM along z_b, m
    body_areas: tuple[float, float, float] = (120e-6, 120e-6, 94e-6)  # frontal areas S_x, S_y, S_z, m^2
    body_drag_coefficient: float = 1.0     # C_d (Table S2: C_D = 1)
    torque_coefficient: float = 1.0        # C_T of eq. 29
    wetted_area: float = 180e-6            # S_w of eq. 29, m^2 (Table S2)
    moment_arm: float = 3e-3               # r of eq. 29, m
    added_mass_length: float = 5e-3        # l of eq. 31, m (robot width)
    # wing geometry (each wing)
    pivot_offset: float = 1.0e-3           # lateral distance of each stroke pivot from the COM plane, m
    pivot_height: float = 10e-3            # height of the stroke pivots above the COM, m
    root_offset: float = 2.4e-3            # pivot to membrane root along the span, m
    wing_length: float = 7.8e-3            # membrane length R, m
    mean_chord: float = 2.82e-3            # area / length, m
    planform: Planform = field(default_factory=default_planform)
    strips: int = 20                       # N blade elements per wing
    # wing inertia (each wing)
    wing_mass: float = 1e-6                # kg (Table S1)
    wing_cm_span: float = 4.0e-3           # wing COM along the span from the pivot, m
    wing_cm_chord: float = 0.5e-3          # wing COM below the leading edge, m
    wing_inertia_stroke: float = 21.6e-12  # about the stroke axis through the pivot, kg m^2
    wing_inertia_pitch: float = 0.52e-12   # about the pitch axis (leading edge), kg m^2
    actuator_inertia: float = 3.5e-12      # actuator mass reflected to the stroke axis m_a/T^2, kg m^2
    # aerodynamics (eqs. 34, 35, 41)
    lift_coefficient: float = 1.8          # C_L0
    drag_coefficient_min: float = 0.4      # C_D0
    drag_coefficient_max: float = 3.4      # C_Dmax
    cop_gamma: float = 5.0                 # gamma of eq. 41
    wing_added_mass: float = 0.0           # factor on strip-theory wing added mass; 0 = the paper's model
    # flexures, transmission, actuator (eqs. 43-48)
    hinge_stiffness: float = 4e-6          # K_h, N m/rad
    hinge_damping: float = 1e-9            # D_h, N m s/rad
    transmission_stiffness: float = 7e-5   # K_t, N m/rad
    transmission_damping: float = 5e-9     # D_t, N m s/rad
    actuator_amplitude: float = 2.8e-5     # A, N m (right wing +A, left wing -A: mirror-symmetric drive)
    actuator_asymmetry: float = 0.0        # (|A_l| - |A_r|) / A: a manufacturing imbalance, 0 = symmetric
    frequency: float = 10.0                # f, Hz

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
                     "wetted_area", "root_offset", "wing_added_mass"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"{name} must be >= 0, got {v!r}")
        if any(not (v > 0) for v in self.body_inertia):
            raise ValueError("body_inertia must be positive on every axis")
        if self.strips < 1:
            raise ValueError("strips must be >= 1")
        self.planform.validate()
        ci = self.wing_cm_inertia()
        if np.any(ci < -1e-30):
            raise ValueError("wing inertia about the pivot is smaller than the wing mass's own share "
                             f"(m r^2): wing_inertia_stroke >= {self.wing_mass * self.wing_cm_span ** 2:.3g} and "
                             f"wing_inertia_pitch >= {self.wing_mass * self.wing_cm_chord ** 2:.3g} kg m^2 needed")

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
