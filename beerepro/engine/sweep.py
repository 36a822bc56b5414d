"""Sweep execution behind one small interface.

An executor has ``map(fn, items) -> list`` that returns results in the order
of ``items``.  ``fn`` must be a module-level function (picklable) and must
compute each item on its own, so every executor gives the same table.
"""
from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Callable, Iterable, Protocol


class Executor(Protocol):
    name: str

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]: ...


class SerialExecutor:
    name = "serial"

    def map(self, fn, items):
        return [fn(x) for x in items]


class ProcessExecutor:
    """A local process pool (default: all cores)."""

    name = "process"

    def __init__(self, workers: int | None = None):
        self.workers = workers or os.cpu_count() or 1

    def map(self, fn, items):
        items = list(items)
        if len(items) <= 1 or self.workers == 1:
            return [fn(x) for x in items]
        chunk = max(1, len(items) // (4 * self.workers))
        with ProcessPoolExecutor(max_workers=min(self.workers, len(items))) as pool:
            return list(pool.map(fn, items, chunksize=chunk))


EXECUTORS: dict[str, Callable[..., Executor]] = {
    "serial": SerialExecutor,
    "process": ProcessExecutor,
}


def get_executor(name: str = "serial", **options) -> Executor:
    try:
        factory = EXECUTORS[name]
    except KeyError:
        from .errors import SpecError

        raise SpecError(f"unknown executor {name!r}; choose one of {', '.join(EXECUTORS)}", where="--executor") from None
    return factory(**options)
