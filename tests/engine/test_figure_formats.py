"""The PDF copies of the figures are optional (issue 24, item 24: they are about half the cost of drawing):
``run --no-pdf`` and ``figures --no-pdf`` draw the PNGs alone, the manifest says which formats are there,
and a later request for the PDF copies is not answered by a folder that lacks them."""
from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

import beerepro
from beerepro.cli import main
from beerepro.engine.store import figures as figs


def _files(results, eid="fig-s4"):
    return sorted(p.name for p in (results / eid / "figures").iterdir())


def _formats(results, eid="fig-s4"):
    return json.loads((results / eid / "manifest.json").read_text())["figure_formats"]


def test_formats_of_a_request():
    assert figs.formats_of(True) == ("png", "pdf")
    assert figs.formats_of(False) == () and figs.formats_of(None) == ()
    assert figs.formats_of(["pdf"]) == ("png", "pdf")  # the reports show the PNG: it is always drawn
    assert figs.formats_of(("PNG",)) == ("png",)
    with pytest.raises(ValueError, match="svg"):
        figs.formats_of(["svg"])


@pytest.mark.figures
def test_a_run_without_pdf_copies_and_the_next_run_that_asks_for_them(results):
    cli = CliRunner()
    r = cli.invoke(main, ["run", "fig-s4", "--no-pdf", "--results", str(results)])
    assert r.exit_code == 0, r.output
    assert _files(results) and all(n.endswith(".png") for n in _files(results)) and _formats(results) == ["png"]
    again = cli.invoke(main, ["run", "fig-s4", "--no-pdf", "--results", str(results)])
    assert "up to date" in again.output  # the PNGs it asks for are there
    full = cli.invoke(main, ["run", "fig-s4", "--results", str(results)])
    assert full.exit_code == 0 and "up to date" not in full.output  # the PDF copies are not
    names = _files(results)
    assert {n[:-4] for n in names if n.endswith(".pdf")} == {n[:-4] for n in names if n.endswith(".png")}
    assert _formats(results) == ["png", "pdf"]
    assert "up to date" in cli.invoke(main, ["run", "fig-s4", "--no-pdf", "--results", str(results)]).output


@pytest.mark.figures
def test_a_redraw_without_pdf_removes_the_stale_copies(results):
    beerepro.run("fig-s4", results=results)
    assert any(n.endswith(".pdf") for n in _files(results))
    r = CliRunner().invoke(main, ["figures", "fig-s4", "--no-pdf", "--results", str(results)])
    assert r.exit_code == 0, r.output
    assert not any(n.endswith(".pdf") for n in _files(results)) and _formats(results) == ["png"]
    out = beerepro.run("fig-s4", results=results)  # asks for the PDF copies: no longer there, so drawn again
    assert out.status == "ran" and any(n.endswith(".pdf") for n in _files(results))
