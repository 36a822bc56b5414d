"""YAML with the line of every key, so each mistake is reported as ``file:line: key: what is wrong``.

A spec is read once into a node graph (PyYAML's composer), checked, then built into Python data:

- the text must be UTF-8 (the first bad byte is located by line);
- nesting deeper than :data:`MAX_DEPTH` is refused while composing, before the recursive composer
  could run out of stack;
- an alias that refers to itself, or aliases that would expand past :data:`MAX_NODES` nodes (a
  "billion laughs" spec), are refused: the size is counted over the shared nodes without expanding
  them, and the line-number pass visits each node once;
- a key given twice in one mapping is an error naming both lines (the last one does not silently win).
"""
from __future__ import annotations

import copy
import hashlib
import re
from collections import OrderedDict

from pathlib import Path
from typing import Any

import yaml

from beerepro.errors import SpecError

MAX_BYTES = 4 * 2**20   # a spec is a few kB; anything this large is not a spec
MAX_DEPTH = 64          # nesting levels of mappings and lists
MAX_NODES = 100_000     # nodes of the spec once every alias is expanded


def clip(value: Any, limit: int = 80) -> str:
    """``repr(value)`` cut to about ``limit`` characters, saying how long it was: errors quote, never dump."""
    text = value if isinstance(value, str) else None
    r = repr(value) if text is None or len(text) <= limit else repr(text[:limit])
    if text is not None and len(text) > limit:
        return f"{r[:-1]}…{r[-1]} ({len(text)} characters)"
    if len(r) > limit + 2:
        return f"{r[:limit]}… ({len(r)} characters)"
    return r


def cut(text: str, limit: int = 120) -> str:
    """The first line of ``text``, cut to ``limit`` characters."""
    first = str(text).splitlines()[0] if str(text) else ""
    return first if len(first) <= limit else f"{first[:limit]}… ({len(first)} characters)"


class _TooDeep(yaml.MarkedYAMLError):
    pass


class _LineLoader(yaml.SafeLoader):
    """A safe loader whose composer refuses nesting deeper than :data:`MAX_DEPTH`."""

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise _TooDeep(problem=f"nested more than {MAX_DEPTH} levels deep", problem_mark=mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def fetch_flow_collection_start(self, TokenClass):  # noqa: N803 - PyYAML's name
        # the scanner looks ahead over every open bracket (quadratic in their number): stop it early
        if self.flow_level >= MAX_DEPTH:
            raise _TooDeep(problem=f"nested more than {MAX_DEPTH} levels deep", problem_mark=self.get_mark())
        super().fetch_flow_collection_start(TokenClass)


def _line(node) -> int:
    return node.start_mark.line + 1


def _check_graph(root, where: str) -> None:
    """Refuse self-referring aliases, expansions past MAX_NODES or MAX_DEPTH, and duplicate keys, without expanding aliases.

    Iterative and memoised over node identity, so shared (aliased) nodes are counted by their expanded
    size but visited once.
    """
    size: dict[int, int] = {}
    height: dict[int, int] = {}
    on_path: set[int] = set()
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        nid = id(node)
        if done:
            on_path.discard(nid)
            kids = _children(node)
            size[nid] = 1 + sum(size[id(k)] for k in kids)
            height[nid] = 1 + max((height[id(k)] for k in kids), default=0)
            if height[nid] > MAX_DEPTH:
                raise SpecError(f"the aliases nest values more than {MAX_DEPTH} levels deep",
                                where=f"{where}:{_line(node)}")
            if size[nid] > MAX_NODES:
                raise SpecError(f"the aliases expand to more than {MAX_NODES} values; a spec is not that large",
                                where=f"{where}:{_line(node)}")
            continue
        if nid in size:
            continue
        if nid in on_path:
            raise SpecError("an alias refers to the value that contains it", where=f"{where}:{_line(node)}")
        on_path.add(nid)
        if isinstance(node, yaml.MappingNode):
            seen: dict[Any, int] = {}
            for k, _ in node.value:
                if not isinstance(k, yaml.ScalarNode):
                    raise SpecError("a key must be a plain name, not a list or mapping", where=f"{where}:{_line(k)}")
                if k.tag == "tag:yaml.org,2002:merge":
                    continue
                if k.value in seen:
                    raise SpecError(f"key given twice (first at line {seen[k.value]})", where=f"{where}:{_line(k)}",
                                    key=clip(k.value, 40).strip("'\""))
                seen[k.value] = _line(k)
        stack.append((node, True))
        stack.extend((k, False) for k in _children(node) if id(k) not in size)


def _children(node) -> list:
    if isinstance(node, yaml.MappingNode):
        return [x for kv in node.value for x in kv]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []


def _compose_lines(node, path=(), out=None, seen=None):
    """Map each key path to its line; a node reached again through an alias is not walked again."""
    out = {} if out is None else out
    seen = set() if seen is None else seen
    out.setdefault(path, _line(node))
    if id(node) in seen:
        return out
    seen.add(id(node))
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            key = k.value
            out[path + (key,)] = _line(k)
            _compose_lines(v, path + (key,), out, seen)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            out[path + (i,)] = _line(v)
            _compose_lines(v, path + (i,), out, seen)
    return out


def _decode(raw: bytes, where: str) -> str:
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise SpecError(f"not UTF-8 text (byte 0x{raw[exc.start]:02x} cannot be decoded); save the spec as UTF-8",
                        where=f"{where}:{line}") from None


def load_yaml(path: Path) -> tuple[Any, dict[tuple, int]]:
    """Parse ``path``; return the data and a map from key path to line number."""
    try:
        with open(path, "rb") as fh:
            raw = fh.read(MAX_BYTES + 1)
    except FileNotFoundError:
        raise SpecError("no such spec file", where=str(path)) from None
    except OSError as exc:
        raise SpecError(f"cannot read spec file ({exc.strerror or type(exc).__name__})", where=str(path)) from None
    if len(raw) > MAX_BYTES:
        raise SpecError(f"larger than {MAX_BYTES // 2**20} MiB: not a spec file", where=str(path))
    key = (str(path), hashlib.sha256(raw).hexdigest())
    if key in _PARSED:  # the same bytes at the same path parse the same: a command that prepares a spec
        _PARSED.move_to_end(key)  # several times (fragility --all, report) parses it once
        return copy.deepcopy(_PARSED[key])
    text = _decode(raw, str(path))
    data, node = _load(text, str(path))
    out = (data, (_compose_lines(node) if node is not None else {}))
    _PARSED[key] = copy.deepcopy(out)
    while len(_PARSED) > 64:
        _PARSED.popitem(last=False)
    return out


#: parsed specs by (path, SHA-256 of the bytes read), most recently used last; callers get deep copies
_PARSED: "OrderedDict[tuple[str, str], tuple[Any, dict]]" = OrderedDict()


def parse_value(text: str, where: str) -> Any:
    """One value typed at run time (``KEY=VALUE``), read as YAML with the same bounds as a spec."""
    if len(text) > MAX_BYTES:
        raise SpecError(f"a value of {len(text)} characters is not a parameter value", where=where)
    if not text.strip():
        return ""
    shared = _SHARED_UNIT.fullmatch(text)
    try:
        if shared:  # "[3, 3.5] Hz", as `show` prints a sweep: one unit for every number of the list
            items = _load(f"[{shared.group(1)}]", where, located=False)[0]
            if isinstance(items, list) and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in items):
                return [f"{x} {shared.group(2).strip()}" for x in items]
        return _load(text, where, located=False)[0]
    except SpecError as exc:
        raise SpecError(f"cannot parse value {clip(text, 60)}: {exc.message}", where=where) from None


#: a list of numbers followed by one unit for all of them
_SHARED_UNIT = re.compile(r"\s*\[([^\[\]]*)\]\s*([^\s\[\]{},:#][^\[\]{},:#]*)")


def _load(text: str, where: str, located: bool = True) -> tuple[Any, Any]:
    """(data, root node) of YAML ``text``; every problem is a SpecError at ``where[:line]``."""
    loader = None
    try:
        loader = _LineLoader(text)
        node = loader.get_single_node()
        if node is None:
            return None, None
        _check_graph(node, where)
        data = loader.construct_document(node)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        line = f":{mark.line + 1}" if mark is not None and located else ""
        raise SpecError(f"invalid YAML: {cut(exc.problem)}", where=f"{where}{line}") from None
    except yaml.reader.ReaderError as exc:
        line = f":{text[:exc.position].count(chr(10)) + 1}" if located else ""
        raise SpecError(f"invalid YAML: the character #x{exc.character:04x} is not allowed in YAML text",
                        where=f"{where}{line}") from None
    except yaml.YAMLError as exc:
        raise SpecError(f"invalid YAML: {cut(exc) or type(exc).__name__}", where=where) from None
    except ValueError as exc:  # an integer of more digits than Python converts, a date out of range
        why = "a number too large to read" if "digits" in str(exc) else cut(exc, 80)
        raise SpecError(f"invalid value ({why})", where=where) from None
    finally:
        if loader is not None:
            loader.dispose()
    return data, node


def _line_for(lines: dict[tuple, int], loc: tuple) -> int | None:
    loc = tuple(loc)
    while loc:
        if loc in lines:
            return lines[loc]
        loc = loc[:-1]
    return lines.get((), None)
