"""What an analysis of one's own needs, in one stable place: ``from beerepro.plugin import analysis, figure,
Input, Result``.  The engine's layout behind these names may change; these names do not.

An analysis registered here (a module listed in the ``beerepro.analyses`` entry-point group of a package)
runs through the engine like a shipped one: its spec is checked and converted to SI, its claims judged.
"""
from __future__ import annotations

from beerepro.engine.spec.registry import Input, analysis, figure
from beerepro.engine.store.result import Result, Value
from beerepro.errors import SpecError
from beerepro.params import integer, quantity

__all__ = ["Input", "Result", "SpecError", "Value", "analysis", "figure", "integer", "quantity"]
