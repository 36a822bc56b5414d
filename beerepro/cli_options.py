"""What the commands of the `beerepro` CLI share: the options, the one-line rendering of errors
(:func:`user_errors`), the ``--set`` parser and the outcome line.  Imports neither the group nor a command.
"""
from __future__ import annotations

import errno
import functools
import signal
import sys
import threading
from pathlib import Path

import click

from . import api
from .api import SpecError
from .cli_text import _claims_records

# how this invocation's run-time values were given: parameter name -> flag as typed
_FLAGS: dict[str, str] = {}
# the experiment being computed, for the message on Ctrl-C
_RUNNING: list[str] = []


def _face(origin: str, param: str) -> str:
    if param in _FLAGS:
        return _FLAGS[param]
    if origin == "override":
        return f"--set {param}"
    return f"--{param.replace('_', '-')}"


#: The next steps an error may name (:data:`beerepro.errors.API_HINTS`), as commands to type.
CLI_HINTS = {
    "run-all": "run `beerepro run --all` first",
    "update-baseline": "create it with `beerepro report --update-baseline`",
    "commit-samples": "sample it again with `beerepro fragility ID --commit`",
    "fit-first": "a fit writes them: `beerepro fit EXPERIMENT --data FILE`",
    "set-first": "a run with parameters overridden writes them: `beerepro run EXPERIMENT --set NAME=VALUE`",
}


class Terminated(KeyboardInterrupt):
    """SIGTERM (kill, systemd, a batch scheduler), raised where Ctrl-C raises KeyboardInterrupt, so that every
    clean-up that runs on Ctrl-C (temporary folders, locks, pool workers) runs on it too."""


def _on_sigterm(signum, frame):
    raise Terminated()


def catch_signals():
    """Make SIGTERM raise :class:`Terminated` in the main thread (Python's default is to die with no clean-up and
    no word); returns the handler it replaced (to put back), or None.  SIGINT keeps Python's KeyboardInterrupt; a
    signal this process was started ignoring (``nohup``) stays ignored."""
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "SIGTERM"):
        return None
    old = signal.getsignal(signal.SIGTERM)
    if old is signal.SIG_IGN or old is _on_sigterm:
        return None
    signal.signal(signal.SIGTERM, _on_sigterm)
    return old


def _interrupt_behind(exc: BaseException) -> KeyboardInterrupt | None:
    """The KeyboardInterrupt (or :class:`Terminated`) an error was raised from, if any."""
    seen = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, KeyboardInterrupt):
            return exc
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return None


def _interrupted(exc: KeyboardInterrupt):
    which = f" of {_RUNNING[-1]}" if _RUNNING else ""
    what = "terminated" if isinstance(exc, Terminated) else "interrupted"
    click.echo(f"{what}; previous results{which} kept", err=True)
    sys.exit(143 if isinstance(exc, Terminated) else 130)


def user_errors(fn):
    """Turn a user mistake into one line on stderr (one per mistake, when several were found at once) and
    exit status 2; Ctrl-C and SIGTERM into one line and 130 or 143 (128 + the signal's number)."""

    @functools.wraps(fn)
    def wrapper(*a, **kw):
        replaced = catch_signals()
        try:
            empty = [k for k, v in kw.items() if isinstance(v, _EmptyPath)]
            if empty:  # click reads "" as the current folder; a user who typed nothing meant no folder
                raise SpecError("an empty path names no folder (give one, or leave the option out)",
                                where=f"--{empty[0].replace('_', '-')}")
            return fn(*a, **kw)
        except SpecError as exc:
            for line in exc.lines(_face, CLI_HINTS):
                click.echo(f"error: {line}", err=True)
            sys.exit(2)
        except OSError as exc:
            if exc.errno != errno.ENAMETOOLONG:
                raise
            name = str(exc.filename or "")
            shown = name if len(name) <= 60 else f"{name[:30]}…{name[-20:]} ({len(name)} characters)"
            click.echo(f"error: {shown}: a file name too long for this system", err=True)
            sys.exit(2)
        except KeyboardInterrupt as exc:
            _interrupted(exc)
        except SystemError as exc:
            # a signal whose handler ran inside a compiled (numba) call: the interrupt is this error's cause
            cause = _interrupt_behind(exc)
            if cause is None:
                raise
            _interrupted(cause)
        finally:
            _FLAGS.clear()
            _RUNNING.clear()
            if replaced is not None:  # a command called in-process (a test's CliRunner) leaves SIGTERM as it was
                signal.signal(signal.SIGTERM, replaced)

    return wrapper


def parse_assignment(text: str, flag: str = "--set") -> tuple[str, object]:
    """``KEY=VALUE`` as typed after ``--set``; VALUE is read as YAML (numbers, lists, unit strings)."""
    key, eq, val = text.partition("=")
    key = key.strip()
    if not eq or not key:
        raise SpecError("expected KEY=VALUE", where=flag, key=text if len(text) <= 60 else f"{text[:60]}…")
    return key, parse_value(val, f"{flag} {key}")


def parse_value(text: str, where: str):
    return api.parse_value(text, where)  # bounded like a spec; quotes only the start of a bad value


def _overrides(pairs) -> dict:
    out = {}
    for text in pairs:
        k, v = parse_assignment(text)
        out[k] = v
        _FLAGS[k] = f"--set {k}"
    return out


set_option = click.option("--set", "sets", multiple=True, metavar="KEY=VALUE",
                          help="Override a parameter or assumption (VALUE is YAML; units allowed), "
                               "or a sweep: 'sweep.NAME=[1, 2]'. Repeatable.")
class _EmptyPath:
    """What an option given as an empty string becomes, so that the command refuses it in one line."""


def _path_or_empty(ctx, param, value):
    if value is None:
        return None
    return _EmptyPath() if str(value) == "" else Path(value)


results_option = click.option("--results", "results", type=click.Path(file_okay=False, path_type=str),
                              callback=_path_or_empty,
                              default=None, help="Results root: a run of the shipped spec writes DIR/ID/, one with --set (or a spec of "
                                   "your own with a shipped id) DIR/runs/ID-<hash>/, a fit DIR/user/ID/ (default: results/ of the project you are in, "
                                   "i.e. the nearest folder upwards holding experiments/*.yaml, else ./results).")
force_option = click.option("--force", is_flag=True, help="Rerun even if the results are up to date.")
executor_options = [
    click.option("--executor", type=click.Choice(["serial", "process", "dask"]), default="serial",
                 show_default=True,
                 help="How sweep points are run: in this process, a local process pool, or a Dask cluster."),
    click.option("--workers", type=click.IntRange(min=1), default=None,
                 help="Processes for --executor process / a local Dask cluster (default: all cores)."),
    click.option("--scheduler", default=None, metavar="tcp://HOST:PORT",
                 help="Dask scheduler address (with --executor dask; default: start a local cluster)."),
]


def with_executor(fn):
    for opt in reversed(executor_options):
        fn = opt(fn)
    return fn


json_option = click.option("--json", "as_json", is_flag=True, help="Print machine-readable JSON on stdout.")


def _echo_json(obj) -> None:
    import json

    click.echo(json.dumps(obj, indent=2, default=str, allow_nan=False))


def _complete_ids(ctx, param, incomplete):
    """Shell completion of experiment ids (see the README for enabling completion)."""
    fits_only = ctx.command.name == "fit"
    return [e.id for e in api.experiments() if e.id.startswith(incomplete) and (e.takes_data or not fits_only)]


def _outcome_record(out) -> dict:
    return {"id": out.id, "status": out.status, "outdir": str(out.outdir) if out.outdir else None,
            "wall_time_s": out.wall_time_s, "verdicts": out.verdict_counts(), "claims": _claims_records(out.claims)}


def _print_outcome(out):
    if out.status == "up-to-date":
        click.echo(f"{out.id}: up to date ({out.outdir}); use --force to rerun")
        return
    counts = out.verdict_counts()
    text = ", ".join(f"{n} {v}" for v, n in counts.items()) if counts else "no claims"
    click.echo(f"{out.id}: done in {out.wall_time_s:.2f} s -> {out.outdir}  ({text})")
