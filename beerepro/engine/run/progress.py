"""Progress of long sweeps, for a person at a terminal and for a log file.

At a terminal a tqdm bar is drawn on stderr, labelled with the experiment and
its stage; in a log (stderr not a terminal) a plain line is written at each
quarter instead, so ``make all-figures > log`` shows where it is.  Nothing is
printed before ``delay`` seconds, so quick sweeps stay silent.
``BEEREPRO_PROGRESS=0`` turns it off, ``=1`` forces the bar.  Results are
never affected.
"""
from __future__ import annotations

import contextlib
import contextvars
import os
import sys
import time

_LABEL: contextvars.ContextVar[str] = contextvars.ContextVar("beerepro_progress_label", default="sweep")


@contextlib.contextmanager
def labelled(text: str):
    """Label the progress of every sweep started inside the block (``"swim-sweep: run point"``)."""
    token = _LABEL.set(text)
    try:
        yield
    finally:
        _LABEL.reset(token)


class Progress:
    """Counts finished items of one sweep and shows it (see the module docstring)."""

    def __init__(self, total: int, *, label: str | None = None, delay: float = 2.0, stream=None):
        self.total, self.delay = total, delay
        self.label = label or _LABEL.get()
        self.stream = stream if stream is not None else sys.stderr
        self.done = 0
        self.start = time.perf_counter()
        self.shown = False
        self._bar = None
        self._next_quarter = 1
        env = os.environ.get("BEEREPRO_PROGRESS", "")
        tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.enabled = env != "0" and total > 1
        self.as_bar = env == "1" or tty
        if self.enabled and self.as_bar:
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc=self.label, file=self.stream, delay=delay, leave=True,
                             dynamic_ncols=True, unit="pt")

    def update(self, n: int = 1) -> None:
        self.done += n
        if not self.enabled:
            return
        if self._bar is not None:
            self._bar.update(n)
            return
        elapsed = time.perf_counter() - self.start
        quarter = 4 * self.done // max(self.total, 1)
        if quarter >= self._next_quarter:
            self._next_quarter = quarter + 1
            if elapsed >= self.delay:
                self.shown = True
                self.stream.write(f"{self.label}: {self.done}/{self.total} ({100 * self.done // self.total} %), "
                                  f"{elapsed:.0f} s\n")
                self.stream.flush()

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None
