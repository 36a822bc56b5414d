"""SIGINT and SIGTERM held while a compiled (numba) kernel runs, and delivered between its calls: shared by the
eq. 62 kernels (physics/stability) and the Text S5 integrator (physics/dynamics)."""
from __future__ import annotations

import signal
import threading


class HeldSignals:
    """SIGINT and SIGTERM held while a compiled kernel runs, and delivered between its calls.

    A Python signal handler may run inside numba's dispatcher (while it unpickles, for one); the exception it raises
    there is lost (the run goes on) or turned into ``SystemError: CPUDispatcher(…) returned a result with an
    exception set``.  Inside this block the handlers only note the signal; :meth:`deliver`, called between kernel
    calls, and the end of the block hand it to the handler that was installed, which raises (KeyboardInterrupt, or
    what the command line raises for SIGTERM).  Outside the main thread, or for a signal ignored or left to the
    system's default, nothing changes.
    """

    _SIGNALS = tuple(getattr(signal, n) for n in ("SIGINT", "SIGTERM") if hasattr(signal, n))

    def __enter__(self):
        self.noted: list = []
        self.saved: dict = {}
        if threading.current_thread() is threading.main_thread():
            for s in self._SIGNALS:
                h = signal.getsignal(s)
                if callable(h):
                    self.saved[s] = h
                    signal.signal(s, self._note)
        return self

    def _note(self, signum, frame):
        self.noted.append((signum, frame))

    def _restore(self):
        for s, h in self.saved.items():
            signal.signal(s, h)
        self.saved = {}

    def deliver(self):
        """Hand a signal noted so far to its own handler (which raises), once."""
        if self.noted:
            self._restore()
            signum, frame = self.noted[0]
            self.noted.clear()
            signal.getsignal(signum)(signum, frame)

    def __exit__(self, *exc):
        self._restore()
        self.deliver()  # raised from here, it takes the place of any error of the block
        return False
