"""Every documented example is run, or at least parsed, against the real CLI, so that an example that drifts
from the CLI fails here.

What counts as an example: every line that begins ``beerepro `` in a fenced code block of README.md or
docs/*.md, every inline code span that begins ``beerepro `` in those files (the README's command table
included), and every such line or code span in the ``--help`` of every command (the click group
``beerepro.cli.main`` walked, and ``fit NAME --help`` for each fit experiment).

How an example becomes a command line:

- a shell comment (``# ...``) is dropped, ``a && b`` is two commands;
- an optional part ``[--grid 15]`` is included, and ``[--executor process|dask]`` gives one command per
  alternative;
- placeholder files (``my.csv``, ``trace.csv``, ``L.csv``, ...) are mapped by :data:`FILES` to a shipped data
  file of the right kind; paths under /tmp are mapped into the test's project folder;
- a synopsis with metavariables (``beerepro show ID``, ``--set KEY=VALUE``) has its concrete forms in
  :data:`CONCRETE`, and every option the synopsis names must appear in them.

Every command line is parsed (``test_example_parses``): click parses the command's options and converts
their values, ``fit``'s own ``--NAME VALUE`` options are read as ``fit`` reads them, every ``--set`` is read
with its unit, and every experiment named is resolved with those overrides, as ``beerepro show`` does. No
experiment is computed, so a renamed option, a value without its unit or an unknown experiment fails in
well under a second.

The command lines that take seconds are also run (``test_example_runs``, marked slow) through click's
CliRunner in a copy of the project in a temporary folder (``BEEREPRO_EXPERIMENTS`` and the current directory
point there, so nothing is written into the checkout), and must exit as documented. Those that take minutes
are parsed only; :func:`parse_only_reason` says which and why. tests/conftest.py keeps the runs from drawing
figures, except ``beerepro figures``, whose figures are its point.
"""
from __future__ import annotations

import functools
import re
import shlex
import shutil
from dataclasses import dataclass
from pathlib import Path

import click
import pytest
from click.testing import CliRunner

from beerepro import api, cli
from beerepro.engine.store.layout import EXPERIMENTS_DIR_ENV

REPO = Path(__file__).resolve().parents[1]
DATA = "experiments/data"

# a placeholder file name in an example -> the file of the project copy it stands for
FILES = {
    "my.csv": f"{DATA}/plate_resistance_synthetic.csv",
    "my_sweeps.csv": f"{DATA}/plate_resistance_synthetic.csv",
    "sweeps.csv": f"{DATA}/plate_resistance_synthetic.csv",
    "trace.csv": f"{DATA}/pressure_fig_s7_openings.csv",
    "sealed.csv": f"{DATA}/pressure_fig_s7_sealed.csv",
    "tracks.csv": f"{DATA}/takeoff_fig_s6_synthetic.csv",
    "track.csv": "track.csv",              # written by the project fixture: t_s, z_m
    "L.csv": f"{DATA}/pose_labels_synthetic.csv",
    "labels.csv": f"{DATA}/pose_labels_synthetic.csv",
    "G.csv": f"{DATA}/pose_geometry.csv",
    "robot.csv": f"{DATA}/pose_geometry.csv",
    "tank.csv": f"{DATA}/scale_aquarium_synthetic.csv",
    "wing.csv": "wing.csv",                # written by the project fixture: span_fraction, chord_fraction
    "my-spec.yaml": "my-spec.yaml",        # a copy of fig-s4.yaml: a user's own spec
    "/tmp/out": "tmp-out",
    "/tmp/other-results/": "other-results/",
    "/tmp/plates.csv": "plates.csv",
}

# a synopsis with metavariables, as the docs write it -> the concrete command lines it stands for
CONCRETE = {
    "beerepro show ID": ["beerepro show fig-s4"],
    "beerepro show NAME": ["beerepro show pose"],
    "beerepro run ID [ID…]": ["beerepro run fig-s4 surface-tension"],
    "beerepro run ID --no-figures": ["beerepro run fig-s4 --no-figures"],
    "beerepro run ID --no-pdf": ["beerepro run fig-s4 --no-pdf"],
    "beerepro run ID --set KEY=VALUE": ['beerepro run fig-s4 --set surface_tension="72.8 mN/m"'],
    "beerepro run swim --set NAME=VALUE ...": ['beerepro run swim --set frequency="9 Hz" --set hinge_stiffness'
                                               '="2e-6 N*m/rad"'],
    "beerepro run swim --set …": ['beerepro run swim --set frequency="9 Hz"'],
    "beerepro figures ID": ["beerepro figures fig-s4"],
    "beerepro figures ID --no-pdf": ["beerepro figures fig-s4 --no-pdf"],
    "beerepro fit NAME --data FILE": ["beerepro fit plate-resistance --data my.csv"],
    "beerepro fit NAME --help": ["beerepro fit pose --help"],
    "beerepro fit ID --help": ["beerepro fit scale --help"],
    "beerepro generate [NAME] [--seed N] [--out FILE]": ["beerepro generate",
                                                         "beerepro generate pose --seed 3 --out /tmp/plates.csv"],
    "beerepro identify swim --reading NAME": ["beerepro identify swim --reading body-added-mass"],
    "beerepro identify swim [--starts N] [--seed S] [--commit] [--reading NAME]": [
        "beerepro identify swim --starts 2 --seed 3 --commit", "beerepro identify swim --reading movies --starts 2"],
    "beerepro fragility ID": ["beerepro fragility freefall"],
    "beerepro diff DIR_A DIR_B [--rtol R] [--atol A] [--all]": [
        "beerepro diff results/fig-s4 /tmp/other-results/fig-s4 --rtol 1e-6 --atol 0 --all"],
    "beerepro generate takeoff-speed | pressure-sealed | pressure-openings": [
        "beerepro generate takeoff-speed", "beerepro generate pressure-sealed", "beerepro generate pressure-openings"],
}

# a synopsis option that the concrete forms may leave out (the concrete forms use a value for them instead)
_META = re.compile(r"(?<![\w-])(ID|NAME|FILE|KEY=VALUE|NAME=VALUE|DIR_A|DIR_B|N|S|R|A|HOST:PORT)(?![\w-])|…|\.\.\.")


@dataclass(frozen=True)
class Example:
    source: str      # where it is written: README.md:50, docs/takeoff.md:15, `beerepro fit --help`
    text: str        # as written
    argv: tuple      # one concrete command line, without the leading "beerepro"

    def __str__(self):
        return f"{self.source}: {self.text}" + ("" if self._plain() else f"  -> beerepro {shlex.join(self.argv)}")

    def _plain(self):
        return shlex.split(self.text.split("#")[0])[1:] == list(self.argv)


# ---- collecting ------------------------------------------------------------------------------------------

_SPAN = re.compile(r"`(beerepro [^`]*)`")
_BEGIN, _END = "<!-- BEGIN text-s5-identification", "<!-- END text-s5-identification"


def markdown_examples(path: Path) -> list[tuple[str, str]]:
    """(source, text) of every example in a Markdown file: lines of fenced blocks, and inline code spans."""
    out, fenced = [], False
    rel = path.relative_to(REPO).as_posix()
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            if line.strip().startswith("beerepro "):
                out.append((f"{rel}:{n}", line.strip()))
            continue
        out += [(f"{rel}:{n}", m.group(1).replace("\\|", "|")) for m in _SPAN.finditer(line)]
    return out


def _commands(group: click.Group, path: tuple = ()):
    for name in sorted(group.commands):
        cmd = group.commands[name]
        yield path + (name,), cmd
        if isinstance(cmd, click.Group):
            yield from _commands(cmd, path + (name,))


def help_texts() -> list[tuple[str, str]]:
    """(source, rendered --help) of every command, and of ``fit NAME --help`` for each fit experiment."""
    out = [("`beerepro --help`", cli.main.get_help(click.Context(cli.main, info_name="beerepro")))]
    for path, cmd in _commands(cli.main):
        ctx = click.Context(cmd, info_name="beerepro " + " ".join(path))
        out.append((f"`beerepro {' '.join(path)} --help`", cmd.get_help(ctx)))
    runner = CliRunner()
    for e in api.experiments():
        if e.takes_data:
            r = runner.invoke(cli.main, ["fit", e.id, "--help"])
            assert r.exit_code == 0, r.output
            out.append((f"`beerepro fit {e.id} --help`", r.output))
    return out


def help_examples() -> list[tuple[str, str]]:
    """Lines of a help text that begin ``beerepro `` (its Examples:), and its code spans that do."""
    out = []
    for source, text in help_texts():
        for line in text.splitlines():
            if line.strip().startswith("beerepro "):
                out.append((source, line.strip()))
        flowed = " ".join(text.split())    # a code span may be wrapped over two lines
        out += [(source, m.group(1)) for m in _SPAN.finditer(flowed)]
    return out


@functools.lru_cache(maxsize=1)
def all_written() -> tuple[tuple[str, str], ...]:
    """Every example as written, the first place of each text (help texts repeat the fit epilog)."""
    found = markdown_examples(REPO / "README.md")
    for p in sorted((REPO / "docs").glob("*.md")):
        found += markdown_examples(p)
    found += help_examples()
    seen, out = set(), []
    for source, text in found:
        if text not in seen:
            seen.add(text)
            out.append((source, text))
    return tuple(out)


# ---- from what is written to command lines ---------------------------------------------------------------

_OPTIONAL = re.compile(r"(?<=\s)\[([^\[\]]*)\]")   # `[--grid 15]`, not a value's `=[4]`


def _expand_optional(text: str) -> list[str]:
    """Every optional part included; one command line per alternative of an ``a|b`` inside one."""
    m = _OPTIONAL.search(text)
    if not m:
        return [text]
    head, tail = text[:m.start()], text[m.end():]
    alts = re.split(r"\s*\|\s*", m.group(1).strip())   # `--strict | --update-baseline`, `--executor process|dask`
    prefix = alts[0].split()[:-1]
    if prefix and all(len(a.split()) == 1 for a in alts[1:]):
        alts = [alts[0]] + [" ".join(prefix + [a]) for a in alts[1:]]
    return [x for a in alts for x in _expand_optional(head + a + tail)]


def command_lines(text: str) -> list[str]:
    if text in CONCRETE:
        return CONCRETE[text]
    text = text.split(" #")[0].strip()
    lines = []
    for part in text.split("&&"):
        lines += _expand_optional(part.strip())
    for line in lines:
        assert not _META.search(line.replace("tcp://HOST:PORT", "")), (
            f"{text!r} is a synopsis: give its concrete command lines in CONCRETE")
    return lines


def examples() -> list[Example]:
    out = []
    for source, text in all_written():
        for line in command_lines(text):
            words = shlex.split(line)
            assert words[0] == "beerepro", line
            out.append(Example(source, text, tuple(words[1:])))
    return out


EXAMPLES = examples()


def test_every_synopsis_mapping_is_still_written_and_names_its_options():
    """CONCRETE holds no synopsis the docs dropped, and its concrete forms use every option the synopsis names."""
    written = {text for _, text in all_written()}
    assert not set(CONCRETE) - written, f"no longer in the docs or help: {sorted(set(CONCRETE) - written)}"
    for synopsis, concrete in CONCRETE.items():
        named = set(re.findall(r"--[a-z][\w-]*", synopsis))
        used = set(re.findall(r"--[a-z][\w-]*", " ".join(concrete)))
        assert named <= used, f"{synopsis!r}: the concrete forms leave out {sorted(named - used)}"


def test_every_command_help_has_an_example():
    """The README's promise: every command has --help with an example."""
    for path, cmd in _commands(cli.main):
        text = cmd.get_help(click.Context(cmd, info_name="beerepro " + " ".join(path)))
        assert re.search(r"^  Examples?:\n    beerepro ", text, re.M), f"beerepro {' '.join(path)} --help has no example"


def test_the_commands_the_readme_gives_json_take_it():
    """`fit --json` was once documented and refused: the README's list of --json commands is the CLI's."""
    readme = " ".join((REPO / "README.md").read_text(encoding="utf-8").split())
    listed = re.search(r"`--json` \(on ([^:]*):", readme).group(1)
    named = set(re.findall(r"`([a-z]+)`", listed))
    has = {" ".join(path) for path, cmd in _commands(cli.main)
           if any("--json" in p.opts and getattr(p, "is_flag", False) for p in cmd.params)}
    assert named == has, f"README lists --json on {sorted(named)}; the CLI has it on {sorted(has)}"


def test_examples_were_found():
    by_kind = {"README.md": 0, "docs": 0, "help": 0}
    for ex in EXAMPLES:
        by_kind["README.md" if ex.source.startswith("README") else "docs" if ex.source.startswith("docs") else
                "help"] += 1
    assert by_kind["README.md"] >= 20 and by_kind["docs"] >= 25 and by_kind["help"] >= 20, by_kind


# ---- the project copy the examples run in ----------------------------------------------------------------

@pytest.fixture(scope="module")
def project(tmp_path_factory):
    """A copy of the project: experiments/, and the files FILES names that no shipped file stands for.
    Examples such as `generate` and `report --update-baseline` write into its experiments/; the checkout's
    must be left as it was."""
    def stamps():
        return {p: p.stat().st_mtime_ns for p in (REPO / "experiments").rglob("*") if p.is_file()}

    before = stamps()
    root = tmp_path_factory.mktemp("project")
    shutil.copytree(REPO / "experiments", root / "experiments")
    shutil.copy(REPO / "experiments" / "fig-s4.yaml", root / "my-spec.yaml")
    (root / "wing.csv").write_text("span_fraction,chord_fraction\n0,0.6\n0.25,1.2\n0.5,1.4\n0.75,1.2\n1,0\n",
                                   encoding="utf-8")
    (root / "track.csv").write_text("t_s,z_m\n" + "".join(f"{i * 1e-4:.4f},{i * 1e-4 * 3.0:.6f}\n"
                                                           for i in range(40)), encoding="utf-8")
    yield root
    assert stamps() == before, "an example wrote into the checkout's experiments/"


@pytest.fixture
def in_project(project, monkeypatch):
    monkeypatch.chdir(project)
    monkeypatch.setenv(EXPERIMENTS_DIR_ENV, str(project / "experiments"))
    return project


def _argv(ex: Example, root: Path) -> list[str]:
    out = []
    for w in ex.argv:
        w = FILES.get(w, w)
        for key in (k for k in FILES if k.endswith("/") and w.startswith(k)):   # a path under a mapped folder
            w = FILES[key] + w[len(key):]
        if w.startswith("/tmp/"):
            raise AssertionError(f"{ex}: map {w} into the project in FILES")
        out.append(w)
    return out


# ---- parsed: every example -------------------------------------------------------------------------------

def parse(argv: list[str]) -> None:
    """Parse a command line as the CLI would, and resolve the experiments it names, without running them."""
    ctx = click.Context(cli.main, info_name="beerepro")
    cmd, rest, words = cli.main, list(argv), ["beerepro"]
    while isinstance(cmd, click.Group):
        name, cmd, rest = cmd.resolve_command(ctx, rest)    # an unknown command raises UsageError
        words.append(name)
        if isinstance(cmd, click.Group):
            ctx = click.Context(cmd, info_name=" ".join(words), parent=ctx)
    if "--help" in rest or "-h" in rest:
        return
    sub = cmd.make_context(" ".join(words), list(rest), parent=ctx)   # options parsed, values converted
    p = sub.params
    ov = cli._overrides(p.get("sets") or ())
    refs = list(p.get("experiments") or ()) + [p[k] for k in ("experiment", "name") if p.get(k)]
    if words[-1] == "fit":
        inputs = {"data": p["data"]} if p.get("data") else {}
        cli._fit_extra(p["name"], list(sub.args), inputs, ov)
        missing = [str(f) for f in inputs.values() if not Path(f).is_file()]
        assert not missing, f"no such file: {missing}"
    elif words[-1] == "swim":       # identify swim: the experiment of the reading asked for
        refs = [api.identify_experiment("swim", p.get("reading") or "all")]
    elif words[-1] == "generate":   # NAME is a generator
        names = [g[0] for g in api.generators()]
        assert not refs or refs[0] in names, f"no generator {refs[0]!r}; there are {names}"
        refs = []
    for ref in refs:
        api.require_units(ref, ov)
        api.describe(ref, ov)


@pytest.mark.parametrize("ex", EXAMPLES, ids=[f"{e.source}|{' '.join(e.argv)}" for e in EXAMPLES])
def test_example_parses(ex, in_project):
    try:
        parse(_argv(ex, in_project))
    except click.ClickException as e:
        pytest.fail(f"{ex}\n  refused: {e.format_message()}")
    except api.SpecError as e:
        pytest.fail(f"{ex}\n  refused: {e}")


# ---- run: every example that takes seconds ---------------------------------------------------------------

_MINUTES = {"fig-s12", "stability-map", "swim-sweep", "swim-sweep-identified", "freefall", "swim-identify",
            "swim-identify-fig-s2", "swim-identify-movies", "swim-identify-body-added-mass",
            "swim-identify-actuator-cap"}


def parse_only_reason(argv: tuple) -> str | None:
    """Why an example is parsed and not run (None: it is run)."""
    if "--help" in argv:
        return None
    if argv[0] in ("identify", "fragility"):
        return "a search over many simulator runs: minutes"
    if argv[0] == "calibrate":
        return "calibrate fig-s12 solves eq. 62 over a grid of R, R', α0: 10 s and more"
    if "--all" in argv and argv[0] == "run":
        return "run --all runs every experiment: minutes"
    if "--update-baseline" in argv:
        return "rewrites the baseline from every experiment's results, so needs a run --all first: minutes"
    if "--scheduler" in argv:
        return "needs a Dask scheduler at HOST:PORT"
    if set(argv) & _MINUTES:
        return "a Text S7 experiment, a swim sweep or the rerun of the identified sets: 8 s to minutes"
    if "--executor" in argv:
        return "a process pool or a Dask cluster: start-up costs more than the run"
    return None


RUN = [e for e in EXAMPLES if parse_only_reason(e.argv) is None]


def _prepare(argv: list[str], root: Path, runner: CliRunner) -> list[str]:
    """The results an example reads: a run before ``figures``/``diff``, the ``other-results`` root."""
    def ok(args):
        r = runner.invoke(cli.main, args)
        assert r.exit_code == 0, f"preparing {args}: {r.output}"

    if argv[0] == "figures":
        ok(["run", argv[1]])
    if argv[0] == "diff":
        ok(["run", "fig-s4"])
        ok(["run", "fig-s4", "--results", "other-results"])
        if any("results/runs/fig-s4-" in a for a in argv):
            ok(["run", "fig-s4", "--set", 'contact_angle="30 deg"'])
            run_dir = sorted((root / "results" / "runs").glob("fig-s4-*"))[0]
            argv = [str(run_dir) if a.startswith("results/runs/fig-s4-") else a for a in argv]
    return argv


@pytest.mark.slow
@pytest.mark.parametrize("ex", RUN, ids=[f"{e.source}|{' '.join(e.argv)}" for e in RUN])
def test_example_runs(ex, in_project):
    runner = CliRunner()
    argv = _prepare(_argv(ex, in_project), in_project, runner)
    r = runner.invoke(cli.main, argv)
    # report --strict exits 1 when a verdict differs from the baseline, and in this project most
    # experiments have not run: 1 is its documented answer here
    allowed = {0, 1} if argv[:2] == ["report", "--strict"] else {0}
    assert r.exit_code in allowed, f"{ex}\n  exit {r.exit_code}: {r.output}{r.stderr if r.stderr_bytes else ''}"
