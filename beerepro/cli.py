"""The `beerepro` command line: parse, call :mod:`beerepro.api`, print.  No physics, no engine.

Errors raised below carry parameter names; :func:`user_errors` renders a
value given at run time as the flag the user typed (``--set NAME`` or
``--exit-time``) and prints one line with exit status 2.
"""
from __future__ import annotations

import sys
from pathlib import Path

import click

from . import api, cli_files, cli_search, cli_text
from .api import SpecError
from .cli_options import (  # noqa: F401
    _FLAGS,
    _RUNNING,
    _complete_ids,
    _echo_json,
    _outcome_record,
    _overrides,
    _print_outcome,
    force_option,
    json_option,
    parse_assignment,
    parse_value,
    results_option,
    set_option,
    user_errors,
    with_executor,
)
from .cli_text import _claims_records

EPILOG_RUN = """\b
Examples:
  beerepro run fig-s4
  beerepro run fig-s4 --set surface_tension="72.8 mN/m"
  beerepro run surface-tension --set 'sweep.beam_count=[4]'
  beerepro run my-spec.yaml --results /tmp/out
  beerepro run --all
"""


@click.group(context_settings={"help_option_names": ["-h", "--help"]},
             epilog="\b\nExamples:\n  beerepro list\n  beerepro run fig-s4\n  beerepro fit plate-resistance "
                    "--data my.csv\n  beerepro report")
@click.version_option(package_name="beerepro")
def main():
    """Reproduce the computational analyses of the supplement of Chen et al. 2017
    (Science Robotics 2, eaao5619) and check every numeric claim.

    Each analysis is an experiment described in experiments/ID.yaml; results go
    to results/ID/ (tables, figures, values, claims, manifest).
    """


@main.command("list")
@json_option
@user_errors
def list_cmd(as_json):
    """List the shipped experiments with their source in the paper.

    \b
    Examples:
      beerepro list
      beerepro list --json
    """
    if as_json:
        _echo_json([{"id": e.id, "title": e.title, "source": e.source, "analysis": e.analysis,
                     "takes_data": e.takes_data, "spec": str(e.path)} for e in api.experiments()])
        return
    import textwrap  # start-up time: only `list` wraps

    exps = api.experiments()
    w_id = max(len(e.id) for e in exps) + 2
    width = 46  # the source column: longer sources wrap onto continuation lines, keeping the columns aligned
    for e in exps:
        fit = "  [fit]" if e.takes_data else ""
        parts = textwrap.wrap(e.source, width) or [""]
        click.echo(f"{e.id:<{w_id}}{parts[0]:<{width}}  {e.title}{fit}")
        for more in parts[1:]:
            click.echo(f"{'':<{w_id}}{more}")


@main.command()
@click.argument("experiment", shell_complete=_complete_ids)
@set_option
@json_option
@user_errors
def show(experiment, sets, as_json):
    """Print an experiment's parameters (unit, value, allowed range, meaning, source), its
    assumptions, sweep and data inputs with their columns.

    \b
    Examples:
      beerepro show fig-s4 --set contact_angle="30 deg"
      beerepro show pose --json
    """
    ov = _overrides(sets)
    api.require_units(experiment, ov)
    d = api.describe(experiment, ov)
    if as_json:
        _echo_json(d)
        return
    click.echo(cli_text.show_text(d))


@main.command(epilog=EPILOG_RUN)
@click.argument("experiments", nargs=-1, shell_complete=_complete_ids)
@click.option("--all", "run_all", is_flag=True, help="Run every experiment in experiments/.")
@set_option
@results_option
@force_option
@click.option("--no-figures", "no_figures", is_flag=True,
              help="Write tables, values and claims only (a check of the claims needs no figure); "
                   "`beerepro figures ID` or the next run without it draws them.")
@click.option("--no-pdf", "no_pdf", is_flag=True,
              help="Draw the figures as PNGs alone, without their PDF copies (about half the drawing time).")
@with_executor
@json_option
@user_errors
def run(experiments, run_all, sets, results, force, no_figures, no_pdf, executor, workers, scheduler, as_json):
    """Run experiments by id (experiments/ID.yaml) or by path to a spec file."""
    if run_all and experiments:
        raise click.UsageError("give experiment ids or --all, not both")
    if not run_all and not experiments:
        raise click.UsageError("name an experiment (see `beerepro list`) or use --all")
    ov = _overrides(sets)
    if run_all and ov:
        raise click.UsageError("--set applies to named experiments, not to --all")
    for ref in experiments:
        api.require_units(ref, ov)
    total = len(api.experiments()) if run_all else len(experiments)
    done = [0]

    def started(eid: str) -> None:
        _RUNNING.append(eid)
        click.echo(f"[{done[0] + 1}/{total}] {eid} …", err=True)

    records = []
    for out in api.run_many(None if run_all else list(experiments), ov, results=results, force=force,
                            executor=executor, workers=workers, scheduler=scheduler, on_start=started,
                            figures=False if no_figures else (("png",) if no_pdf else True)):
        done[0] += 1
        if as_json:
            records.append(_outcome_record(out))
        else:
            _print_outcome(out)
    if as_json:
        _echo_json(records)


def _fit_extra(name: str, tokens: list[str], inputs: dict, ov: dict) -> None:
    """``--NAME VALUE`` / ``--NAME=VALUE`` options of ``fit``: an input file or a parameter of NAME."""
    in_decl, par_decl = api.fit_options(name)
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        if not tok.startswith("--"):
            raise SpecError(f"unexpected argument {tok!r}", where="command line")
        key, eq, val = tok[2:].partition("=")
        if not eq:
            if i + 1 >= len(tokens):
                raise SpecError(f"option {tok} needs a value", where="command line")
            val = tokens[i + 1]
            i += 1
        i += 1
        pname = key.replace("-", "_")
        flag = f"--{key}"
        if pname in in_decl:
            inputs[pname] = Path(val)
            _FLAGS[pname] = flag
        elif pname in par_decl:
            ov[pname] = parse_value(val, flag)
            _FLAGS[pname] = flag
        else:
            names = [f"--{n.replace('_', '-')}" for n in list(in_decl) + list(par_decl)]
            raise SpecError(f"no such option for {name}; it takes {', '.join(names)}", where="command line",
                            key=tok)


class FitCommand(click.Command):
    """``fit``, whose ``--help`` after an experiment name also lists that experiment's own options."""

    def parse_args(self, ctx, args):
        ctx.meta["fit_tokens"] = list(args)
        return super().parse_args(ctx, args)

    def format_help(self, ctx, formatter):
        super().format_help(ctx, formatter)
        known = {e.id for e in api.experiments() if e.takes_data}
        name = next((t for t in ctx.meta.get("fit_tokens", []) if t in known), None)
        if name is None:
            formatter.write(f"\nFit experiments: {', '.join(sorted(known))}.\n"
                            "`beerepro fit NAME --help` lists NAME's inputs and parameters.\n")
            return
        cli_text.fit_help(formatter, name, api.describe(name))


@main.command(cls=FitCommand, context_settings={"ignore_unknown_options": True, "allow_extra_args": True},
              epilog="\b\nExamples:\n  beerepro fit plate-resistance --data my_sweeps.csv\n"
                     "  beerepro fit plate-resistance --data my.csv --set onset_method=linear-above "
                     "--results out/\n  beerepro fit water-momentum --pressure trace.csv --exit-time 1.1ms\n"
                     "  beerepro fit pressure --help")
@click.argument("name", required=False, shell_complete=_complete_ids)
@click.option("--data", "data", type=click.Path(dir_okay=False, path_type=Path), default=None,
              help="The data file for an experiment with one input named `data`.")
@set_option
@results_option
@force_option
@click.option("--no-figures", "no_figures", is_flag=True, help="Write tables, values and claims only.")
@click.option("--no-pdf", "no_pdf", is_flag=True, help="Draw the figures as PNGs alone, without their PDF copies.")
@click.pass_context
@user_errors
def fit(ctx, name, data, sets, results, force, no_figures, no_pdf):
    """Run the fit experiment NAME on your own data instead of the shipped data.

    Each input of the spec is its own option (--data FILE, --pressure FILE, ...);
    any parameter can be given as --NAME VALUE as well as with --set. Results go
    to results/user/NAME/ (or DIR/user/NAME/ with --results) and the claims carry
    basis user-data; they stay out of the paper's report.
    """
    if name is None:
        raise click.UsageError("name a fit experiment (`beerepro fit --help` lists them)")
    inputs: dict[str, Path] = {}
    if data is not None:
        inputs["data"] = data
        _FLAGS["data"] = "--data"
    ov = _overrides(sets)
    _fit_extra(name, list(ctx.args), inputs, ov)
    api.require_units(name, ov)
    notes = []
    if inputs:
        for i in api.describe(name)["inputs"]:
            if i["name"] not in inputs and not i["optional"] and i["path"]:
                flag = f"--{i['name'].replace('_', '-')}"
                notes.append(f"note: {flag} not given; {name} used the shipped {i['name']} file {i['path']}")
    _RUNNING.append(f"user/{name}")
    _print_outcome(api.fit(name, inputs, ov, results=results, force=force,
                           figures=False if no_figures else (("png",) if no_pdf else True)))
    for line in notes:  # after the outcome, so that an error stays one line
        click.echo(line, err=True)


@main.command()
@results_option
@click.option("--strict", is_flag=True, help="Exit 1 if a verdict differs from experiments/claims-baseline.csv.")
@click.option("--update-baseline", is_flag=True, help="Rewrite experiments/claims-baseline.csv from the results.")
@json_option
@user_errors
def report(results, strict, update_baseline, as_json):
    """Gather every shipped experiment's claims into results/REPORT.md.

    \b
    Examples:
      beerepro run --all && beerepro report
      beerepro report --strict
    """
    out = api.report(results, strict=strict, update_baseline=update_baseline)
    if as_json:
        _echo_json({"report": str(out.path), "verdicts": {str(k): int(v) for k, v in
                    (out.claims["verdict"].value_counts().items() if len(out.claims) else [])},
                    "missing": list(out.missing), "differences": [str(d) for d in out.differences],
                    "baseline_updated": out.baseline_updated, "claims": _claims_records(out.claims)})
        if strict and out.differences:
            sys.exit(1)
        return
    counts = out.claims["verdict"].value_counts().to_dict() if len(out.claims) else {}
    click.echo(f"report: {out.path}  ({len(out.claims)} claims: " +
               ", ".join(f"{n} {v}" for v, n in counts.items()) + ")")
    if out.skipped:
        click.echo(f"skipped {len(out.skipped)} result folder(s) that are not shipped default runs: "
                   f"{', '.join(out.skipped)}", err=True)
    if out.missing:
        click.echo(f"not run yet: {', '.join(out.missing)}", err=True)
    if out.baseline_updated:
        click.echo("baseline updated: experiments/claims-baseline.csv")
    if strict and out.differences:
        for d in out.differences:
            click.echo(f"changed: {d}", err=True)
        sys.exit(1)


for _command in (*cli_files.COMMANDS, *cli_search.COMMANDS):
    main.add_command(_command)


def _add_plugin_commands() -> None:
    """Commands of other packages, from the ``beerepro.commands`` entry-point group (click commands)."""
    from importlib.metadata import entry_points

    for ep in entry_points(group="beerepro.commands"):
        main.add_command(ep.load(), ep.name)


_add_plugin_commands()

if __name__ == "__main__":  # pragma: no cover
    main()
