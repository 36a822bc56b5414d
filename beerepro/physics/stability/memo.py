"""A bounded, in-process memo of eq. 62's solves, which are pure functions of their inputs.

Fig. S12's box-corner readings (steady states and runs from rest at the eight corners of the plausible
(R, R', α0) box) depend on the box and the stated constants only, not on the nominal R, R', α0 or on
``visible_change``.  A fragility sample, or a rerun of the dependency pass, that moves only those
would solve the same corners again; here the second solve is a lookup.

The key is a SHA-1 of every coefficient array (name, dtype, shape, bytes) and of the solver options,
so a hit is the very computation it replaces: its result is bit for bit what a fresh solve gives, and
a point's result still depends on nothing but its own inputs.  Callers get a deep copy, so changing a
returned array changes nothing stored.  At most :data:`MAX_ENTRIES` results and :data:`MAX_BYTES`
are kept (least recently used first out).  ``disabled()`` turns it off, for timings.
"""
from __future__ import annotations

import contextlib
import copy
import dataclasses
import hashlib
import threading
from collections import OrderedDict
from typing import Any, Callable

import numpy as np

MAX_ENTRIES = 512  # fig-s12 solves its box corners one corner at a time: a few dozen entries per run
MAX_BYTES = 64 * 2**20

_lock = threading.Lock()
_store: "OrderedDict[str, tuple[Any, int]]" = OrderedDict()
_state = {"enabled": True, "bytes": 0, "hits": 0, "misses": 0}


def key(kind: str, arrays: dict[str, np.ndarray], *options) -> str:
    """The memo key of ``kind`` (the function) on coefficient ``arrays`` with ``options`` (exact reprs)."""
    h = hashlib.sha1(kind.encode())
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(f"|{name}|{a.dtype.str}|{a.shape}|".encode())
        h.update(a.tobytes())
    h.update(repr(options).encode())
    return h.hexdigest()


def _nbytes(value: Any) -> int:
    if isinstance(value, np.ndarray):
        return value.nbytes
    if isinstance(value, (tuple, list)):
        return sum(_nbytes(v) for v in value)
    if dataclasses.is_dataclass(value):
        return sum(_nbytes(getattr(value, f.name)) for f in dataclasses.fields(value))
    return 64


def cached(k: str, compute: Callable[[], Any]) -> Any:
    """``compute()``, or a copy of what it returned for the same key before."""
    if not _state["enabled"]:
        return compute()
    with _lock:
        hit = _store.get(k)
        if hit is not None:
            _store.move_to_end(k)
            _state["hits"] += 1
            return copy.deepcopy(hit[0])
    value = compute()
    size = _nbytes(value)
    with _lock:
        _state["misses"] += 1
        if size <= MAX_BYTES and k not in _store:
            _store[k] = (copy.deepcopy(value), size)
            _state["bytes"] += size
            while len(_store) > MAX_ENTRIES or _state["bytes"] > MAX_BYTES:
                _, (_, s) = _store.popitem(last=False)
                _state["bytes"] -= s
    return value


def clear() -> None:
    with _lock:
        _store.clear()
        _state.update(bytes=0, hits=0, misses=0)


def stats() -> dict[str, int]:
    """Hits, misses, entries and bytes held (for tests and benchmarks)."""
    with _lock:
        return {"hits": _state["hits"], "misses": _state["misses"], "entries": len(_store), "bytes": _state["bytes"]}


@contextlib.contextmanager
def disabled():
    """Solve everything afresh inside the block (timings must not measure lookups)."""
    before = _state["enabled"]
    _state["enabled"] = False
    try:
        yield
    finally:
        _state["enabled"] = before
