"""Shared fixtures, and what keeps the suite quick and safe to run on several workers.

- ``@pytest.mark.slow`` (registered in pyproject.toml) marks a test that runs experiments through the engine
  writing results, or a simulator, sweep or search, starts subprocesses or process pools, compiles numba
  kernels, or starts Dask; ``make test-fast`` leaves those out.
- Figures are drawn only in the tests of figures: a run through the engine draws its figures only in a test
  marked ``@pytest.mark.figures`` (tests that draw a figure function themselves from stored results need
  no mark). Elsewhere the engine writes tables, values, claims, notes and the manifest, without figures.
- No test may write into the checkout's results/ (``make test`` runs two workers at once); a test that does
  fails, naming what it left there.
- ``shipped_run(ID)`` / ``shipped_results(ID)``: one run per worker of a shipped experiment with its
  default parameters, shared by every test that needs exactly that run.
"""
import copy
import os
import shutil
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")

REPO = Path(__file__).resolve().parents[1]
EXPERIMENTS = REPO / "experiments"


@pytest.fixture
def results(tmp_path):
    """A private results root for one test."""
    d = tmp_path / "results"
    d.mkdir()
    return d


def write_spec(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def _no_figures(monkeypatch) -> None:
    from beerepro.engine.store import writer

    monkeypatch.setattr(writer, "draw_figures", lambda directory, figures, stored, formats=None: [])


@pytest.fixture(autouse=True)
def _figures_only_in_tests_of_figures(request, monkeypatch):
    if request.node.get_closest_marker("figures") is None:
        _no_figures(monkeypatch)


def _repo_results_listing() -> set:
    root = REPO / "results"
    if not root.is_dir():
        return set()
    out = {p.name for p in root.iterdir()}
    for sub in ("runs", "user"):
        if (root / sub).is_dir():
            out |= {f"{sub}/{p.name}" for p in (root / sub).iterdir()}
    return out


@pytest.fixture(autouse=True)
def _nothing_written_into_the_checkouts_results():
    before = _repo_results_listing()
    yield
    new = sorted(_repo_results_listing() - before)
    assert not new, f"the test wrote into {REPO / 'results'} (give it --results/results=tmp_path): {new[:5]}"


class _Shipped:
    """Each shipped experiment run once with its defaults (no figures) into a per-worker folder."""

    def __init__(self, root: Path):
        self.root = root
        self.outcomes: dict = {}

    def outcome(self, eid: str):
        if eid not in self.outcomes:
            import beerepro

            with pytest.MonkeyPatch.context() as mp:
                _no_figures(mp)
                out = beerepro.run(eid, results=self.root)
            assert out.status == "ran", (eid, out.status)
            self.outcomes[eid] = out
        return self.outcomes[eid]


@pytest.fixture(scope="session")
def _shipped(tmp_path_factory):
    return _Shipped(tmp_path_factory.mktemp("shipped"))


@pytest.fixture
def shipped_run(_shipped):
    """``shipped_run(ID)``: the outcome of ``beerepro.run(ID)`` with the shipped defaults, run once per worker.

    Each call hands out its own deep copy of the result (tables, values, claims), so a test may change what
    it gets; ``.resolved`` is shared and must be treated as read-only.
    """
    from beerepro.engine.run.runner import RunOutcome

    def get(eid: str):
        o = _shipped.outcome(eid)
        return RunOutcome(o.id, o.status, None, copy.deepcopy(o.result), o.resolved, o.wall_time_s)

    return get


@pytest.fixture
def shipped_results(_shipped, tmp_path):
    """``shipped_results(ID)``: a results root in tmp_path holding a copy of the shipped default run of ID
    (without figures), up to date; returns the copied ``ROOT/ID`` folder."""
    root = tmp_path / "shipped-results"

    def get(eid: str) -> Path:
        src = _shipped.outcome(eid).outdir
        dst = root / eid
        if not dst.exists():
            shutil.copytree(src, dst)
        return dst

    return get
