"""User-facing errors.

A :class:`SpecError` is a user mistake (bad YAML, wrong unit, missing data
column...).  The CLI prints its one-line message and exits with status 2;
nothing is written.  Anything else that escapes is a bug and keeps its
traceback.
"""
from __future__ import annotations


class SpecError(Exception):
    """A mistake in a spec, an override or a data file, located for a person.

    ``where`` is ``file[:line]`` and ``key`` the dotted key or column; the
    message reads ``file:line: key: what is wrong``.
    """

    def __init__(self, message: str, *, where: str | None = None, key: str | None = None):
        self.message = message
        self.where = where
        self.key = key
        super().__init__(self.one_line())

    def one_line(self) -> str:
        parts = []
        if self.where:
            parts.append(str(self.where))
        if self.key:
            parts.append(str(self.key))
        parts.append(self.message)
        return ": ".join(parts).replace("\n", " ")
