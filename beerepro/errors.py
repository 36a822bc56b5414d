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
                 param: str | None = None, origin: str | None = None, hint: str | None = None):
        self.message = message
        self.hint = hint  # what to do next, by name (a key of API_HINTS): each front end words it
        self.where = where
        self.key = key
        self.param = param
        self.origin = origin
        self.also: list[SpecError] = []  # the other mistakes found in the same pass (:meth:`group`)
        super().__init__(self.one_line())

    @classmethod
    def group(cls, errors: list["SpecError"]) -> "SpecError":
        """One error carrying every mistake found in one pass (a spec with three mistakes gives three
        located lines): the first, with the others in ``also``."""
        first = errors[0]
        first.also = list(errors[1:])
        first.args = ("\n".join(first.lines()),)
        return first

    def lines(self, face=None, hints=None) -> list[str]:
        """Every mistake of this error, one line each (:meth:`one_line` of each)."""
        return [self.one_line(face, hints)] + [e.one_line(face, hints) for e in self.also]

    def one_line(self, face=None, hints=None) -> str:
        """The message in one line; ``face(origin, param)`` may name where a run-time value came from, and
        ``hints`` (default :data:`API_HINTS`) words the next step."""
        where = self.where
        if where is None and self.origin in ("override", "option", "input") and self.param:
            where = face(self.origin, self.param) if face else _api_face(self.origin, self.param)
        parts = []
        if where:
            parts.append(str(where))
        if self.key and not (where and self.key == self.param and self.where is None):
            parts.append(str(self.key))
        message = self.message
        if self.hint:
            message += f" ({(hints or API_HINTS).get(self.hint, self.hint)})"
        parts.append(message)
        return ": ".join(parts).replace("\n", " ")

    def locate(self, where: str) -> "SpecError":
        """Point an unlocated error at ``where`` (a spec file) and return it."""
        if self.where is None and self.origin is None:
            self.where = where
            self.args = ("\n".join(self.lines()),)
        return self


#: The next steps an error may name, as the Python API says them (the CLI has its own words for each).
API_HINTS = {
    "run-all": "run every shipped experiment first: beerepro.run_many([e.id for e in beerepro.experiments()])",
    "update-baseline": "create it with beerepro.report(update_baseline=True)",
    "commit-samples": "sample it again with beerepro.fragility(ID, commit=True)",
    "fit-first": "a fit writes them: beerepro.fit(EXPERIMENT, {'data': FILE})",
    "set-first": "a run with parameters overridden writes them: beerepro.run(EXPERIMENT, params)",
}


def _api_face(origin: str, param: str) -> str:
    return {"override": f"params[{param!r}]", "input": f"inputs[{param!r}]"}.get(origin, f"{param}=")


def override_error(message: str, param: str) -> SpecError:
    """A mistake in a value given at run time for ``param`` (``--set`` or an option)."""
    return SpecError(message, param=param, origin="override", key=param)
