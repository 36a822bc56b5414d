"""Kept for imports inside the engine: the errors live in :mod:`beerepro.errors`."""
from ..errors import SpecError, override_error  # noqa: F401
