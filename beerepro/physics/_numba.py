"""numba's ``njit`` when numba is installed, else a decorator that leaves the function as plain Python.

The compiled kernels of Text S5 and of eq. 62 are written so that the same source runs either way;
``available()`` says which one runs.

numba's on-disk cache (``cache=True``) is keyed by each function's own source file only: a kernel
that calls a kernel of another file keeps its stale compiled copy when that file changes.
``cache_dir`` and ``caching_in`` give a group of kernel files one cache directory named by a hash
of all their sources, so that any edit to any of them compiles the group afresh.
"""
from __future__ import annotations

import contextlib
import glob
import hashlib
import os

try:  # pragma: no cover - depends on the installation
    from numba import njit

    _HAVE_NUMBA = True
except ImportError:  # pragma: no cover
    _HAVE_NUMBA = False

    def njit(*a, **k):
        def deco(f):
            return f
        return deco(a[0]) if a and callable(a[0]) else deco


def available() -> bool:
    return _HAVE_NUMBA


def cache_dir(anchor: str, sources: tuple[str, ...]) -> str:
    """The cache directory of the kernel files ``sources`` (beside ``anchor``): under NUMBA_CACHE_DIR when it
    is set, else the package's ``__pycache__``, named by the SHA-1 of the files (and of this one)."""
    here = os.path.dirname(os.path.abspath(anchor))
    h = hashlib.sha1()
    for name in (*sources, os.path.abspath(__file__)):
        with open(os.path.join(here, name), "rb") as fh:
            h.update(fh.read())
    root = os.environ.get("NUMBA_CACHE_DIR") or os.path.join(here, "__pycache__")
    return os.path.join(root, f"numba-{h.hexdigest()[:16]}")


@contextlib.contextmanager
def caching_in(path: str):
    """Functions decorated with ``njit(cache=True)`` inside this block cache to ``path``."""
    if not _HAVE_NUMBA:  # pragma: no cover
        yield
        return
    from numba.core import config

    old = config.CACHE_DIR
    config.CACHE_DIR = path
    try:
        yield
    finally:
        config.CACHE_DIR = old


def cached(path: str, prefix: str) -> bool:
    """True if the cache at ``path`` holds an index of a function whose file.name starts with ``prefix``."""
    return bool(glob.glob(os.path.join(path, "**", prefix + "*.nbi"), recursive=True))


@contextlib.contextmanager
def compile_progress(label: str, modules: tuple, *, every: float = 10.0, stream=None):
    """While the block compiles the numba kernels of ``modules`` (module objects), say how far along it is.

    One line when it starts, then a line every ``every`` seconds with the package's own functions compiled
    so far against those the modules define (numba compiles a kernel and everything it calls in one go, so
    the functions done are the only measure of progress it gives), and one line with the total time.  Enter
    it only when numba's cache is missing (it prints its first line either way)."""
    import sys
    import threading
    import time

    stream = stream if stream is not None else sys.stderr
    if not _HAVE_NUMBA:  # pragma: no cover
        yield
        return
    from numba.core import event
    from numba.core.registry import CPUDispatcher

    names = {m.__name__ for m in modules}
    total = len({id(v) for m in modules for v in vars(m).values()
                 if isinstance(v, CPUDispatcher) and getattr(v.py_func, "__module__", "") in names})
    done: set[str] = set()

    class _Count(event.Listener):
        def on_start(self, ev):
            pass

        def on_end(self, ev):
            d = ev.data.get("dispatcher") if isinstance(ev.data, dict) else None
            f = getattr(d, "py_func", None)
            if f is not None and getattr(f, "__module__", "") in names:
                done.add(f"{f.__module__}.{f.__qualname__}")

    start = time.perf_counter()
    stop = threading.Event()

    def say(text):
        stream.write(text + "\n")
        stream.flush()

    def beat():
        while not stop.wait(every):
            say(f"{label}: {min(len(done), total)} of the {total} functions compiled, {time.perf_counter() - start:.0f} s")

    say(f"{label}: compiling, {total} functions defined (first use on this machine; numba's cache keeps them for "
        "later runs)…")
    listener = _Count()
    event.register("numba:compile", listener)
    ticker = threading.Thread(target=beat, daemon=True)
    ticker.start()
    try:
        yield
    finally:
        stop.set()
        ticker.join()
        event.unregister("numba:compile", listener)
    rest = " (a function none of the kernels calls is compiled when first used)" if len(done) < total else ""
    say(f"{label}: compiled {len(done)} functions in {time.perf_counter() - start:.0f} s{rest}")
