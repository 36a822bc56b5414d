"""Text S4 commands through click's runner: the fits on user files, and bad input (exit 2, nothing written)."""
import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from beerepro.cli import main
from beerepro.physics import takeoff as tk

from ..conftest import EXPERIMENTS

OPENINGS = EXPERIMENTS / "data" / "pressure_fig_s7_openings.csv"
TRACKS = EXPERIMENTS / "data" / "takeoff_fig_s6_synthetic.csv"


@pytest.fixture
def cli():
    return CliRunner()


def _trace(path, t, p):
    pd.DataFrame({"t_s": t, "pressure_pa": p}).to_csv(path, index=False)
    return path


def _good_trace(path):
    t = np.arange(-0.5e-3, 3e-3, 2e-6)
    return _trace(path, t, tk.friedlander_pulse(t, amplitude=1e5, t_rise=0.1e-3, rise_time=20e-6, width=1.2e-3,
                                                decay=2.0, bubble_period=1e-3, tail_decay=1e-3))


@pytest.mark.slow
def test_fit_water_momentum_with_units_and_trajectory(cli, tmp_path):
    t = np.arange(0, 3e-3, 1 / 9500)
    traj = tmp_path / "traj.csv"
    pd.DataFrame({"t_s": t, "z_m": 3.0 * t}).to_csv(traj, index=False)
    res = tmp_path / "out"
    r = cli.invoke(main, ["fit", "water-momentum", "--pressure", str(OPENINGS), "--exit-time", "1.1ms",
                          "--exit-speed", "3 m/s", "--trajectory", str(traj), "--results", str(res)])
    assert r.exit_code == 0, r.output
    b = pd.read_csv(res / "user" / "water-momentum" / "tables" / "impulse_budget.csv")
    assert list(b["term"]) == ["explosion", "viscous", "drag", "surface_tension", "gravity"]
    # the trajectory moves at 3 m/s throughout: drag = -½ ρ C_D v² A_t t_exit
    assert b.set_index("term").loc["drag", "impulse_n_s"] == pytest.approx(-0.5 * 998 * 9 * 94e-6 * 1.1e-3, rel=1e-3)
    v = pd.read_csv(res / "user" / "water-momentum" / "values.csv").set_index("name")["value"]
    assert v["net_impulse"] == pytest.approx(v["robot_momentum"] + v["water_momentum"])
    assert v["robot_momentum"] == pytest.approx(170e-6 * 3)
    c = pd.read_csv(res / "user" / "water-momentum" / "claims.csv")
    assert set(c.loc[c.claim_id == "s4-pw-openings-2", "basis"]) == {"user-data"}


@pytest.mark.slow
@pytest.mark.figures
def test_fit_pressure_and_takeoff_speed(cli, tmp_path):
    res = tmp_path / "out"
    r = cli.invoke(main, ["fit", "pressure", "--data", str(_good_trace(tmp_path / "p.csv")), "--results", str(res)])
    assert r.exit_code == 0, r.output
    ev = pd.read_csv(res / "user" / "pressure" / "tables" / "pressure_events.csv")
    assert list(ev.columns[1:4]) == ["event", "label", "t_s"] and "pressure_pa" in ev.columns
    assert (res / "user" / "pressure" / "figures" / "fig_s7ab_pressure.png").is_file()
    r = cli.invoke(main, ["fit", "takeoff-speed", "--data", str(TRACKS), "--results", str(res)])
    assert r.exit_code == 0, r.output
    assert (res / "user" / "takeoff-speed" / "tables" / "group_stats.csv").is_file()


def _bad(cli, tmp_path, args, frag):
    res = tmp_path / "out"
    r = cli.invoke(main, args + ["--results", str(res)])
    assert r.exit_code == 2, r.output
    msg = r.output.strip()
    assert len(msg.splitlines()) == 1, msg
    assert frag in msg, msg
    assert not res.exists() or not any(res.iterdir()), "nothing may be written"
    return msg


def test_trajectory_with_one_point(cli, tmp_path):
    f = tmp_path / "one.csv"
    pd.DataFrame({"trial": ["T1"], "group": ["g"], "t_s": [0.0], "x_m": [0.0], "z_m": [0.0]}).to_csv(f, index=False)
    msg = _bad(cli, tmp_path, ["fit", "takeoff-speed", "--data", str(f)], "at least 4 points")
    assert "one.csv" in msg and "T1" in msg


def test_trace_with_no_positive_pulse(cli, tmp_path):
    t = np.arange(-1e-3, 3e-3, 2e-6)
    f = _trace(tmp_path / "flat.csv", t, 50 * np.random.default_rng(1).standard_normal(t.size))
    msg = _bad(cli, tmp_path, ["fit", "pressure", "--data", str(f)], "no positive pulse")
    assert "flat.csv" in msg


def test_non_monotonic_time(cli, tmp_path):
    d = pd.read_csv(_good_trace(tmp_path / "p.csv"))
    d.loc[[100, 101], "t_s"] = d.loc[[101, 100], "t_s"].to_numpy()
    f = tmp_path / "swapped.csv"
    d.to_csv(f, index=False)
    _bad(cli, tmp_path, ["fit", "pressure", "--data", str(f)], "not strictly increasing")
    _bad(cli, tmp_path, ["fit", "water-momentum", "--pressure", str(f)], "not strictly increasing")


def test_exit_time_outside_the_trace(cli, tmp_path):
    f = _good_trace(tmp_path / "p.csv")
    msg = _bad(cli, tmp_path, ["fit", "water-momentum", "--pressure", str(f), "--exit-time", "10ms",
                               "--exit-speed", "3 m/s"], "outside the trace")
    assert "p.csv" in msg


def test_missing_column(cli, tmp_path):
    f = tmp_path / "nocol.csv"
    pd.DataFrame({"t_s": [0.0, 1e-4], "p": [0.0, 1.0]}).to_csv(f, index=False)
    msg = _bad(cli, tmp_path, ["fit", "pressure", "--data", str(f)], "missing column")
    assert "pressure_pa" in msg
    f2 = tmp_path / "noz.csv"
    pd.DataFrame({"trial": ["a"], "group": ["g"], "t_s": [0.0], "x_m": [0.0]}).to_csv(f2, index=False)
    _bad(cli, tmp_path, ["fit", "takeoff-speed", "--data", str(f2)], "z_m")


def test_bad_parameter_value(cli, tmp_path):
    _bad(cli, tmp_path, ["fit", "water-momentum", "--pressure", str(OPENINGS), "--exit-time", "3 m"],
         "dimension")


@pytest.mark.slow
def test_errors_name_the_option_the_user_typed(cli, tmp_path):
    msg = _bad(cli, tmp_path, ["fit", "water-momentum", "--pressure", str(OPENINGS), "--velocity-profile",
                               "trajectory"], "needs a trajectory input")
    assert msg.startswith("error: --velocity-profile:"), msg
    t = np.arange(0, 3e-3, 1 / 9500)
    traj = tmp_path / "traj.csv"
    pd.DataFrame({"t_s": t, "z_m": 3.0 * t}).to_csv(traj, index=False)
    msg = _bad(cli, tmp_path, ["fit", "water-momentum", "--pressure", str(OPENINGS), "--reference-trajectory",
                               str(traj)], "needs a reference pressure trace")
    assert msg.startswith("error: --reference-trajectory:"), msg


@pytest.mark.parametrize("window", ["10 s", "5 ms"])
def test_a_smoothing_window_longer_than_the_trace_is_one_line_with_both_lengths(cli, tmp_path, window):
    """(was an IndexError): the shipped traces are 4.5 ms long; a window of 5 ms or more is refused."""
    r = cli.invoke(main, ["run", "pressure", "--set", f"smooth_window={window}", "--results", str(tmp_path)])
    assert r.exit_code == 2, r.output
    line = r.stderr.strip().splitlines()[-1]
    assert "smooth_window" in line and "more than the whole trace" in line and "samples" in line
    assert "Traceback" not in r.output
    assert not any(tmp_path.iterdir())


def test_a_window_within_the_trace_still_runs():
    from beerepro.physics.takeoff.signals import DataError, samples_in

    t = np.linspace(0, 1e-3, 101)
    assert samples_in(t, 1e-3, "w") == 100
    with pytest.raises(DataError, match="w of 2 ms spans 200 samples"):
        samples_in(t, 2e-3, "w")
