"""`beerepro run fig-s12 / freefall / stability-map` and `beerepro calibrate fig-s12` through click."""
import json

import pytest
from click.testing import CliRunner

from beerepro.cli import main


@pytest.fixture
def cli():
    return CliRunner()


@pytest.mark.parametrize("sets, needle", [
    (["sweep.frequency=[-5]"], "sweep.frequency"),                 # a negative frequency
    (["sweep.frequency=[5 Hz, -1 Hz]"], "sweep.frequency"),
    (["stroke_amplitude=200 deg"], "stroke_amplitude"),            # over 180°
    (["sweep.frequency=[]"], "at least one point"),                # a sweep with no points
    (["wing_spam=12 mm"], "unknown parameter"),                    # an unknown parameter name
    (["sweep.frequncy=[5]"], "unknown parameter"),
    (["mean_chord=4 kg"], "mean_chord"),                           # wrong dimension
])
def test_bad_input_is_one_line_exit_2_nothing_written(cli, tmp_path, sets, needle):
    out = tmp_path / "res"
    args = ["run", "fig-s12", "--results", str(out)]
    for s in sets:
        args += ["--set", s]
    r = cli.invoke(main, args)
    assert r.exit_code == 2, r.output
    assert needle in r.output
    assert len(r.output.strip().splitlines()) == 1
    assert "Traceback" not in r.output
    assert not out.exists()


def test_freefall_bad_pitch_rejected(cli, tmp_path):
    r = cli.invoke(main, ["run", "freefall", "--results", str(tmp_path / "r"), "--set", "initial_pitch=120 deg"])
    assert r.exit_code == 2 and "initial_pitch" in r.output
    assert not (tmp_path / "r").exists()


def test_calibrate_rejects_other_experiments_and_bad_options(cli):
    r = cli.invoke(main, ["calibrate", "fig-s4"])
    assert r.exit_code == 2 and "fig-s12" in r.output
    r = cli.invoke(main, ["calibrate", "fig-s12", "--target", "-1"])
    assert r.exit_code == 2
    r = cli.invoke(main, ["calibrate", "fig-s12", "--set", "stroke_amplitude=181 deg"])
    assert r.exit_code == 2 and "stroke_amplitude" in r.output


def test_calibrate_reports_the_search(cli, tmp_path):
    r = cli.invoke(main, ["calibrate", "fig-s12", "--grid", "2", "--json", "--results", str(tmp_path),
                          "--set", "stroke_amplitude=10 deg",
                          "--set", "stroke_amplitude_min=10 deg", "--set", "stroke_amplitude_max=20 deg",
                          "--set", "wing_span_max=12 mm"])
    assert r.exit_code == 0, r.output
    s = json.loads(r.output)
    assert s["found"] is False
    assert 0.98 < s["ratio_range"][0] <= s["ratio_range"][1] < 1.02
    assert s["torque_limited_ratio"] == pytest.approx(2.0, rel=0.03)
    assert set(s["sensitivity"]) == {"wing_span", "mean_chord", "stroke_amplitude"}
    assert 1.4 < s["stroke_exponent"] < 1.8
    # written beside the overridden run in the given root (it once went to the checkout's results/)
    assert list(tmp_path.glob("runs/fig-s12-*/calibration/summary.json"))


def test_help_has_examples(cli):
    r = cli.invoke(main, ["calibrate", "--help"])
    assert r.exit_code == 0 and "beerepro calibrate fig-s12" in r.output
