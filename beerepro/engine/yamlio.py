"""YAML with the line of every key, so each mistake is reported as ``file:line: key: what is wrong``."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .errors import SpecError


class _LineLoader(yaml.SafeLoader):
    pass


def _compose_lines(node, path=(), out=None):
    out = {} if out is None else out
    out.setdefault(path, node.start_mark.line + 1)
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            key = k.value
            out[path + (key,)] = k.start_mark.line + 1
            _compose_lines(v, path + (key,), out)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            out[path + (i,)] = v.start_mark.line + 1
            _compose_lines(v, path + (i,), out)
    return out


def load_yaml(path: Path) -> tuple[Any, dict[tuple, int]]:
    """Parse ``path``; return the data and a map from key path to line number."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SpecError("no such spec file", where=str(path)) from None
    except OSError as exc:
        raise SpecError(f"cannot read spec file ({exc.strerror})", where=str(path)) from None
    try:
        node = yaml.compose(text, Loader=_LineLoader)
        data = yaml.load(text, Loader=_LineLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        line = f":{mark.line + 1}" if mark is not None else ""
        raise SpecError(f"invalid YAML: {exc.problem}", where=f"{path}{line}") from None
    except yaml.YAMLError as exc:
        raise SpecError(f"invalid YAML: {exc}", where=str(path)) from None
    lines = _compose_lines(node) if node is not None else {}
    return data, lines


def _line_for(lines: dict[tuple, int], loc: tuple) -> int | None:
    loc = tuple(loc)
    while loc:
        if loc in lines:
            return lines[loc]
        loc = loc[:-1]
    return lines.get((), None)


