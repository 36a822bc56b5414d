"""Generators are named by the experiment whose data they write, and a bare `generate` lists them; `fit`
names the fit experiments when given another; `list` marks only the experiments that take a user's file."""
from click.testing import CliRunner

from beerepro import api
from beerepro.cli import main


def test_a_bare_generate_lists_the_generators_by_experiment():
    r = CliRunner().invoke(main, ["generate"])
    assert r.exit_code == 0
    names = [line.split()[0] for line in r.output.strip().splitlines()[1:]]
    assert "takeoff-speed" in names and "plate-resistance" in names and "takeoff" not in names
    assert all(n in {e.id for e in api.experiments()} or n.split("-")[0] in {"pressure", "pose"} for n in names)


def test_a_generator_by_its_experiment_and_by_its_old_name_write_the_same_bytes(tmp_path):
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    assert CliRunner().invoke(main, ["generate", "takeoff-speed", "--out", str(a)]).exit_code == 0
    assert CliRunner().invoke(main, ["generate", "takeoff", "--out", str(b)]).exit_code == 0
    assert a.read_bytes() == b.read_bytes()
    assert b"beerepro generate takeoff-speed --seed 9500" in a.read_bytes()


def test_an_experiment_with_several_generators_names_them():
    r = CliRunner().invoke(main, ["generate", "pressure"])
    assert r.exit_code == 2 and "pressure-openings, pressure-sealed" in r.stderr


def test_fit_of_an_experiment_that_takes_no_file_names_the_fit_experiments():
    r = CliRunner().invoke(main, ["fit", "fig-s4"])
    assert r.exit_code == 2
    assert "fig-s4 is not a fit experiment" in r.stderr and "plate-resistance" in r.stderr
    # an experiment that reads an optional file of its own (a wing planform) still runs on it
    assert "not a fit experiment" not in CliRunner().invoke(main, ["fit", "swim"]).stderr
    assert "inputs: none" not in r.stderr


def test_list_marks_the_fit_experiments_only():
    out = CliRunner().invoke(main, ["list"]).output
    marked = {line.split()[0] for line in out.splitlines() if line.rstrip().endswith("[fit]")}
    assert "plate-resistance" in marked and "takeoff-speed" in marked
    assert not marked & {"swim-identify", "swim-sweep-identified", "fig-s4"}  # committed data is no user file
