"""`beerepro calibrate fig-s12`: search the unstated parameters of an experiment for the paper's value."""
from __future__ import annotations

import json

import click

from ..cli import set_option, user_errors, _overrides

SUPPORTED = ("fig-s12",)


@click.command("calibrate")
@click.argument("experiment")
@set_option
@click.option("--target", type=float, default=3.0, show_default=True,
              help="Amplitude ratio between the low and the high frequency to search for.")
@click.option("--grid", type=click.IntRange(2, 60), default=None,
              help="Grid points per searched axis (default: the spec's calibration_grid).")
@click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON instead of text.")
@user_errors
def command(experiment, sets, target, grid, as_json):
    """Search the unstated (R, R', α0) of fig-s12 for the factor of three in pitch amplitude between
    5 and 10 Hz, report what was found or the closest ratio, its sensitivity to each, and the
    other readings (stroke falling with frequency, fixed-length simulation from rest).

    \b
    Examples:
      beerepro calibrate fig-s12
      beerepro calibrate fig-s12 --set A2="1e-7 kg*m^2" --grid 15
    """
    from .. import api
    from ..analyses.swim_pitch import calibration_report
    from ..engine.errors import SpecError

    resolved = api.show(experiment, _overrides(sets))
    if resolved.spec.analysis != "swim-pitch":
        raise SpecError(f"calibrate supports {', '.join(SUPPORTED)} (analysis swim-pitch), not {experiment!r}",
                        where="EXPERIMENT")
    if not target > 0:
        raise SpecError("must be positive", where="--target")
    text, summary = calibration_report(resolved.params, target=target, grid=grid)
    if as_json:
        click.echo(json.dumps(summary, indent=2, default=float))
    else:
        click.echo(text)
