"""Locating an error in a spec: the file and line of a key, or the override it came from."""
from __future__ import annotations

from pathlib import Path

from beerepro.engine.spec.yamlio import _line_for
from beerepro.errors import SpecError


def _where(path: Path, lines, loc) -> str:
    line = _line_for(lines, loc)
    return f"{path}:{line}" if line else str(path)


def locate_param_error(exc: SpecError, resolved) -> SpecError:
    """An analysis's check of its params, located: at the caller's override when the value came from one,
    else at the spec file."""
    if exc.where is None and exc.origin is None:
        if exc.param and exc.param in resolved.overrides:
            exc.origin = "override"  # the value came from the caller, not the spec
            exc.args = (exc.one_line(),)
        else:
            exc.locate(str(resolved.path))
    return exc


