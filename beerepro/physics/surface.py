"""Text S3 / Movie S7 / eq. 6: the surface-tension force on the balance beams
as the robot leaves the water, against its weight and maximum lift.  SI units.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from ..params import integer, quantity


def beam_surface_force(surface_tension: float, beam_length: float, beam_count: int = 1,
                       contact_lines_per_beam: int = 2) -> float:
    """Surface-tension force on ``beam_count`` beams, each wetted along
    ``contact_lines_per_beam`` lines of length ``beam_length``.

    With one beam and two lines this is eq. 6's |F_surf| = 2 γ L.
    """
    return surface_tension * beam_length * beam_count * contact_lines_per_beam


def weight(mass: float, gravity: float) -> float:
    return mass * gravity


def implied_max_lift(surface_force: float, ratio: float) -> float:
    """Maximum lift implied by 'the surface force exceeds the maximum lift by ``ratio`` times'."""
    return surface_force / ratio


def contact_lengths_needed(mass: float, gravity: float, ratio: float, surface_tension: float,
                           beam_length: float) -> float:
    """Beam-lengths of contact line for the implied maximum lift (force ÷ ``ratio``) to equal the weight."""
    return weight(mass, gravity) * ratio / (surface_tension * beam_length)


# --------------------------------------------------------------------- the Text S3 budget as one solve


@dataclass(frozen=True)
class SurfaceParams:
    """Inputs of the Text S3 surface-tension budget (SI)."""

    surface_tension: float = quantity("mN/m", "γ of the soapy water (Table S2)", positive=True, symbol="γ")
    beam_length: float = quantity("mm", "balance beam length L (Table S2)", positive=True, symbol="L")
    beam_count: int = integer("beams whose contact lines pull at once", min=1, max=8)
    contact_lines_per_beam: int = integer("contact lines per beam (2 for both sides)", min=1, max=4)
    robot_mass: float = quantity("mg", "robot mass", positive=True, symbol="m")
    gravity: float = quantity("m/s^2", "g", positive=True, symbol="g")
    lift_ratio: float = quantity("1", "surface force / maximum lift (Movie S7: 2.1)", positive=True)


@dataclass(frozen=True)
class SurfaceReading:
    """One reading of how many beams and contact lines pull (SI)."""

    surface_tension: float
    beam_count: int
    contact_lines_per_beam: int
    surface_force: float     # N
    implied_max_lift: float  # N, surface force ÷ lift_ratio
    weight: float            # N
    lift_to_weight: float
    can_hover: bool          # implied lift > weight


@dataclass(frozen=True)
class SurfaceBudget:
    eq6: SurfaceReading         # eq. 6 as printed: one beam, two contact lines (2γL)
    four_beams: SurfaceReading  # all four beams, both sides (8γL)
    nominal: SurfaceReading     # the params as given
    contact_lengths_needed: float


def reading(p: SurfaceParams) -> SurfaceReading:
    """Surface force n_b · n_l · γ L, the maximum lift it implies, and whether that lift carries the robot."""
    f = beam_surface_force(p.surface_tension, p.beam_length, p.beam_count, p.contact_lines_per_beam)
    w = weight(p.robot_mass, p.gravity)
    lift = implied_max_lift(f, p.lift_ratio)
    return SurfaceReading(p.surface_tension, p.beam_count, p.contact_lines_per_beam, f, lift, w, lift / w,
                          bool(lift > w))


def solve(p: SurfaceParams) -> SurfaceBudget:
    """Eq. 6 as printed, all four beams, the given reading, and the contact length the weight needs."""
    return SurfaceBudget(reading(replace(p, beam_count=1, contact_lines_per_beam=2)),
                         reading(replace(p, beam_count=4, contact_lines_per_beam=2)), reading(p),
                         contact_lengths_needed(p.robot_mass, p.gravity, p.lift_ratio, p.surface_tension,
                                                p.beam_length))
