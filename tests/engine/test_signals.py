"""Ctrl-C and SIGTERM end a command in one line, with 130 or 143, and leave nothing behind: during the compiled
eq. 62 kernels (fig-s12), and in a sweep on the serial and the process executor, signalled to the whole process
group (a terminal's Ctrl-C, a scheduler's kill) or to the main process alone."""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time

import pytest

ENV = dict(os.environ, MPLBACKEND="Agg")
MESSAGE = {signal.SIGINT: ("interrupted", 130), signal.SIGTERM: ("terminated", 143)}

# a plug-in analysis that sleeps in each item of a sweep on the chosen executor; each item leaves a file named
# by the pid of the process that runs it, so that the test knows when every worker is busy
POOL_SLEEPER = """
import os, sys, time
from dataclasses import dataclass
from beerepro.cli import main
from beerepro.plugin import Result, analysis
from beerepro.params import quantity

@dataclass(frozen=True)
class P:
    nap: float = quantity("s", "how long each item sleeps")

def nap(x):
    with open(os.path.join(os.environ["BEEREPRO_TEST_MARKS"], str(os.getpid())), "w") as fh:
        fh.write("started")
    time.sleep(x)
    return x

@analysis("test-pool-sleeper", params=P)
def sleeper(ctx):
    res = Result()
    res.add_value("naps", sum(ctx.executor.map(nap, [ctx.params.nap] * 4)), "s")
    return res

main(sys.argv[1:])
"""


def _leftovers(res):
    if not res.exists():
        return []
    return sorted(str(p.relative_to(res)) for p in res.rglob("*")
                  if any(s in p.name for s in (".tmp-", ".old-", ".lock")))


def _said(err: bytes) -> list[str]:
    """stderr without the progress lines ("[1/1] ID …", "label: 3/4 (75 %), 2 s")."""
    lines = [ln.strip() for ln in err.decode(errors="replace").replace("\r", "\n").splitlines()]
    return [ln for ln in lines if ln and not re.match(r"^\[\d+/\d+\] ", ln) and not re.search(r"\d+/\d+ \(\d+ %\)", ln)]


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie not yet reaped by init counts as gone
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def _signal(p, sig, group: bool):
    (os.killpg if group else os.kill)(p.pid, sig)


def _check(p, sig, res, experiment_id, *, within: float):
    t0 = time.monotonic()
    try:
        _, err = p.communicate(timeout=90)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
    what, code = MESSAGE[sig]
    text = err.decode(errors="replace")
    assert p.returncode == code, text[-3000:]
    assert "Traceback" not in text and "Error" not in text, text[-3000:]
    assert _said(err) == [f"{what}; previous results of {experiment_id} kept"], text[-3000:]
    assert _leftovers(res) == []
    assert time.monotonic() - t0 < within, "the command went on computing after the signal"


@pytest.mark.slow
@pytest.mark.parametrize("group", [True, False], ids=["group", "main-only"])
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_during_the_compiled_eq62_kernels_ends_in_one_line(tmp_path, sig, group):
    res = tmp_path / "res"
    p = subprocess.Popen([sys.executable, "-m", "beerepro", "run", "fig-s12", "--force", "--results", str(res)],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=ENV, start_new_session=True)
    try:
        first = p.stderr.readline().decode()
        while " kernels: " in first:  # the first use on this machine compiles the kernels, and says so
            first = p.stderr.readline().decode()
        assert first.startswith("[1/1] fig-s12"), first
        time.sleep(2.0)  # inside the shooting of eq. 62, which takes a few seconds
        assert p.poll() is None, "fig-s12 ended before it was signalled"
        _signal(p, sig, group)
    except BaseException:
        os.killpg(p.pid, signal.SIGKILL)
        raise
    _check(p, sig, res, "fig-s12", within=10)


@pytest.mark.slow
@pytest.mark.parametrize("executor", ["serial", "process"])
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_during_a_sweep_ends_in_one_line_and_stops_the_workers(tmp_path, sig, executor):
    spec = tmp_path / "pool-sleeper.yaml"
    spec.write_text("id: pool-sleeper\ntitle: t\nsource: {section: x}\nanalysis: test-pool-sleeper\n"
                    "params: {nap: 60 s}\n")
    res, marks = tmp_path / "res", tmp_path / "marks"
    marks.mkdir()
    busy = 1 if executor == "serial" else 2
    cmd = [sys.executable, "-c", POOL_SLEEPER, "run", str(spec), "--results", str(res), "--executor", executor,
           "--workers", "2"]
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         env=dict(ENV, BEEREPRO_TEST_MARKS=str(marks)), start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while len(list(marks.iterdir())) < busy:
            assert p.poll() is None, p.stderr.read().decode(errors="replace")[-3000:]
            assert time.monotonic() < deadline, "the sweep's items did not start"
            time.sleep(0.05)
        time.sleep(0.3)
        _signal(p, sig, group=True)
    except BaseException:
        os.killpg(p.pid, signal.SIGKILL)
        raise
    _check(p, sig, res, "pool-sleeper", within=20)  # the items sleep 60 s: the workers were stopped, not awaited
    workers = [int(f.name) for f in marks.iterdir() if int(f.name) != p.pid]
    deadline = time.monotonic() + 10
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(w) for w in workers)


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_signal_during_the_compiled_text_s5_integrator_ends_in_one_line(tmp_path, sig):
    """The Text S5 runs integrate in one compiled call each: the signal is held during it and lands when it
    returns (sent to the main process alone, the case a signal inside numba used to be lost in)."""
    res = tmp_path / "res"
    p = subprocess.Popen([sys.executable, "-m", "beerepro", "run", "swim-sweep", "--force", "--results", str(res)],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=ENV, start_new_session=True)
    try:
        first = p.stderr.readline().decode()
        while first.startswith("compiling"):
            first = p.stderr.readline().decode()
        assert first.startswith("[1/1] swim-sweep"), first
        time.sleep(1.5)  # inside the sweep's runs, one compiled integration after another
        assert p.poll() is None, "swim-sweep ended before it was signalled"
        _signal(p, sig, group=False)
    except BaseException:
        os.killpg(p.pid, signal.SIGKILL)
        raise
    _check(p, sig, res, "swim-sweep", within=15)
