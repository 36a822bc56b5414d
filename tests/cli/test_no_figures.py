"""run --no-figures writes tables, values and claims only; the next run that wants figures draws them, and a
run without figures never passes for one with them."""
from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

from beerepro.cli import main


@pytest.mark.slow
@pytest.mark.figures
def test_no_figures_then_figures(tmp_path):
    cli = CliRunner()
    r = cli.invoke(main, ["run", "fig-s4", "--no-figures", "--results", str(tmp_path)])
    assert r.exit_code == 0, r.output
    d = tmp_path / "fig-s4"
    assert not (d / "figures").exists() and (d / "claims.csv").is_file()
    m = json.loads((d / "manifest.json").read_text())
    assert m["figures_drawn"] is False and not any(o.startswith("figures/") for o in m["outputs"])
    claims = (d / "claims.csv").read_bytes()
    again = cli.invoke(main, ["run", "fig-s4", "--no-figures", "--results", str(tmp_path)])
    assert "up to date" in again.output  # no figures asked, none needed
    with_figs = cli.invoke(main, ["run", "fig-s4", "--results", str(tmp_path)])
    assert "up to date" not in with_figs.output and any((d / "figures").glob("*.png"))
    assert (d / "claims.csv").read_bytes() == claims  # the same claims, figures or not
    last = cli.invoke(main, ["run", "fig-s4", "--no-figures", "--results", str(tmp_path)])
    assert "up to date" in last.output and any((d / "figures").glob("*.png"))  # drawn ones are kept
