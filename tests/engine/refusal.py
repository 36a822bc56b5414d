"""One check shared by the bad-input tests and the fuzz suite: a refused input is one line, exit 2, no
traceback, and nothing new on disk."""
from __future__ import annotations

import re
from pathlib import Path

from click.testing import CliRunner

from beerepro.cli import main

#: an error line quotes a few dozen characters of a bad value, and paths; never a file's content
MAX_LINE = 400
PROGRESS = re.compile(r"\[\d+/\d+\] \S+ …$")


def snapshot(root: Path) -> set:
    return {p.relative_to(root) for p in Path(root).rglob("*")}


def refused(args: list[str], watch: Path, *, env: dict | None = None) -> str:
    """Run the CLI with ``args``; assert the refusal contract; return the error line."""
    before = snapshot(watch)
    r = CliRunner().invoke(main, [str(a) for a in args], env=env)
    assert r.exception is None or isinstance(r.exception, SystemExit), \
        f"{type(r.exception).__name__}: {r.exception} for {[str(a)[:80] for a in args]}"
    assert r.exit_code == 2, (r.exit_code, r.output[-500:])
    assert "Traceback" not in r.output
    # "[i/n] ID …" progress lines (shown when stderr is not a terminal) say a run started; they are not errors
    lines = [ln for ln in r.stderr.strip("\n").split("\n") if not PROGRESS.match(ln)]
    # one line per mistake (a spec with several gets them all at once), each an error line
    assert lines and all(ln.startswith("error: ") for ln in lines), r.stderr[:500]
    assert r.stdout == "", r.stdout[:500]
    assert all(len(ln) <= MAX_LINE for ln in lines), f"{max(map(len, lines))}-character error line: {lines[0][:200]}"
    assert snapshot(watch) == before, sorted(map(str, snapshot(watch) - before))[:5]
    return lines[0]
