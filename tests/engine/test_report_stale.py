"""The report holds only up-to-date shipped default runs: a run made from an older spec text is left out,
claims and figures alike (review F3, F4)."""
from __future__ import annotations

import shutil

import pytest

import beerepro
import beerepro.api as api

from ..conftest import EXPERIMENTS


@pytest.mark.slow
@pytest.mark.figures
def test_a_run_of_an_edited_spec_is_stale_and_leaves_the_report(tmp_path, monkeypatch, results):
    exp = tmp_path / "experiments"
    shutil.copytree(EXPERIMENTS, exp)
    monkeypatch.setenv("BEEREPRO_EXPERIMENTS", str(exp))
    beerepro.run("fig-s4", results=results)
    out = api.report(results)
    assert "fig-s4" in set(out.claims["experiment"])
    html = (results / "report.html").read_text()
    assert html.count("data:image/png") >= 1
    spec = exp / "fig-s4.yaml"
    spec.write_text(spec.read_text().replace("title: ", "title: (edited) ", 1))
    out = api.report(results)
    assert "fig-s4" not in set(out.claims.get("experiment", []))
    assert any(s.startswith("fig-s4 (stale") for s in out.skipped)
    assert "data:image/png" not in (results / "report.html").read_text()
    assert "stale" in (results / "REPORT.md").read_text()
