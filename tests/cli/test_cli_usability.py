"""What a new user met on the command line."""
import json
import os
import shutil

import pytest
from click.testing import CliRunner

import beerepro
from beerepro.cli import main

from ..conftest import EXPERIMENTS

PLATES = EXPERIMENTS / "data" / "plate_resistance_synthetic.csv"
OPENINGS = EXPERIMENTS / "data" / "pressure_fig_s7_openings.csv"
LABELS = EXPERIMENTS / "data" / "pose_labels_synthetic.csv"


@pytest.fixture
def cli():
    return CliRunner()


def _one_line_error(r) -> str:
    assert r.exit_code == 2, r.output
    lines = r.output.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.output, r.output
    return lines[0]


# ------------------------------------------------------------------ a bare number on the command line

def test_bare_number_for_a_dimensional_parameter_is_refused_with_the_unit_suggested(cli, results):
    line = _one_line_error(cli.invoke(main, ["run", "fig-s4", "--set", "surface_tension=24.3",
                                             "--results", str(results)]))
    assert line == "error: --set surface_tension: a plain number has no unit here (did you mean 24.3 mN/m?)"
    assert list(results.iterdir()) == []           # nothing written


def test_bare_numbers_in_a_sweep_and_in_fit_options_are_refused(cli, results):
    line = _one_line_error(cli.invoke(main, ["run", "fig-s4", "--set", "sweep.contact_angle=[10, 20]",
                                             "--results", str(results)]))
    assert "--set sweep.contact_angle" in line and "10 deg" in line
    line = _one_line_error(cli.invoke(main, ["fit", "water-momentum", "--pressure", str(OPENINGS),
                                             "--exit-time", "1.1", "--results", str(results)]))
    assert line.startswith("error: --exit-time: ") and "1.1 ms" in line
    assert not (results / "user").exists()


def test_numbers_that_need_no_unit_still_work(cli, results):
    # zero means the same in every unit; dimensionless and integer parameters take plain numbers
    r = cli.invoke(main, ["show", "fig-s4", "--set", "contact_angle=0", "--set", "n_points=50"])
    assert r.exit_code == 0, r.output
    # the Python API, like a spec, keeps SI numbers
    out = beerepro.run("fig-s4", params={"surface_tension": 0.0243}, write=False)
    assert out.values["max_radius"] > 0


# ------------------------------------------------------------------ where results go by default

@pytest.mark.slow
def test_default_results_root_is_the_project_you_stand_in_else_dot_results(cli, tmp_path, monkeypatch):
    outside = tmp_path / "elsewhere"
    outside.mkdir()
    monkeypatch.chdir(outside)
    r = cli.invoke(main, ["run", "text-s1"])
    assert r.exit_code == 0, r.output
    assert (outside / "results" / "text-s1" / "manifest.json").is_file()

    project = tmp_path / "project"
    (project / "experiments").mkdir(parents=True)
    shutil.copy(EXPERIMENTS / "text-s1.yaml", project / "experiments" / "mine.yaml")
    (project / "analysis" / "deep").mkdir(parents=True)
    monkeypatch.chdir(project / "analysis" / "deep")
    r = cli.invoke(main, ["run", "text-s1"])
    assert r.exit_code == 0, r.output
    assert (project / "results" / "text-s1" / "manifest.json").is_file()
    assert not (project / "analysis" / "deep" / "results").exists()
    help_text = cli.invoke(main, ["run", "--help"]).output
    assert "./results" in help_text and "experiments/*.yaml" in help_text


# ------------------------------------------------------------------ per-experiment help

@pytest.mark.slow
def test_fit_help_for_one_experiment_lists_its_inputs_and_parameters(cli):
    r = cli.invoke(main, ["fit", "pressure", "--help"])
    assert r.exit_code == 0, r.output
    flat = " ".join(r.output.split())
    for needle in ("--reference FILE", "--exit-time VALUE", "t_s [-10000 to 10000 s], pressure_pa [-1e+08 to 1e+08 Pa]",
                   "1.1 ms", "(optional)"):
        assert needle in flat, needle
    r = cli.invoke(main, ["fit", "--help"])
    assert r.exit_code == 0 and "plate-resistance" in r.output and "fit NAME --help" in r.output


def test_show_lists_input_columns_parameter_ranges_and_sources(cli):
    r = cli.invoke(main, ["show", "pose"])
    assert r.exit_code == 0, r.output
    flat = " ".join(r.output.split())
    # each numeric column with the plausible range the reader holds it to
    assert "columns frame [0 to 9.0072e+15 (frame number), whole], point, u_px [-1e+06 to 1e+06 px]" in flat
    assert "columns point, x_m [-1 to 1 m], y_m [-1 to 1 m], z_m [-1 to 1 m]" in flat
    assert "range 30 Hz – 240 Hz" in r.output        # an assumption's stated range
    assert "(> 0 mm)" in r.output                      # a declared bound, in the parameter's unit
    r = cli.invoke(main, ["show", "fig-s12"])
    assert "[source: Text S7.2]" in r.output


@pytest.mark.slow
def test_the_help_examples_of_fit_run(cli, results):
    # the README's and fit --help's plate example, on the shipped plate data
    r = cli.invoke(main, ["fit", "plate-resistance", "--data", str(PLATES), "--set", "onset_method=linear-above",
                          "--set", "ohmic_min_voltage=3 V", "--results", str(results)])
    assert r.exit_code == 0, r.output
    assert (results / "user" / "plate-resistance" / "claims.csv").is_file()


# ------------------------------------------------------------------ name what the user typed

@pytest.mark.slow
def test_fit_pose_without_geometry_says_which_file_it_used(cli, results):
    r = cli.invoke(main, ["fit", "pose", "--labels", str(LABELS), "--results", str(results)])
    assert r.exit_code == 0, r.output
    assert "note: --geometry not given; pose used the shipped geometry file" in r.output
    assert "pose_geometry.csv" in r.output


def test_a_unit_error_in_a_fit_option_names_that_option(cli, results):
    line = _one_line_error(cli.invoke(main, ["fit", "water-momentum", "--pressure", str(OPENINGS),
                                             "--exit-time", "1kg", "--results", str(results)]))
    assert line.startswith("error: --exit-time: ") and "--set" not in line


# ------------------------------------------------------------------ --json

@pytest.mark.slow
def test_json_output_of_list_show_run_and_report(cli, results):
    listed = json.loads(cli.invoke(main, ["list", "--json"]).output)
    assert {"fig-s4", "text-s1"} <= {e["id"] for e in listed}
    shown = json.loads(cli.invoke(main, ["show", "fig-s4", "--json"]).output)
    st = next(p for p in shown["parameters"] if p["name"] == "surface_tension")
    assert st["unit"] == "mN/m" and st["value"] == pytest.approx(24.3)
    r = CliRunner(mix_stderr=False) if "mix_stderr" in CliRunner.__init__.__code__.co_varnames else CliRunner()
    out = r.invoke(main, ["run", "fig-s4", "--results", str(results), "--json"])
    assert out.exit_code == 0
    ran = json.loads(out.stdout)
    assert ran[0]["id"] == "fig-s4" and sum(ran[0]["verdicts"].values()) == len(ran[0]["claims"]) > 0
    rep = json.loads(r.invoke(main, ["report", "--results", str(results), "--json"]).stdout)
    assert rep["verdicts"] == ran[0]["verdicts"] and "text-s1" in rep["missing"]


# ------------------------------------------------------------------ shell completion

@pytest.mark.slow
def test_shell_completion_offers_experiment_ids(cli):
    env = {"_BEEREPRO_COMPLETE": "bash_complete", "COMP_WORDS": "beerepro fit p", "COMP_CWORD": "2"}
    r = cli.invoke(main, [], env=env, prog_name="beerepro")
    offered = {ln.split(",", 1)[1] for ln in r.output.split() if "," in ln}
    assert offered == {"plate-resistance", "pose", "pressure"}       # fit offers the fit experiments only
    env["COMP_WORDS"] = "beerepro run fig"
    r = cli.invoke(main, [], env=env, prog_name="beerepro")
    assert {ln.split(",", 1)[1] for ln in r.output.split() if "," in ln} == {"fig-s12", "fig-s4"}


@pytest.mark.parametrize("ref, says", [("user/plate-resistance", "`beerepro fit EXPERIMENT --data FILE`"),
                                       ("swim", "run `beerepro run swim` first"),
                                       ("runs/swim-0a1b2c3d", "`beerepro run EXPERIMENT --set NAME=VALUE`")])
def test_figures_of_missing_results_names_the_command_that_makes_them(tmp_path, ref, says):
    """`figures user/ID` names the command that writes there, not `beerepro run user/ID`, which is none."""
    from click.testing import CliRunner

    from beerepro.cli import main

    r = CliRunner().invoke(main, ["figures", ref, "--results", str(tmp_path)])
    assert r.exit_code == 2
    assert says in r.stderr and "beerepro run user/" not in r.stderr
