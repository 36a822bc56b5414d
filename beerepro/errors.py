"""User-facing errors, shared by every layer.

A :class:`SpecError` is a user mistake (bad YAML, wrong unit, missing data
column...).  The CLI prints its one-line message and exits with status 2;
nothing is written.  Anything else that escapes is a bug and keeps its
traceback.

Errors carry *names*, never command-line spellings: ``param`` is the
parameter or input the mistake concerns, and ``origin`` says where its value
came from (``spec``, ``override`` for a value given at run time, ``input``
for a data file, ``option`` for any other run-time choice).  The command
line renders an override as the flag the user typed (``--set NAME`` or
``--exit-time``); the Python API renders it as ``params['NAME']``.
"""
from __future__ import annotations


class SpecError(Exception):
    """A mistake in a spec, an override or a data file, located for a person.

    ``where`` is ``file[:line]`` and ``key`` the dotted key or column; the
    message reads ``file:line: key: what is wrong``.
    """

    def __init__(self, message: str, *, where: str | None = None, key: str | None = None,
                 param: str | None = None, origin: str | None = None):
        self.message = message
        self.where = where
        self.key = key
        self.param = param
        self.origin = origin
        super().__init__(self.one_line())

    def one_line(self, face=None) -> str:
        """The message in one line; ``face(origin, param)`` may name where a run-time value came from."""
        where = self.where
        if where is None and self.origin in ("override", "option", "input") and self.param:
            where = face(self.origin, self.param) if face else _api_face(self.origin, self.param)
        parts = []
        if where:
            parts.append(str(where))
        if self.key and not (where and self.key == self.param and self.where is None):
            parts.append(str(self.key))
        parts.append(self.message)
        return ": ".join(parts).replace("\n", " ")

    def locate(self, where: str) -> "SpecError":
        """Point an unlocated error at ``where`` (a spec file) and return it."""
        if self.where is None and self.origin is None:
            self.where = where
            self.args = (self.one_line(),)
        return self


def _api_face(origin: str, param: str) -> str:
    return {"override": f"params[{param!r}]", "input": f"inputs[{param!r}]"}.get(origin, f"{param}=")


def override_error(message: str, param: str) -> SpecError:
    """A mistake in a value given at run time for ``param`` (``--set`` or an option)."""
    return SpecError(message, param=param, origin="override", key=param)
