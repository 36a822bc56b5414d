"""Fuzzing the three ways input arrives: spec YAML, ``--set`` values and the CSV readers.

Whatever is given, beerepro either accepts it or refuses it with one line (exit 2, no traceback, a short
line, nothing written); it never crashes.  Hypothesis runs derandomized (the same examples on every
machine), with no example database (nothing written beside the tests) and a bounded number of examples,
so the suite takes well under a minute.

- specs and ``--set`` values go through the command line in-process (click's runner): ``show`` resolves
  everything a run resolves without computing; when it refuses, ``run`` must refuse the same way and
  write nothing;
- CSV files go through ``api.fit(..., write=False)``, which reads and checks the data and computes
  without drawing figures: it must return, or raise a one-line :class:`SpecError`, and write nothing.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner
from hypothesis import HealthCheck, event, given, settings, strategies as st

import beerepro
from beerepro import api
from beerepro.cli import main

from ..conftest import EXPERIMENTS
from .refusal import MAX_LINE, refused, snapshot

FUZZ = settings(derandomize=True, database=None, deadline=None, print_blob=False,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                       HealthCheck.function_scoped_fixture])
DATA = EXPERIMENTS / "data"
FIG_S4 = (EXPERIMENTS / "fig-s4.yaml").read_text(encoding="utf-8")

# --------------------------------------------------------------------- values that have broken parsers

NASTY = st.sampled_from([
    "", " ", "~", "null", "inf", "-.inf", ".nan", "NaN", "1e400", "-1e400", "1e-400", "0", "-0", "-1",
    "1e308 mN/m", "1e400 mN/m", "mN/m", "24.3 mN/m", "24.3 mN / m", "24.3", "3 kg", "5 deg", "1 rad",
    "2020-13-45", "2020-01-01", "0x1F", "0o17", "1_000", "true", "yes", "no", "on", "'quoted'", '"24.3 mN/m"',
    "[1, 2]", "[]", "{}", "{a: 1}", "&x [*x]", "*undefined", "!!python/object:os.system ls", "!!binary AAAA",
    "!custom 1", "{", "[", "]", "- a", "? a", "|\n  text", ">", "%YAML 1.1", "---", "...", "a: b: c",
    "\x00", "\x07", "\ufeff", "\ud7ff", "é", "10 µm", "1e10 um", "1" * 5000, "9" * 310, "1." + "0" * 5000,
    "1" * 300 + " mN/m", "{frame:0999999999d}", "{frame:{frame}}", "f{frame:05d}.png",
    "[" * 200 + "]" * 200, "x" * 100_000,
])
TEXTS = st.text(alphabet=st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=40)
VALUES = st.one_of(NASTY, TEXTS, st.floats(allow_nan=True, allow_infinity=True).map(repr),
                   st.integers(min_value=-10**400, max_value=10**400).map(str),
                   st.tuples(st.floats(allow_nan=False, allow_infinity=False, width=32),
                             st.sampled_from(["mN/m", "m", "um", "kg/m^3", "deg", "s", "Hz", "V", "foo"])
                             ).map(lambda t: f"{t[0]} {t[1]}"))
FIG_S4_NAMES = ["surface_tension", "water_density", "gravity", "chamber_height", "stated_max_radius",
                "opening_radius", "radius_min", "radius_max", "n_points", "contact_angle", "clean_surface_tension"]


def _show_or_refuse(args: list, where: Path) -> None:
    """``show`` accepts or refuses; a refusal is the contract, and ``run`` refuses the same input the same way."""
    r = CliRunner().invoke(main, ["show", *map(str, args)])
    if r.exit_code == 0:
        assert r.exception is None
        event("accepted")
        return
    event("refused: " + " ".join(r.stderr.split(": ")[-1].split()[:3]))
    line = refused(["show", *args], where)
    ran = refused(["run", *args, "--results", where / "res"], where)
    assert ran.split(": ")[0] == line.split(": ")[0], (line, ran)  # located at the same place


# --------------------------------------------------------------------- spec YAML


def _replace_value(text: str, name: str, value: str) -> str:
    out = []
    for ln in text.splitlines():
        if ln.strip().startswith(f"{name}:"):
            indent = ln[:len(ln) - len(ln.lstrip())]
            ln = f"{indent}{name}: {value}"
        out.append(ln)
    return "\n".join(out) + "\n"


SPEC_EDITS = st.one_of(
    st.tuples(st.just("value"), st.sampled_from(FIG_S4_NAMES + ["id", "analysis", "seed", "paper_value", "unit",
                                                               "computed", "range", "sweep", "title"]), VALUES),
    st.tuples(st.just("bytes"), st.integers(0, len(FIG_S4.encode())), st.binary(min_size=1, max_size=8)),
    st.tuples(st.just("cut"), st.integers(0, len(FIG_S4)), st.integers(0, 200)),
    st.tuples(st.just("yaml"), st.recursive(st.one_of(st.none(), st.booleans(), st.floats(), TEXTS,
                                                      st.integers(-10**30, 10**30)),
                                            lambda kids: st.lists(kids, max_size=4) |
                                            st.dictionaries(TEXTS, kids, max_size=4), max_leaves=20), st.just(0)),
)


def _edited_spec(edit) -> bytes:
    kind, a, b = edit
    base = FIG_S4.replace("id: fig-s4", "id: fuzzed")
    if kind == "value":
        return _replace_value(base, a, b).encode("utf-8", "surrogatepass")
    if kind == "bytes":
        raw = base.encode()
        return raw[:a] + b + raw[a:]
    if kind == "cut":
        return (base[:a] + base[a + b:]).encode()
    return yaml.safe_dump({"id": "fuzzed", "title": "t", "source": {"section": "x"}, "analysis": "fig-s4",
                           "params": a}).encode()


@pytest.mark.slow
@settings(FUZZ, max_examples=100)
@given(edit=SPEC_EDITS)
def test_fuzzed_specs_are_accepted_or_refused_in_one_line(edit):
    with tempfile.TemporaryDirectory(prefix="beerepro-fuzz-") as d:
        p = Path(d) / "spec.yaml"
        p.write_bytes(_edited_spec(edit))
        _show_or_refuse([p], Path(d))


# --------------------------------------------------------------------- --set values


@pytest.mark.slow
@settings(FUZZ, max_examples=80)
@given(name=st.one_of(st.sampled_from(FIG_S4_NAMES + ["seed", "sweep.contact_angle", "sweep.bogus"]), TEXTS),
       value=VALUES)
def test_fuzzed_set_values_are_accepted_or_refused_in_one_line(name, value):
    if "\x00" in name or "\x00" in value:
        return  # a NUL cannot be passed in a command-line argument
    with tempfile.TemporaryDirectory(prefix="beerepro-fuzz-") as d:
        _show_or_refuse(["fig-s4", "--set", f"{name}={value}"], Path(d))


# --------------------------------------------------------------------- CSV readers

FITS = {  # experiment -> (the fuzzed input, its shipped file, the other inputs as shipped)
    "table-s1": ("data", "table_s1_components.csv", {}),
    "plate-resistance": ("data", "plate_resistance_synthetic.csv", {}),
    "scale": ("labels", "scale_aquarium_synthetic.csv", {}),
    "takeoff-speed": ("data", "takeoff_fig_s6_synthetic.csv", {}),
    "pose": ("labels", "pose_labels_synthetic.csv", {"geometry": DATA / "pose_geometry.csv"}),
    "pose-geometry": ("geometry", "pose_geometry.csv", {"labels": DATA / "pose_labels_synthetic.csv"}),
    "pressure": ("data", "pressure_fig_s7_openings.csv", {}),
    "pressure-reference": ("reference", "pressure_fig_s7_sealed.csv", {"data": DATA / "pressure_fig_s7_openings.csv"}),
    "water-momentum": ("pressure", "pressure_fig_s7_openings.csv", {}),
}
#: the experiment each fuzzed case runs (a key names one input of it)
EXPERIMENT_OF = {"pose-geometry": "pose", "pressure-reference": "pressure"}
CELLS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64).map(lambda x: f"{x:.6g}"),
    st.integers(-10**25, 10**25).map(str), st.sampled_from(["", " ", "nan", "inf", "-inf", "NA", "1e400", "0",
                                                            "-1", "1e300", "centroid", "a", "1,2", '"', "1" * 10_000]),
    st.text(alphabet=st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=12))


def _shipped_rows(file: str) -> tuple[list[str], list[dict]]:
    import csv

    lines = [ln for ln in (DATA / file).read_text(encoding="utf-8").splitlines() if not ln.startswith("#")]
    rows = list(csv.DictReader(lines))
    return list(rows[0].keys()), rows


@st.composite
def csv_files(draw):
    """A slice of a shipped input, its header sometimes shuffled, cut or doubled, and a few cells replaced."""
    experiment = draw(st.sampled_from(sorted(FITS)))
    name = EXPERIMENT_OF.get(experiment, experiment)
    fuzzed, file, others = FITS[experiment]
    cols, shipped = _shipped_rows(file)
    header = list(cols)
    if draw(st.integers(0, 3)) == 0:
        header = draw(st.permutations(header))
        header = header[:len(header) - draw(st.integers(0, 1))]
        if draw(st.booleans()):
            header.append(draw(st.sampled_from(cols + ["extra", " " + cols[0], ""])))
    block = 12 if file == "pose_labels_synthetic.csv" else 1  # whole frames: 11 points and the centroid
    start = block * draw(st.integers(0, len(shipped) // block - 1))
    rows = [[r.get(c, "1") for c in header] for r in shipped[start:start + block * draw(st.integers(0, 60 // block))]]
    for _ in range(draw(st.integers(0, 3)) if rows else 0):
        rows[draw(st.integers(0, len(rows) - 1))][draw(st.integers(0, len(header) - 1))] = draw(CELLS)
    text = "\n".join([",".join(header)] + [",".join(r) for r in rows]) + "\n"
    if draw(st.booleans()):
        text = "# a comment line\n" + text
    raw = text.encode("utf-8")
    if draw(st.integers(0, 7)) == 0:  # now and then, bytes that are not text
        at = draw(st.integers(0, len(raw)))
        raw = raw[:at] + draw(st.binary(min_size=1, max_size=4)) + raw[at:]
    return name, fuzzed, others, raw


@pytest.mark.slow
@settings(FUZZ, max_examples=200)
@given(case=csv_files())
def test_fuzzed_csv_files_are_accepted_or_refused_in_one_line(case):
    name, fuzzed, others, raw = case
    with tempfile.TemporaryDirectory(prefix="beerepro-fuzz-") as d:
        p = Path(d) / "input.csv"
        p.write_bytes(raw)
        before = snapshot(Path(d))
        try:
            beerepro.fit(name, {fuzzed: p, **others}, results=Path(d) / "res", write=False)
            event(f"{name}: accepted")
        except beerepro.SpecError as exc:
            line = exc.one_line()
            event(f"{name}: refused: " + " ".join(exc.message.split()[:2]))
            assert "\n" not in line and len(line) <= MAX_LINE, line[:300]
        assert snapshot(Path(d)) == before


IDENTIFY_INPUTS = {"identified": "swim_identified.csv", "samples": "swim_identified_samples.csv",
                   "starts": "swim_identified_starts.csv", "front": "swim_identified_front.csv"}


@st.composite
def identified_files(draw):
    """swim-identify's committed identification with a few cells of its identified set (or its header)
    replaced; the samples, starts and front as shipped."""
    cols, shipped = _shipped_rows(IDENTIFY_INPUTS["identified"])
    header = list(cols)
    if draw(st.integers(0, 3)) == 0:
        header[draw(st.integers(0, len(header) - 1))] = draw(st.sampled_from(["", "extra", " value", cols[0]]))
    rows = [[r.get(c, "1") for c in cols] for r in shipped]
    for _ in range(draw(st.integers(1, 3))):
        rows[draw(st.integers(0, len(rows) - 1))][draw(st.integers(0, len(cols) - 1))] = draw(CELLS)
    if draw(st.integers(0, 3)) == 0:
        rows = rows[:draw(st.integers(0, len(rows)))]
    return ("\n".join([",".join(header)] + [",".join(r) for r in rows]) + "\n").encode("utf-8")


@pytest.mark.slow
@settings(FUZZ, max_examples=12)
@given(raw=identified_files())
def test_a_fuzzed_identification_is_accepted_or_refused_in_one_line(raw):
    """swim-identify reads the committed search back and reruns its sets: a set that does not read as one is
    refused in one line, one that does is simulated (each accepted case costs a few seconds)."""
    with tempfile.TemporaryDirectory(prefix="beerepro-fuzz-") as d:
        p = Path(d) / "identified.csv"
        p.write_bytes(raw)
        ins = {k: DATA / f for k, f in IDENTIFY_INPUTS.items()}
        ins["identified"] = p
        before = snapshot(Path(d))
        try:
            beerepro.fit("swim-identify", ins, results=Path(d) / "res", write=False)
            event("swim-identify: accepted")
        except beerepro.SpecError as exc:
            line = exc.one_line()
            event("swim-identify: refused: " + " ".join(exc.message.split()[:2]))
            assert "\n" not in line and len(line) <= MAX_LINE, line[:300]
        assert snapshot(Path(d)) == before


def test_the_fuzz_strategies_reach_both_outcomes():
    """The generators are not all-bad: shipped-like inputs pass, so an accepting path is exercised."""
    ok = (DATA / "table_s1_components.csv").read_bytes()
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "input.csv"
        p.write_bytes(ok)
        beerepro.fit("table-s1", {"data": p}, results=Path(d) / "res", write=False)
        p.write_bytes(ok.replace(b"mass_mg_high", b"mass_mg_low", 1))
        with pytest.raises(beerepro.SpecError, match="named twice"):
            beerepro.fit("table-s1", {"data": p}, results=Path(d) / "res", write=False)
