"""Sweep execution behind one small interface.

An executor has ``map(fn, items) -> list`` that returns results in the order
of ``items``.  ``fn`` must be a module-level function (picklable) and must
compute each item on its own, so every executor gives the same table.
"""
from __future__ import annotations

import contextlib
import os
import signal
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Callable, Iterable, Protocol

from beerepro.engine.run.progress import Progress  # noqa: F401  (re-exported: sweeps report through it)
from beerepro.errors import SpecError


class Executor(Protocol):
    name: str
    workers: int | None  # how many items run at once (None: not known, e.g. a remote Dask cluster)

    def map(self, fn: Callable[[Any], Any], items: Iterable[Any]) -> list[Any]: ...


class SerialExecutor:
    name = "serial"
    workers = 1

    def map(self, fn, items):
        items = list(items)
        bar = Progress(len(items))
        out = []
        for x in items:
            out.append(fn(x))
            bar.update()
        bar.close()
        return out


#: the signals a pool's workers leave to the process that started them
_PARENT_SIGNALS = tuple(getattr(signal, n) for n in ("SIGINT", "SIGTERM") if hasattr(signal, n))


def _die_with_parent(parent: int, interval: float = 0.5) -> None:
    """Pool-worker initializer: ignore Ctrl-C and SIGTERM, and exit as soon as the process that started the pool
    is gone.

    A Ctrl-C reaches every process of the terminal's group, and a scheduler's SIGTERM often the whole group too; the
    process that started the pool answers them (one line) and stops its workers, which would otherwise each print a
    traceback.  A SIGKILL of ``beerepro run`` gives the pool no chance to stop its workers; each worker watches
    its parent's pid from a daemon thread and leaves with it.
    """
    import threading

    for s in _PARENT_SIGNALS:
        signal.signal(s, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):  # held by the parent while it started this worker (see ProcessExecutor)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _PARENT_SIGNALS)

    def watch():
        while True:
            if os.getppid() != parent:
                os._exit(1)
            time.sleep(interval)

    threading.Thread(target=watch, name="beerepro-parent-watch", daemon=True).start()


class ProcessExecutor:
    """A local process pool (default: all cores); its workers die with the process that started them."""

    name = "process"

    def __init__(self, workers: int | None = None):
        self.workers = workers or os.cpu_count() or 1

    def map(self, fn, items):
        items = list(items)
        if len(items) <= 1 or self.workers == 1:
            return SerialExecutor().map(fn, items)
        chunk = max(1, len(items) // (4 * self.workers))
        bar = Progress(len(items))
        out = []
        pool = ProcessPoolExecutor(max_workers=min(self.workers, len(items)), initializer=_die_with_parent,
                                   initargs=(os.getpid(),))
        try:
            with _signals_blocked():  # a worker forked with them held ignores them before it unblocks them
                results = pool.map(fn, items, chunksize=chunk)  # submits every item: the workers start here
            for r in results:
                out.append(r)
                bar.update()
        except BaseException:  # Ctrl-C, SIGTERM or a failed item: stop the workers now, not after their items
            _stop(pool)
            raise
        pool.shutdown()
        bar.close()
        return out


@contextlib.contextmanager
def _signals_blocked():
    """SIGINT and SIGTERM held (not lost) in this thread while it starts pool workers; delivered when it ends."""
    if not hasattr(signal, "pthread_sigmask") or threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, _PARENT_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and kill the workers (they ignore SIGINT and SIGTERM), quietly."""
    procs = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        try:
            p.kill()
        except (OSError, ValueError):  # gone already
            pass
    for p in procs:
        p.join(timeout=5)
    # the pool's manager thread closes its wake-up pipe as it ends; the interpreter's exit hook writes to that
    # pipe, and when the two race the exit prints "Exception ignored ... Bad file descriptor". Let it end first.
    manager = getattr(pool, "_executor_manager_thread", None)
    if manager is not None and manager is not threading.current_thread():
        manager.join(timeout=5)
    # and keep that hook (concurrent.futures.process._python_exit) from writing to this pool's pipe at all: the
    # join alone left the race in about one full suite run of two (a private table of the module, looked up
    # defensively: without it the hook runs as before)
    from concurrent.futures import process as cf_process  # function-local: only a stopped pool needs it

    wakeups = getattr(cf_process, "_threads_wakeups", None)
    if manager is not None and wakeups is not None:
        wakeups.pop(manager, None)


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

            raise SpecError("the dask executor needs dask[distributed]: pip install 'beerepro[dask]'",
                            param="executor", origin="option") from None
        if self.scheduler:
            with Client(self.scheduler) as client:
                return self._run(client, fn, items)
        n = self.workers or os.cpu_count() or 1
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            try:
                return self._run(client, fn, items)
            except BaseException:
                import logging

                # the workers stopped while busy, as asked: no warnings about it (one line says what happened)
                logging.getLogger("distributed").setLevel(logging.ERROR)
                raise

    @staticmethod
    def _run(client, fn, items):
        from dask.distributed import as_completed

        futures = client.map(fn, items, pure=False)
        bar = Progress(len(items))
        for _ in as_completed(futures):
            bar.update()
        bar.close()
        return client.gather(futures)


EXECUTORS: dict[str, Callable[..., Executor]] = {
    "serial": SerialExecutor,
    "process": ProcessExecutor,
    "dask": DaskExecutor,
}


def get_executor(name: str = "serial", *, workers: int | None = None, scheduler: str | None = None) -> Executor:
    """Build an executor by name; ``workers`` and ``scheduler`` go to those that take them."""

    if name not in EXECUTORS:
        raise SpecError(f"unknown executor {name!r}; choose one of {', '.join(EXECUTORS)}", param="executor",
                        origin="option")
    if scheduler and name != "dask":
        raise SpecError("a scheduler address goes with the dask executor", param="scheduler", origin="option")
    if name == "serial":
        return SerialExecutor()
    if name == "process":
        return ProcessExecutor(workers)
    return DaskExecutor(scheduler, workers)
