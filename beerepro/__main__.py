"""`python -m beerepro`: the same command line as the `beerepro` script."""
import signal
import sys


def _start() -> None:
    """Import the command line and run it; a Ctrl-C or SIGTERM while it is still being imported (nothing written
    yet) ends in one line too.  Once a command runs, :func:`beerepro.cli_options.user_errors` handles both."""
    if hasattr(signal, "SIGTERM") and signal.getsignal(signal.SIGTERM) is signal.SIG_DFL:
        signal.signal(signal.SIGTERM, lambda signum, frame: _leave("terminated", 143))
    try:  # start-up time: the import takes most of a second, and a signal during it must end in one line
        from beerepro.cli import main
    except KeyboardInterrupt:
        _leave("interrupted", 130)
    main()


def _leave(what: str, status: int) -> None:
    print(f"{what}; nothing was run", file=sys.stderr)
    sys.exit(status)


if __name__ == "__main__":  # pragma: no cover
    _start()
