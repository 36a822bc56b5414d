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


class DaskExecutor:
    """A Dask cluster: ``scheduler="tcp://HOST:PORT"``, or a local cluster when none is given.

    Dask is imported only when this executor is used (``pip install
    'beerepro[dask]'``).  Results come back in the order of the items.
    """

    name = "dask"

    def __init__(self, scheduler: str | None = None, workers: int | None = None):
        self.scheduler = scheduler
        self.workers = workers

    def map(self, fn, items):
        items = list(items)
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:  # pragma: no cover - depends on the installation
            from .errors import SpecError

            raise SpecError("the dask executor needs dask[distributed]: pip install 'beerepro[dask]'",
                            where="--executor") from None
        if self.scheduler:
            with Client(self.scheduler) as client:
                return client.gather(client.map(fn, items, pure=False))
        n = self.workers or os.cpu_count() or 1
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            return client.gather(client.map(fn, items, pure=False))


EXECUTORS: dict[str, Callable[..., Executor]] = {
    "serial": SerialExecutor,
    "process": ProcessExecutor,
    "dask": DaskExecutor,
}


def get_executor(name: str = "serial", *, workers: int | None = None, scheduler: str | None = None) -> Executor:
    """Build an executor by name; ``workers`` and ``scheduler`` go to those that take them."""
    from .errors import SpecError

    if name not in EXECUTORS:
        raise SpecError(f"unknown executor {name!r}; choose one of {', '.join(EXECUTORS)}", where="--executor")
    if scheduler and name != "dask":
        raise SpecError("--scheduler goes with --executor dask", where="--scheduler")
    if name == "serial":
        return SerialExecutor()
    if name == "process":
        return ProcessExecutor(workers)
    return DaskExecutor(scheduler, workers)
