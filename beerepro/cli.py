"""The `beerepro` command line: parse, call the API, print.  No physics here."""
from __future__ import annotations

import functools
import sys
from pathlib import Path

import click

from .engine.errors import SpecError

EPILOG_RUN = """\b
Examples:
  beerepro run fig-s4
  beerepro run fig-s4 --set surface_tension="72.8 mN/m"
  beerepro run surface-tension --set 'sweep.beam_count=[4]'
  beerepro run my-spec.yaml --results /tmp/out
  beerepro run --all
"""


def user_errors(fn):
    """Turn a user mistake into one line on stderr and exit status 2."""

    @functools.wraps(fn)
    def wrapper(*a, **kw):
        try:
            return fn(*a, **kw)
        except SpecError as exc:
            click.echo(f"error: {exc.one_line()}", err=True)
            sys.exit(2)

    return wrapper


def _overrides(pairs) -> dict:
    from .engine.spec import parse_override

    out = {}
    for text in pairs:
        k, v = parse_override(text)
        out[k] = v
    return out


set_option = click.option("--set", "sets", multiple=True, metavar="KEY=VALUE",
                          help="Override a parameter or assumption (VALUE is YAML; units allowed), "
                               "or a sweep: 'sweep.NAME=[1, 2]'. Repeatable.")
results_option = click.option("--results", "results", type=click.Path(file_okay=False, path_type=Path),
                              default=None, help="Results root; outputs go to DIR/ID/ (default: ./results).")
force_option = click.option("--force", is_flag=True, help="Rerun even if the results are up to date.")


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
@user_errors
def list_cmd():
    """List the shipped experiments with their source in the paper.

    \b
    Example:
      beerepro list
    """
    from .engine import spec as spec_mod

    for path in spec_mod.all_spec_paths():
        s, _, _ = spec_mod.load(path)
        fit = "  [fit]" if s.inputs else ""
        click.echo(f"{s.id:<20} {s.source.text():<45} {s.title}{fit}")


@main.command()
@click.argument("experiment")
@set_option
@user_errors
def show(experiment, sets):
    """Print an experiment's resolved parameters with units (and assumptions with their source).

    \b
    Example:
      beerepro show fig-s4 --set contact_angle="30 deg"
    """
    from . import api

    r = api.show(experiment, _overrides(sets))
    s = r.spec
    click.echo(f"{s.id}: {s.title}\nsource: {s.source.text()}\nanalysis: {s.analysis}\nspec: {r.path}\n")
    click.echo("parameters:")
    for name in r.params:
        tag = ""
        if name in r.overrides:
            tag = " [--set]"
        if name in s.assumptions:
            a = s.assumptions[name]
            rng = f" range {a.range[0]} – {a.range[1]};" if a.range else ""
            click.echo(f"  {name:<26} {r.describe_param(name):<20} ASSUMPTION{tag}:{rng} source: {a.source}")
        else:
            doc = r.analysis.params[name].doc
            click.echo(f"  {name:<26} {r.describe_param(name):<20} {doc}{tag}")
    if r.sweep:
        click.echo("sweep:")
        for k, v in r.sweep.items():
            decl = r.analysis.params[k]
            from .engine.units import from_si

            vals = [f"{from_si(x, decl.unit):g}" if decl.kind == "quantity" else str(x) for x in v]
            click.echo(f"  {k}: [{', '.join(vals)}] {decl.unit if decl.kind == 'quantity' else ''}")
    if r.inputs:
        click.echo("inputs:")
        for k, p in r.inputs.items():
            click.echo(f"  {k}: {p} ({r.input_basis[k]})")
    click.echo(f"seed: {r.seed}\nclaims: {len(s.claims)}")


def _print_outcome(out):
    if out.status == "up-to-date":
        click.echo(f"{out.id}: up to date ({out.outdir}); use --force to rerun")
        return
    c = out.claims
    counts = ", ".join(f"{n} {v}" for v, n in c["verdict"].value_counts().items()) if c is not None and len(c) else "no claims"
    click.echo(f"{out.id}: done in {out.wall_time_s:.2f} s -> {out.outdir}  ({counts})")


@main.command(epilog=EPILOG_RUN)
@click.argument("experiments", nargs=-1)
@click.option("--all", "run_all", is_flag=True, help="Run every experiment in experiments/.")
@set_option
@results_option
@force_option
@click.option("--executor", type=click.Choice(["serial", "process", "dask"]), default="serial", show_default=True,
              help="How sweep points are run: in this process, a local process pool, or a Dask cluster.")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="Processes for --executor process / a local Dask cluster (default: all cores).")
@click.option("--scheduler", default=None, metavar="tcp://HOST:PORT",
              help="Dask scheduler address (with --executor dask; default: start a local cluster).")
@user_errors
def run(experiments, run_all, sets, results, force, executor, workers, scheduler):
    """Run experiments by id (experiments/ID.yaml) or by path to a spec file."""
    from .engine import spec as spec_mod

    if run_all:
        if experiments:
            raise click.UsageError("give experiment ids or --all, not both")
        experiments = [p.stem for p in spec_mod.all_spec_paths()]
    if not experiments:
        raise click.UsageError("name an experiment (see `beerepro list`) or use --all")
    ov = _overrides(sets)
    # resolve everything first so a bad name or value stops before anything is written
    from .engine import runner

    prepared = [runner.prepare(e, ov if not run_all else None) for e in experiments]
    if run_all and ov:
        raise click.UsageError("--set applies to named experiments, not to --all")
    from .engine.sweep import get_executor

    ex = get_executor(executor, workers=workers, scheduler=scheduler)
    for r in prepared:
        _print_outcome(runner.execute(r, results_root=results, force=force, executor=ex))


@main.command(context_settings={"ignore_unknown_options": True, "allow_extra_args": True},
              epilog="\b\nExamples:\n  beerepro fit plate-resistance --data my_sweeps.csv\n"
                     "  beerepro fit plate-resistance --data my.csv --set onset_voltage=\"1.8 V\" --results out/")
@click.argument("name")
@click.option("--data", "data", type=click.Path(dir_okay=False, path_type=Path), default=None,
              help="The data file for an experiment with one input named `data`.")
@set_option
@results_option
@force_option
@click.pass_context
@user_errors
def fit(ctx, name, data, sets, results, force):
    """Run the fit experiment NAME on your own data instead of the shipped data.

    Each input of the spec is its own option (--data FILE, --pressure FILE, ...);
    any parameter can be given as --NAME VALUE as well as with --set. Results go
    to results/user/NAME/ (or DIR/NAME/ with --results) and the claims carry
    basis user-data; they stay out of the paper's report.
    """
    from . import api
    from .engine import runner

    inputs: dict[str, Path] = {}
    if data is not None:
        inputs["data"] = data
    extra = list(ctx.args)
    ov = _overrides(sets)
    spec_res = runner.prepare(name)  # to know the names
    i = 0
    while i < len(extra):
        tok = extra[i]
        if not tok.startswith("--"):
            raise SpecError(f"unexpected argument {tok!r}", where="command line")
        key, eq, val = tok[2:].partition("=")
        if not eq:
            if i + 1 >= len(extra):
                raise SpecError(f"option {tok} needs a value", where="command line")
            val = extra[i + 1]
            i += 1
        i += 1
        pname = key.replace("-", "_")
        if pname in spec_res.analysis.inputs:
            inputs[pname] = Path(val)
        elif pname in spec_res.analysis.params:
            import yaml

            try:
                ov[pname] = yaml.safe_load(val)
            except yaml.YAMLError:
                ov[pname] = val
        else:
            names = [f"--{n.replace('_', '-')}" for n in list(spec_res.analysis.inputs) + list(spec_res.analysis.params)]
            raise SpecError(f"no such option for {name}; it takes {', '.join(names)}", where="command line", key=tok)
    if not inputs:
        opts = ", ".join(f"--{n.replace('_', '-')} FILE" for n in spec_res.analysis.inputs) or "no data"
        raise SpecError(f"give your data file(s): {opts}", where="command line")
    out = api.fit(name, inputs, ov, results=results, force=force)
    _print_outcome(out)


@main.command()
@results_option
@click.option("--strict", is_flag=True, help="Exit 1 if a verdict differs from experiments/claims-baseline.csv.")
@click.option("--update-baseline", is_flag=True, help="Rewrite experiments/claims-baseline.csv from the results.")
@user_errors
def report(results, strict, update_baseline):
    """Gather every shipped experiment's claims into results/REPORT.md.

    \b
    Examples:
      beerepro run --all && beerepro report
      beerepro report --strict
    """
    from . import api

    out = api.report(results, strict=strict, update_baseline=update_baseline)
    counts = out.claims["verdict"].value_counts().to_dict() if len(out.claims) else {}
    click.echo(f"report: {out.path}  ({len(out.claims)} claims: " +
               ", ".join(f"{n} {v}" for v, n in counts.items()) + ")")
    if out.missing:
        click.echo(f"not run yet: {', '.join(out.missing)}", err=True)
    if out.baseline_updated:
        click.echo("baseline updated: experiments/claims-baseline.csv")
    if strict and out.differences:
        for d in out.differences:
            click.echo(f"changed: {d}", err=True)
        sys.exit(1)


@main.command()
@click.argument("name")
@click.option("--out", "out", type=click.Path(dir_okay=False, path_type=Path), default=None,
              help="Where to write the CSV (default: the shipped file in experiments/data/).")
@click.option("--seed", type=int, default=None, help="Random seed (default: the generator's documented seed).")
@user_errors
def generate(name, out, seed):
    """Write a synthetic data set with its seeded, documented generator.

    \b
    Example:
      beerepro generate plate-resistance --out /tmp/plates.csv --seed 7
    """
    from . import synthetic

    path = synthetic.generate(name, out=out, seed=seed)
    click.echo(f"wrote {path}")


def _add_extension_commands() -> None:
    """Commands contributed by modules of beerepro.commands (each defines ``command``)."""
    import importlib
    import pkgutil

    from . import commands

    for m in sorted(x.name for x in pkgutil.iter_modules(commands.__path__)):
        if not m.startswith("_"):
            mod = importlib.import_module(f"{commands.__name__}.{m}")
            main.add_command(mod.command)


_add_extension_commands()

if __name__ == "__main__":  # pragma: no cover
    main()
