"""Table S1: the robot's mass budget."""
from __future__ import annotations

from dataclasses import dataclass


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
