"""Sweep executors: serial, process pool and Dask give the same tables; the progress bar."""
import io
import math

import pytest

import beerepro
from beerepro.engine.run.sweep import Progress, get_executor

SMALL = {"sweep.frequency": [4, 9], "sweep.stroke_amplitude": ["20 deg", "40 deg"], "batch_size": 1}


def _table(out) -> str:
    from beerepro.engine.store.writer import CSV_KW

    return out.tables["stability_map"].to_csv(**CSV_KW)   # the bytes the store writes


@pytest.mark.slow
def test_executors_keep_order():
    items = [9.0, 1.0, 4.0, 16.0, 25.0]
    for name in ("serial", "process"):
        assert get_executor(name, workers=2).map(math.sqrt, items) == [3.0, 1.0, 2.0, 4.0, 5.0]


@pytest.mark.slow
def test_serial_process_dask_and_batching_give_byte_identical_tables():
    distributed = pytest.importorskip("dask.distributed")
    serial = beerepro.run("stability-map", SMALL, write=False, executor="serial")
    process = beerepro.run("stability-map", SMALL, write=False, executor="process", workers=2)
    # a small local cluster reached by its tcp:// address, as `--scheduler tcp://HOST:PORT` would
    # (thread workers, so the test does not pay for starting and importing in new processes)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp",
                                  dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://")
        dask = beerepro.run("stability-map", SMALL, write=False, executor="dask",
                            scheduler=cluster.scheduler_address)
    batched = beerepro.run("stability-map", dict(SMALL, batch_size=64), write=False)
    ref = _table(serial)
    assert len(ref.splitlines()) == 5
    assert _table(process) == ref
    assert _table(dask) == ref
    assert _table(batched) == ref   # a point's result does not depend on its batch


def test_progress_bar_only_after_delay_and_when_enabled(monkeypatch):
    monkeypatch.setenv("BEEREPRO_PROGRESS", "1")
    buf = io.StringIO()
    bar = Progress(4, delay=0.0, stream=buf)
    for _ in range(4):
        bar.update()
    bar.close()
    text = buf.getvalue()
    assert "4/4" in text and text.endswith("\n")
    quiet = io.StringIO()
    bar = Progress(4, delay=60.0, stream=quiet)   # a quick sweep prints nothing
    for _ in range(4):
        bar.update()
    bar.close()
    assert quiet.getvalue() == ""
    monkeypatch.setenv("BEEREPRO_PROGRESS", "0")
    off = io.StringIO()
    bar = Progress(2, delay=0.0, stream=off)
    bar.update()
    bar.close()
    assert off.getvalue() == ""


def test_progress_in_a_log_is_one_line_per_quarter_with_the_experiment_and_stage(monkeypatch):
    from beerepro.engine.run.progress import labelled

    monkeypatch.delenv("BEEREPRO_PROGRESS", raising=False)
    log = io.StringIO()              # not a terminal: plain lines, no carriage returns
    with labelled("swim-sweep: run point"):
        bar = Progress(8, delay=0.0, stream=log)
    for _ in range(8):
        bar.update()
    bar.close()
    lines = log.getvalue().splitlines()
    assert [ln.split(" (")[0] for ln in lines] == [f"swim-sweep: run point: {k}/8" for k in (2, 4, 6, 8)]
    assert "\r" not in log.getvalue()


def test_progress_bar_is_labelled_with_the_stage(monkeypatch):
    from beerepro.engine.run.progress import labelled

    monkeypatch.setenv("BEEREPRO_PROGRESS", "1")
    buf = io.StringIO()
    with labelled("fig-s12: solve batch"):
        bar = Progress(3, delay=0.0, stream=buf)
    for _ in range(3):
        bar.update()
    bar.close()
    assert "fig-s12: solve batch" in buf.getvalue() and "3/3" in buf.getvalue()
