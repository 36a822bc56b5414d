"""Nothing lost: ids checked up front, foreign folders never replaced,
fits kept under user/, concurrent writers, leftovers tidied, Ctrl-C."""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

import beerepro
from beerepro.errors import SpecError

from ..conftest import EXPERIMENTS


def _spec_with_id(tmp_path, new_id: str):
    text = (EXPERIMENTS / "fig-s4.yaml").read_text().replace("id: fig-s4", f"id: {new_id}", 1)
    p = tmp_path / "u.yaml"
    p.write_text(text, encoding="utf-8")
    return p


@pytest.mark.parametrize("bad", ["user", "runs", "REPORT.md", "'..'", "a/b", "'x\\ny'", "Fig-S4", "a" * 101,
                                 "-lead"])
def test_ids_that_name_no_plain_folder_are_refused_before_anything_runs(tmp_path, bad):
    res = tmp_path / "res"
    with pytest.raises(SpecError) as e:
        beerepro.run(_spec_with_id(tmp_path, bad), results=res)
    assert "id" in str(e.value) and "u.yaml:" in str(e.value)
    assert not res.exists()


@pytest.mark.slow
def test_a_spec_named_user_cannot_replace_the_fits(tmp_path):
    res = tmp_path / "res"
    beerepro.fit("table-s1", {"data": EXPERIMENTS / "data" / "table_s1_components.csv"}, results=res)
    before = sorted(p.relative_to(res) for p in (res / "user").rglob("*"))
    with pytest.raises(SpecError):
        beerepro.run(_spec_with_id(tmp_path, "user"), results=res, force=True)
    assert sorted(p.relative_to(res) for p in (res / "user").rglob("*")) == before


def test_a_folder_beerepro_did_not_write_is_never_replaced(tmp_path):
    res = tmp_path / "res"
    (res / "fig-s4").mkdir(parents=True)
    (res / "fig-s4" / "thesis.tex").write_text("years of work")
    with pytest.raises(SpecError, match="no beerepro manifest"):
        beerepro.run("fig-s4", results=res, force=True)
    assert (res / "fig-s4" / "thesis.tex").read_text() == "years of work"
    (res / "fig-s4" / "thesis.tex").unlink()
    (res / "fig-s4").rmdir()
    (res / "fig-s4").write_text("a file")
    with pytest.raises(SpecError, match="not a folder"):
        beerepro.run("fig-s4", results=res, force=True)


@pytest.mark.slow
def test_a_symlinked_results_folder_is_followed_and_kept(tmp_path):
    res, real = tmp_path / "res", tmp_path / "real"
    beerepro.run("fig-s4", results=real)
    res.mkdir()
    (res / "fig-s4").symlink_to(real / "fig-s4")
    assert beerepro.run("fig-s4", results=res, force=True).status == "ran"
    assert (res / "fig-s4").is_symlink() and (real / "fig-s4" / "manifest.json").is_file()
    assert [p.name for p in res.iterdir() if ".old-" in p.name or ".tmp-" in p.name] == []


@pytest.mark.slow
def test_fit_never_writes_the_shipped_folder_even_with_a_results_root(tmp_path):
    res = tmp_path / "res"
    out = beerepro.fit("table-s1", {"data": EXPERIMENTS / "data" / "table_s1_components.csv"}, results=res)
    assert out.outdir == res / "user" / "table-s1" and not (res / "table-s1").exists()


@pytest.mark.slow
def test_leftovers_are_tidied_by_an_up_to_date_run(tmp_path):
    res = tmp_path / "res"
    beerepro.run("fig-s4", results=res)
    dead = res / ".fig-s4.tmp-999999999-deadbeef"
    dead.mkdir()
    old = res / ".fig-s4.old-cafe1234"
    shutil.copytree(res / "fig-s4", old)
    assert beerepro.run("fig-s4", results=res).status == "up-to-date"
    assert not dead.exists() and not old.exists()


def _writer(res, n):
    code = ("import beerepro\nfrom beerepro.cli import main\n"
            f"main(['run', 'fig-s4', '--force', '--results', {str(res)!r}])")
    return [subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             env=dict(os.environ, MPLBACKEND="Agg")) for _ in range(n)]


@pytest.mark.slow
@pytest.mark.parametrize("n", [8])  # eight writers on two cores: every race a smaller number meets, and more
def test_concurrent_writers_all_succeed_and_leave_one_consistent_folder(tmp_path, n):
    res = tmp_path / "res"
    beerepro.run("fig-s4", results=res)
    procs = _writer(res, n)
    errs = [p.communicate(timeout=300)[1].decode() for p in procs]
    assert [p.returncode for p in procs] == [0] * n, errs
    leftovers = [p.name for p in res.iterdir() if ".tmp-" in p.name or ".old-" in p.name]
    assert leftovers == []
    out = beerepro.run("fig-s4", results=res)
    assert out.status == "up-to-date"
    import json

    m = json.loads((res / "fig-s4" / "manifest.json").read_text())
    assert all((res / "fig-s4" / rel).is_file() for rel in m["outputs"])


SLEEPER = """
import sys, time
from dataclasses import dataclass
from beerepro.cli import main
from beerepro.plugin import analysis
from beerepro.plugin import Result
from beerepro.params import quantity

@dataclass(frozen=True)
class P:
    nap: float = quantity("s", "how long to sleep")

@analysis("test-sleeper", params=P)
def sleeper(ctx):
    if ctx.params.nap:
        print("started", flush=True)
        time.sleep(ctx.params.nap)
    res = Result()
    res.add_value("nap", ctx.params.nap, "s")
    return res

main(sys.argv[1:])
"""


@pytest.mark.slow
def test_ctrl_c_keeps_previous_results_and_exits_130(tmp_path):
    spec = tmp_path / "sleeper.yaml"
    spec.write_text("id: sleeper\ntitle: t\nsource: {section: x}\nanalysis: test-sleeper\nparams: {nap: 0}\n")
    res = tmp_path / "res"
    cmd = [sys.executable, "-c", SLEEPER, "run", str(spec), "--results", str(res)]
    env = dict(os.environ, MPLBACKEND="Agg")
    assert subprocess.run(cmd, env=env, capture_output=True).returncode == 0
    before = (res / "sleeper" / "manifest.json").read_bytes()
    p = subprocess.Popen(cmd + ["--set", "nap=30 s"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    assert p.stdout.readline().strip() == b"started"
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err.decode()
    # the start line of the run, then one line for the interruption, and no traceback
    assert err.decode().strip().splitlines() == ["[1/1] sleeper …", "interrupted; previous results of sleeper kept"]
    assert (res / "sleeper" / "manifest.json").read_bytes() == before
    assert [x.name for x in res.iterdir() if ".tmp-" in x.name] == []


POOL = """
import os, sys, time
from beerepro.engine.run.sweep import ProcessExecutor

def nap(x):
    with open(os.path.join(sys.argv[1], str(os.getpid())), "w") as fh:
        fh.write("started")
    time.sleep(60)
    return x

if __name__ == "__main__":
    ProcessExecutor(2).map(nap, [1, 2])
"""


@pytest.mark.slow
def test_pool_workers_die_when_the_parent_is_killed(tmp_path):
    """a SIGKILL of the parent leaves no workers behind."""
    script = tmp_path / "pool.py"
    script.write_text(POOL)
    marks = tmp_path / "started"
    marks.mkdir()
    p = subprocess.Popen([sys.executable, str(script), str(marks)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    # each worker leaves a file named by its pid as it starts its item (a file, not a line on a shared pipe,
    # which once came back without both pids in CI)
    deadline = time.monotonic() + 50
    while len(list(marks.iterdir())) < 2:
        if p.poll() is not None or time.monotonic() > deadline:
            p.kill()
            raise AssertionError("the pool script ended early: " + p.stderr.read().decode(errors="replace")[-2000:])
        time.sleep(0.05)
    pids = [int(f.name) for f in marks.iterdir()]
    p.kill()
    p.wait(timeout=30)

    def alive(pid):
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return False
        try:
            with open(f"/proc/{pid}/stat") as fh:  # a zombie waiting for its reaper counts as gone
                return fh.read().split(")")[-1].split()[0] != "Z"
        except (FileNotFoundError, ProcessLookupError):  # reaped between the two looks
            return False

    deadline = time.monotonic() + 30  # the workers watch their parent; a loaded machine is slow to schedule them
    while any(alive(x) for x in pids) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not any(alive(x) for x in pids)


def test_a_refused_input_leaves_no_lock_file(tmp_path):
    """The lock is taken only when there is a results folder to check or tidy: a fit
    whose data file is refused creates nothing, not even an empty .ID.lock beside where it would write."""
    from click.testing import CliRunner

    from beerepro.cli import main

    (tmp_path / "user").mkdir()
    bad = tmp_path / "bad.csv"
    bad.write_text("component,quantity\nx,1\n", encoding="utf-8")
    r = CliRunner().invoke(main, ["fit", "table-s1", "--data", str(bad), "--results", str(tmp_path)])
    assert r.exit_code == 2
    assert [p.name for p in (tmp_path / "user").iterdir()] == []
