"""Thin adapters: resolved SI params + data -> physics -> Result.  Importing
this package registers every analysis."""
from . import capillary, electrolysis, mass_budget, plate_resistance, surface_tension  # noqa: F401
