"""Text S3 / Movie S7 / eq. 6: the surface-tension force on the balance beams
as the robot leaves the water, against its weight and maximum lift.  SI units.
"""
from __future__ import annotations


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
