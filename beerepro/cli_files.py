"""The commands of the `beerepro` CLI that work on files without running an experiment (added to
:data:`beerepro.cli.main` by that module): ``figures`` (redraw from stored results), ``diff`` (two
results folders), ``generate`` (a shipped synthetic data set).  Like :mod:`beerepro.cli`, they only parse,
call :mod:`beerepro.api` and print.
"""
from __future__ import annotations

from pathlib import Path

import click

from . import api, cli_text
from .cli_options import (
    _complete_ids,
    _echo_json,
    json_option,
    results_option,
    user_errors,
)


@click.command()
@click.argument("experiment", shell_complete=_complete_ids)
@results_option
@click.option("--no-pdf", "no_pdf", is_flag=True, help="Draw the PNGs alone, without the PDF copies (quicker).")
@user_errors
def figures(experiment, results, no_pdf):
    """Redraw an experiment's figures from its stored results (results/ID/), without recomputing.

    \b
    Examples:
      beerepro figures fig-s4
      beerepro figures swim --no-pdf
    """
    for p in api.figures(experiment, results=results, pdf=not no_pdf):
        click.echo(f"wrote {p}")


@click.command("diff")
@click.argument("dir_a", type=click.Path(path_type=Path))
@click.argument("dir_b", type=click.Path(path_type=Path))
@click.option("--rtol", type=float, default=1e-9, show_default=True, help="Relative tolerance for numbers.")
@click.option("--atol", type=float, default=0.0, show_default=True, help="Absolute tolerance for numbers (SI).")
@click.option("--all", "show_all", is_flag=True, help="List every value and claim, not only those that changed.")
@json_option
@user_errors
def diff_cmd(dir_a, dir_b, rtol, atol, show_all, as_json):
    """Compare two results folders (one experiment's, or whole results roots): values, claims'
    computed values and verdicts side by side, A then B, with the change B - A.

    \b
    Examples:
      beerepro diff results/ /tmp/other-results/
      beerepro diff results/fig-s4 results/runs/fig-s4-1a2b3c4d5e --all
    """
    rows = api.diff(dir_a, dir_b, rtol=rtol, atol=atol)
    shown = rows if show_all else [r for r in rows if not r.within]
    if as_json:
        _echo_json([r.record() for r in shown])
        return
    if not shown:
        click.echo(f"no differences beyond rtol {rtol:g}, atol {atol:g} ({len(rows)} compared)")
        return
    click.echo(cli_text.columns(("experiment", "kind", "name", "A", "B", "unit", "change"),
                                [(r.experiment, r.kind, r.name, r.a, r.b, r.unit, r.change or "=") for r in shown]))
    moved = sum(not r.within for r in rows)
    click.echo(f"{moved} of {len(rows)} differ beyond rtol {rtol:g}, atol {atol:g}")


@click.command()
@click.argument("name", required=False)
@click.option("--out", "out", type=click.Path(dir_okay=False, path_type=Path), default=None,
              help="Where to write the CSV (default: the shipped file in experiments/data/).")
@click.option("--seed", type=int, default=None, help="Random seed (default: the generator's documented seed).")
@user_errors
def generate(name, out, seed):
    """Write a synthetic data set with its seeded, documented generator; with no NAME, list the generators
    (each named by the experiment whose data it writes).

    \b
    Examples:
      beerepro generate
      beerepro generate takeoff-speed
      beerepro generate plate-resistance --out /tmp/plates.csv --seed 7
    """
    if name is None:
        click.echo(cli_text.columns(("generator", "writes", "seed"), api.generators()))
        return
    click.echo(f"wrote {api.generate(name, out=out, seed=seed)}")


COMMANDS = (figures, diff_cmd, generate)  # added to the group by beerepro.cli
