"""Text S2 / Fig. S4: how tall the gas chamber may be before water enters the
top-plate micro-openings.

Force balance on a water column of radius r above an opening (Text S2):
ρ g h π r² = 2 π r γ cos θc, so h = 2 γ cos θc / (ρ g r).  SI units.
"""
from __future__ import annotations

import numpy as np


def max_chamber_height(radius, surface_tension: float, contact_angle: float, density: float, gravity: float):
    """Largest chamber height h (m) that capillary pressure can hold (Text S2, eq. for h(r))."""
    r = np.asarray(radius, dtype=float)
    if np.any(r <= 0):
        raise ValueError("radius must be positive")
    return 2.0 * surface_tension * np.cos(contact_angle) / (density * gravity * r)


def max_opening_radius(height: float, surface_tension: float, contact_angle: float, density: float,
                       gravity: float) -> float:
    """Inverse use: the largest opening radius (m) for a chamber of height ``height``."""
    if height <= 0:
        raise ValueError("height must be positive")
    return 2.0 * surface_tension * np.cos(contact_angle) / (density * gravity * height)


def contact_angle_for(height: float, radius: float, surface_tension: float, density: float,
                      gravity: float) -> float:
    """Back-solve θc (rad) such that an opening of ``radius`` just holds a chamber of ``height``.

    cos θc = ρ g h r / (2 γ).  Raises if no angle can (cos θc > 1): even a
    perfectly wetting surface would then leak.
    """
    c = density * gravity * height * radius / (2.0 * surface_tension)
    if c > 1.0:
        raise ValueError(f"no contact angle works: cos θc would be {c:.3f} > 1")
    return float(np.arccos(c))


def capillary_pressure(radius, surface_tension: float, contact_angle: float):
    """Young–Laplace pressure 2 γ cos θc / r (Pa) across a circular opening."""
    return 2.0 * surface_tension * np.cos(contact_angle) / np.asarray(radius, dtype=float)


def hydrostatic_pressure(height, density: float, gravity: float):
    """ρ g h (Pa)."""
    return density * gravity * np.asarray(height, dtype=float)
