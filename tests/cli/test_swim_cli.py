"""`beerepro run swim / swim-sweep / hover` through click's runner: options, outputs, bad input."""
import pandas as pd
import pytest
from click.testing import CliRunner

from beerepro.cli import main

FAST = ["--set", "duration=0.1s", "--set", "frequency=20Hz", "--set", "strips=4", "--set", "steady_periods=1",
        "--set", "samples_per_period=10", "--set", "backend=numpy"]


@pytest.fixture
def cli():
    return CliRunner()


@pytest.mark.slow
@pytest.mark.figures
def test_run_swim_writes_tables_and_figures(cli, tmp_path):
    r = cli.invoke(main, ["run", "swim", "--results", str(tmp_path)] + FAST)
    assert r.exit_code == 0, r.output
    # a run with --set is not the shipped run: it has its own folder under runs/
    assert not (tmp_path / "swim").exists()
    (d,) = (tmp_path / "runs").glob("swim-*")
    assert list(pd.read_csv(d / "tables" / "summary.csv").columns) == [
        "max_abs_pitch_deg", "max_abs_roll_deg", "pitch_amplitude_deg", "pitch_bias_deg", "mean_ascent_speed_mps",
        "stable"]
    assert pd.read_csv(d / "tables" / "trajectory.csv").columns[0] == "t_s"
    for f in ("swim_attitude.png", "swim_sketch.png"):
        assert (d / "figures" / f).is_file()


@pytest.mark.parametrize("setting,frag", [
    ("fluid_density=-5 kg/m^3", "must be >= 0"),
    ("frequency=0 Hz", "must be > 0"),
    ("gravity=3 m", "dimension"),
    ("solver=euler", "must be one of"),
    ("initial_pitch=120 deg", "must be <="),
])
def test_bad_input_exit_2_nothing_written(cli, tmp_path, setting, frag):
    r = cli.invoke(main, ["run", "swim", "--results", str(tmp_path)] + FAST + ["--set", setting])
    assert r.exit_code == 2, r.output
    assert frag in r.output
    assert len(r.output.strip().splitlines()) == 1
    assert not (tmp_path / "swim").exists()


@pytest.mark.slow
def test_planform_that_does_not_close(cli, tmp_path):
    bad = tmp_path / "wing.csv"
    bad.write_text("span_fraction,chord_fraction\n0,1\n0.5,1.2\n1,0.4\n")
    r = cli.invoke(main, ["fit", "swim", "--planform", str(bad), "--results", str(tmp_path / "out")] + FAST)
    assert r.exit_code == 2, r.output
    assert "does not close" in r.output and "wing.csv" in r.output
    assert not (tmp_path / "out" / "swim").exists()
    good = tmp_path / "tri.csv"
    good.write_text("span_fraction,chord_fraction\n0,2\n1,0\n")
    r = cli.invoke(main, ["fit", "swim", "--planform", str(good), "--results", str(tmp_path / "out")] + FAST +
                   ["--set", "duration=0.05s"])
    assert r.exit_code == 0, r.output


def test_show_lists_assumptions(cli):
    r = cli.invoke(main, ["show", "swim"])
    assert r.exit_code == 0
    for name in ("actuator_amplitude", "hinge_stiffness", "wing_added_mass", "frequency"):
        assert name in r.output
