"""Text S2 / Fig. S4: how tall the gas chamber may be before water enters the
top-plate micro-openings.

Force balance on a water column of radius r above an opening (Text S2):
ρ g h π r² = 2 π r γ cos θc, so h = 2 γ cos θc / (ρ g r).  SI units.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..params import quantity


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


# --------------------------------------------------------------------- the Text S2 analysis as one solve


@dataclass(frozen=True)
class CapillaryParams:
    """Inputs of the Text S2 capillary limit (SI)."""

    surface_tension: float = quantity("mN/m", "γ of the working (soapy) water, Table S2", positive=True, symbol="γ")
    clean_surface_tension: float = quantity("mN/m", "γ of clean water, for comparison", positive=True)
    contact_angle: float = quantity("deg", "θc of water on the top plate", min=0, max=np.pi / 2, symbol="θc")
    water_density: float = quantity("kg/m^3", "ρw", positive=True, symbol="ρw")
    gravity: float = quantity("m/s^2", "g (Table S2)", positive=True, symbol="g")
    chamber_height: float = quantity("mm", "gas chamber height h (Text S2)", positive=True, symbol="h")
    stated_max_radius: float = quantity("um", "the paper's bound on the opening radius for that height",
                                        positive=True)
    opening_radius: float = quantity("um", "the chosen micro-opening radius", positive=True)


@dataclass(frozen=True)
class FluidLimit:
    """The capillary limit for one fluid (SI; angles in rad)."""

    fluid: str
    surface_tension: float
    max_radius: float                  # at the assumed contact angle
    max_radius_wetting: float          # at θc = 0
    backsolved_contact_angle: float    # θc that makes stated_max_radius exact (NaN if none can)
    max_height_at_opening: float
    largest_contact_angle_for_opening: float  # largest θc that still holds h at the chosen opening (NaN if none)


@dataclass(frozen=True)
class CapillaryResult:
    soapy: FluidLimit
    clean: FluidLimit
    stated_bound_possible: bool        # the paper's bound is below the perfectly wetting limit
    opening_holds: bool                # the chosen opening holds the chamber at the assumed θc

    @property
    def fluids(self) -> tuple[FluidLimit, FluidLimit]:
        return (self.soapy, self.clean)


def largest_contact_angle(height: float, radius: float, surface_tension: float, density: float,
                          gravity: float) -> float:
    """Largest θc (rad) at which an opening of ``radius`` still holds ``height``; NaN if none does."""
    c = density * gravity * height * radius / (2.0 * surface_tension)
    return float(np.arccos(c)) if c <= 1.0 else float("nan")


def _fluid(name: str, gamma: float, p: CapillaryParams) -> FluidLimit:
    rho, g, h = p.water_density, p.gravity, p.chamber_height
    try:
        theta_back = contact_angle_for(h, p.stated_max_radius, gamma, rho, g)
    except ValueError:
        theta_back = float("nan")
    return FluidLimit(
        fluid=name, surface_tension=gamma,
        max_radius=max_opening_radius(h, gamma, p.contact_angle, rho, g),
        max_radius_wetting=max_opening_radius(h, gamma, 0.0, rho, g),
        backsolved_contact_angle=theta_back,
        max_height_at_opening=float(max_chamber_height(p.opening_radius, gamma, p.contact_angle, rho, g)),
        largest_contact_angle_for_opening=largest_contact_angle(h, p.opening_radius, gamma, rho, g))


def solve(p: CapillaryParams) -> CapillaryResult:
    """Every number of Text S2: the bound at the assumed θc, the θc the paper's bound needs, the opening's margin."""
    soapy = _fluid("soapy", p.surface_tension, p)
    clean = _fluid("clean", p.clean_surface_tension, p)
    return CapillaryResult(soapy, clean,
                           stated_bound_possible=soapy.max_radius_wetting >= p.stated_max_radius,
                           opening_holds=soapy.max_height_at_opening >= p.chamber_height)
