"""Table S1: the robot's mass budget."""
from __future__ import annotations

from dataclasses import dataclass

from ..params import quantity


@dataclass(frozen=True)
class Component:
    name: str
    quantity: int
    unit_mass: float  # kg (for a range, the low end)
    unit_mass_high: float | None = None  # kg, for a stated range such as adhesive "8 - 15 mg"

    @property
    def total_low(self) -> float:
        return self.quantity * self.unit_mass

    @property
    def total_high(self) -> float:
        return self.quantity * (self.unit_mass_high if self.unit_mass_high is not None else self.unit_mass)


def total_mass(components: list[Component]) -> tuple[float, float]:
    """(low, high) sum of quantity × unit mass over the components (kg)."""
    return sum(c.total_low for c in components), sum(c.total_high for c in components)


@dataclass(frozen=True)
class MassParams:
    """The robot's stated masses (SI)."""

    hover_robot_mass: float = quantity("mg", "robot mass in Movie S1 / the main text", positive=True)
    model_robot_mass: float = quantity("mg", "robot mass m in Table S2", positive=True, symbol="m")


@dataclass(frozen=True)
class MassBudget:
    components: tuple[Component, ...]
    total_low: float          # kg, every range at its low end
    total_high: float         # kg, every range at its high end
    shortfall_hover: float    # hover mass minus the largest sum, kg
    shortfall_model: float    # Table S2 mass minus the largest sum, kg

    @property
    def total_mid(self) -> float:
        return 0.5 * (self.total_low + self.total_high)

    @property
    def total_quantity(self) -> int:
        return sum(c.quantity for c in self.components)


def solve(p: MassParams, components: list[Component]) -> MassBudget:
    """Sum the components (low and high ends) and set the sums against the stated masses."""
    lo, hi = total_mass(components)
    return MassBudget(tuple(components), lo, hi, p.hover_robot_mass - hi, p.model_robot_mass - hi)
