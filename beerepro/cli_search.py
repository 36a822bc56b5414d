"""The search commands of the `beerepro` CLI, each a search over a model's parameters (added to
:data:`beerepro.cli.main` by that module): ``identify``, ``fragility`` and ``calibrate``.  They only
parse, call :mod:`beerepro.api` and print.
"""
from __future__ import annotations

import click

from . import api
from .cli_options import (
    _FLAGS,
    _RUNNING,
    _overrides,
    _print_outcome,
    results_option,
    set_option,
    user_errors,
    with_executor,
)


@click.group(epilog="\b\nExamples:\n  beerepro identify swim --starts 4 --seed 3 --results /tmp/out\n"
                    "  beerepro identify swim --help")
def identify():
    """Search a model's unstated constants for sets that meet the paper's observations."""


@identify.command("swim", epilog="\b\nExamples:\n  beerepro identify swim --starts 4 --seed 3 --results /tmp/out\n"
                                 "  beerepro identify swim --starts 50 --executor process --commit\n"
                                 "  beerepro identify swim --reading fig-s2 --starts 4 --seed 3 --results /tmp/out")
@click.option("--starts", type=click.IntRange(min=1), default=None,
              help="CMA-ES starts per model (default: the spec's `starts`).")
@click.option("--samples", "old_samples", type=click.IntRange(min=1), default=None, hidden=True,
              help="Old name of --starts (the search was a Latin hypercube of this many samples).")
@click.option("--seed", type=click.IntRange(min=0), default=None, help="Seed of the starts and of CMA-ES.")
@click.option("--commit", is_flag=True, help="Write the identified sets into experiments/data/, replacing the "
              "committed identification that `run swim-identify` checks (else they go to RESULTS/identified/).")
@click.option("--reading", type=click.Choice(list(api.IDENTIFY_READINGS)), default="all", show_default=True,
              help="Which search: every observation, both models (swim-identify); or the experiment "
              "swim-identify-READING: fitted to Fig. S2 alone or to Movies S1, S5, S6 alone (the rest are then "
              "predictions), the body's rotational added inertia (a model variant), the drive capped at the "
              "quoted actuator's torque, or the lower bound on the 9 Hz pitch amplitude that decides whether any "
              "set can meet Fig. S2 (every start run to convergence).")
@results_option
@with_executor
@user_errors
def identify_swim(starts, old_samples, seed, commit, reading, results, executor, workers, scheduler):
    """Identify the Text S5 model (both models) against Fig. S2, Movies S1, S5, S6.

    CMA-ES from many starts, the drive solved at every point for the 9 Hz ascent target.  Writes
    results/swim-identify/ and the identified sets, every point, the starts, the front and their manifest
    (swim_identified*) to results/identified/; with --commit to experiments/data/ instead, which
    `beerepro run swim-identify` checks, saying what they replace.  With --reading NAME the experiment is
    swim-identify-NAME and its files swim_identified_NAME*.
    """
    if starts is None and old_samples is not None:
        click.echo("note: --samples is the old name of --starts (CMA-ES starts per model)", err=True)
        starts = old_samples
    _FLAGS.update(starts="--starts", seed="--seed")
    _RUNNING.append(api.identify_experiment("swim", reading))
    out, written, replaced = api.identify("swim", starts=starts, seed=seed, results=results, executor=executor,
                                          workers=workers, scheduler=scheduler, commit=commit, reading=reading)
    _print_outcome(out)
    click.echo("identified set -> " + ", ".join(str(p) for p in written))
    for path, what in replaced.items():
        click.echo(f"replaced {path} (was {what})")


@click.command(epilog="\b\nExamples:\n  beerepro fragility freefall --samples 16 --seed 1\n"
                      "  beerepro fragility fig-s12 --executor process\n"
                      "  beerepro fragility --all --committed")
@click.argument("experiment", required=False)
@click.option("--all", "run_all", is_flag=True, help="Every experiment with ranged assumptions and claims.")
@click.option("--samples", type=int, default=64, show_default=True, help="Samples (sobol: base N, a power of 2).")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the design.")
@click.option("--method", type=click.Choice(["lhs", "sobol"]), default="lhs", show_default=True)
@click.option("--committed", is_flag=True, help="Read the samples committed under experiments/data/.")
@click.option("--commit", is_flag=True, help="Also write the samples under experiments/data/.")
@click.option("--force", is_flag=True, help="Sample again even where the stored samples are up to date.")
@results_option
@with_executor
@user_errors
def fragility(experiment, run_all, samples, seed, method, committed, commit, force, results, executor, workers,
              scheduler):
    """Sample the assumptions' ranges, rerun, recheck every claim: results/ID/fragility/ and the
    robustness column of claims.csv."""
    if run_all == bool(experiment):
        raise click.UsageError("name an experiment (see `beerepro list`) or use --all, not both")

    def started(eid, how):
        _RUNNING.append(eid)
        if run_all:
            tail = f" (`beerepro fragility {eid} --commit` writes them)" if how.startswith("skipped") else ""
            click.echo(f"{eid}: {how}{tail}", err=True)

    for out in api.fragility(None if run_all else experiment, samples=samples, seed=seed, method=method,
                             results=results, executor=executor, workers=workers, scheduler=scheduler,
                             committed=committed or None, commit=commit,
                             on_start=started, force=force):
        flips = out.manifest["flips"]
        if out.status == "up-to-date":
            click.echo(f"{out.id}: up to date ({out.manifest['evaluations']} samples, "
                       f"{out.manifest['origin']['kind']}; --force samples again); {len(flips)} of {len(out.table)} "
                       f"verdicts fragile -> {out.outdir}")
            continue
        click.echo(f"{out.id}: {out.manifest['evaluations']} samples ({out.manifest['origin']['kind']}) in "
                   f"{out.wall_time_s:.1f} s; {len(flips)} of {len(out.table)} verdicts fragile -> {out.outdir}")
        for cid, f in flips.items():
            by = f", most by {f['assumption']}" if f["assumption"] else ""
            click.echo(f"  {cid}: flips in {f['samples']}/{f['of']} samples{by}")


@click.command()
@click.argument("experiment")
@set_option
@click.option("--target", type=float, default=3.0, show_default=True,
              help="Amplitude ratio between the low and the high frequency to search for.")
@click.option("--grid", type=click.IntRange(2, 60), default=None,
              help="Grid points per searched axis (default: the spec's calibration_grid).")
@click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON instead of text.")
@results_option
@user_errors
def calibrate(experiment, sets, target, grid, as_json, results):
    """Search the unstated (R, R', α0) of fig-s12 for the factor of three in pitch amplitude between
    5 and 10 Hz, report what was found or the closest ratio, its sensitivity to each, and the
    other readings (stroke falling with frequency, fixed-length simulation from rest).
    The report is also written to results/fig-s12/calibration/.

    \b
    Examples:
      beerepro calibrate fig-s12
      beerepro calibrate fig-s12 --set A2="1e-7 kg*m^2" --grid 15
    """
    _FLAGS.update(experiment="EXPERIMENT", target="--target")
    text, summary = api.calibrate(experiment, _overrides(sets), target=target, grid=grid, results=results)
    if as_json:
        import json

        click.echo(json.dumps(summary, indent=2, default=float))
    else:
        click.echo(text)


COMMANDS = (identify, fragility, calibrate)  # added to the group by beerepro.cli
