"""The grammar of claim-note templates, ``{NAME|UNIT:FORMAT}``: checked when a spec is read, filled by the
claims after the run (:func:`beerepro.engine.claims.claims.render_note`)."""
from __future__ import annotations

import re

from beerepro.errors import SpecError

_FIELD = re.compile(r"\{([A-Za-z_][A-Za-z0-9_]*)(?:\|([^:{}]+))?(?::([^{}]*))?\}")


#: the widest field and the most digits a note may ask for (a note is a sentence, not a 1 GB string)
MAX_NOTE_WIDTH, MAX_NOTE_PRECISION = 40, 17
# Python's format-spec mini-language: [[fill]align][sign][z][#][0][width][grouping][.precision][type]
_FORMAT_SPEC = re.compile(r"(?:.?[<>=^])?[+\- ]?z?#?0?(?P<width>\d+)?[_,]?(?:\.(?P<precision>\d+))?"
                          r"[bcdeEfFgGnosxX%]?", re.DOTALL)


def _check_format(field: str, name: str, fmt: str, where: str, key: str) -> None:
    m = _FORMAT_SPEC.fullmatch(fmt)
    if m is None:
        raise SpecError(f"note field {field!r}: {fmt!r} is not a format spec (e.g. .1f, .3g)", where=where, key=key)
    for part, bound in (("width", MAX_NOTE_WIDTH), ("precision", MAX_NOTE_PRECISION)):
        if m.group(part) is not None and int(m.group(part)) > bound:
            raise SpecError(f"note field {field!r}: {part} {m.group(part)} is more than {bound}", where=where, key=key)


def _numeric_param(adef, name: str) -> bool:
    return name in adef.params and adef.params[name].kind in ("quantity", "int")


def check_note_template(template: str, adef, where: str, key: str) -> None:
    """What of a note template can be checked before the run: every field's format spec (syntax, and
    width and precision bounded), and that a field naming a parameter names a number (a quantity or an
    int).  A name that is no parameter must be a computed value, which is known only after the run."""
    for m in _FIELD.finditer(template):
        name, fmt = m.group(1), m.group(3) or "g"
        _check_format(m.group(0), name, fmt, where, key)
        if name in adef.params and not _numeric_param(adef, name):
            raise SpecError(f"note names parameter {name!r}, a {adef.params[name].kind}, which is not a number "
                            f"to show", where=where, key=key)
        try:
            format(1 if name in adef.params and adef.params[name].kind == "int" else 0.5, fmt)
        except (ValueError, TypeError):
            raise SpecError(f"note field {m.group(0)!r}: format {fmt!r} cannot show a number", where=where,
                            key=key) from None


