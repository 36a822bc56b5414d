"""Text S4 analyses end to end: speed round trip, pressure events on files, the impulse budget."""
import numpy as np
import pandas as pd
import pytest

import beerepro
from beerepro.engine.spec.data import write_csv_with_header
from beerepro.engine.spec.spec import experiments_dir
from beerepro.physics import takeoff as tk
from beerepro.synthetic import pressure as psyn

from ..conftest import EXPERIMENTS
from beerepro.synthetic import takeoff as tsyn


@pytest.fixture
def shipped_takeoff(shipped_run):
    return shipped_run("takeoff-speed")


def test_takeoff_round_trip_recovers_every_trial_within_its_error(tmp_path):
    pts, truth = tsyn.make(seed=11)  # a different seed from the shipped file
    f = tmp_path / "tracks.csv"
    pts.to_csv(f, index=False)
    out = beerepro.fit("takeoff-speed", {"data": f}, write=False)
    per = out.tables["takeoff_speed"].merge(truth, on=["trial", "group"], suffixes=("", "_true"))
    assert len(per) == 16
    for ax in ("vx", "vz"):
        pull = (per[f"{ax}_mps"] - per[f"{ax}_mps_true"]) / per[f"{ax}_stderr_mps"]
        assert pull.abs().max() < 4.5, ax
    red = out.tables["group_reductions"]
    row = red[(red.from_group == "chamber-sealed") & (red.axis == "vertical")].iloc[0]
    assert row.ci_low_pct < 57 < row.ci_high_pct
    assert out.values["vz_reduction_chamber"] == pytest.approx(0.57, abs=0.01)
    assert out.values["vx_reduction_robot"] == pytest.approx(0.83, abs=0.01)
    assert out.values["vz_reduction_robot"] == pytest.approx(0.37, abs=0.01)
    assert out.values["vz_over_vx_chamber"] == pytest.approx(6.0, rel=0.03)


def test_shipped_takeoff_claims_are_round_trips(shipped_takeoff):
    c = shipped_takeoff.claims
    assert set(c["verdict"]) == {"not-checkable"}
    assert set(c["basis"]) == {"synthetic"}
    assert c["note"].str.startswith("round trip holds").all()
    st = shipped_takeoff.tables["group_stats"].set_index("group")
    assert st.loc["robot-sealed", "n_trials"] == 1 and np.isnan(st.loc["robot-sealed", "vz_std_mps"])
    assert "single trial" in st.loc["robot-sealed", "note"]
    assert list(shipped_takeoff.tables["takeoff_speed"].columns[:6]) == [
        "trial", "group", "vx_mps", "vz_mps", "vx_stderr_mps", "vz_stderr_mps"]


def test_group_statistics_against_hand_worked_numbers(tmp_path):
    # three trials with known, noise-free ballistic tracks: vz = 1, 2, 3 m/s in group A; 1.5 in group B
    t = np.arange(0, 10e-3, 1e-4)
    rows = []
    for trial, group, vz in (("a1", "A", 1.0), ("a2", "A", 2.0), ("a3", "A", 3.0), ("b1", "B", 1.5)):
        for ti in t:
            rows.append((trial, group, ti, 0.1 * ti, vz * ti - 4.9 * ti ** 2))
    f = tmp_path / "hand.csv"
    pd.DataFrame(rows, columns=["trial", "group", "t_s", "x_m", "z_m"]).to_csv(f, index=False)
    out = beerepro.fit("takeoff-speed", {"data": f}, {"clearance_height": "0.01 mm", "air_density": 0},
                       write=False)
    st = out.tables["group_stats"].set_index("group")
    assert st.loc["A", "vz_mean_mps"] == pytest.approx(2.0, abs=1e-3)
    assert st.loc["A", "vz_std_mps"] == pytest.approx(1.0, abs=1e-3)  # sample std of 1, 2, 3
    red = out.tables["group_reductions"].set_index("axis")
    assert red.loc["vertical", "reduction_pct"] == pytest.approx(25.0, abs=0.1)  # 1 - 1.5/2


def _trace_file(path, t, p, header=None):
    write_csv_with_header(pd.DataFrame({"t_s": t, "pressure_pa": p}), path, header or ["analytic test trace"])
    return path


def test_pressure_events_of_an_analytic_trace_file(tmp_path):
    t = np.arange(-0.5e-3, 3e-3, 1e-6)
    shape = dict(amplitude=8e4, t_rise=0.15e-3, rise_time=20e-6, width=1.0e-3, decay=1.2, bubble_period=1e-3,
                 tail_decay=1e-3)
    f = _trace_file(tmp_path / "trace.csv", t, tk.friedlander_pulse(t, **shape) + 2000.0)
    out = beerepro.fit("pressure", {"data": f}, {"smooth_window": "0 us"}, write=False)
    ev = out.tables["pressure_events"].set_index("event")
    assert list(out.tables["pressure_events"]["event"]) == ["ignition", "rise", "peak", "fall"]
    assert ev.loc["rise", "t_s"] == pytest.approx(0.15e-3, abs=1e-6)
    assert ev.loc["fall", "t_s"] == pytest.approx(1.15e-3, abs=1e-6)
    assert out.values["positive_pulse_width"] == pytest.approx(1.0e-3, abs=2e-6)
    closed = tk.friedlander_positive_impulse(amplitude=8e4, rise_time=20e-6, width=1.0e-3, decay=1.2)
    assert out.values["positive_impulse"] == pytest.approx(closed, rel=1e-4)
    assert np.isnan(out.values["peak_reduction_factor"])  # no reference: the shipped one is not mixed in


def test_shipped_pressure_run_recovers_its_calibration(shipped_run):
    out = shipped_run("pressure")
    v = out.values
    assert v["peak_reduction_factor"] == pytest.approx(3.4, rel=0.02)
    assert v["pulse_width_increase"] == pytest.approx(0.39, abs=0.015)
    assert v["reference_negative_before_exit"] == 1.0 and v["negative_before_exit"] == 0.0
    sh = psyn.calibrated_shapes()
    assert v["positive_pulse_width"] == pytest.approx(sh["openings"]["width"], rel=0.01)
    assert set(out.claims["basis"]) == {"synthetic"}  # synthetic traces, calibrated to the paper: synthetic


@pytest.fixture
def shipped_momentum(shipped_run):
    return shipped_run("water-momentum")


def test_shipped_water_momentum_budget(shipped_momentum):
    v = shipped_momentum.values
    assert v["water_momentum"] == pytest.approx(2e-3, abs=1e-5)  # calibration round trip
    assert v["reference_water_momentum"] == pytest.approx(7e-3, abs=2e-5)
    assert v["robot_momentum"] == pytest.approx(170e-6 * 3)
    assert v["net_impulse"] == pytest.approx(v["robot_momentum"] + v["water_momentum"])
    b = shipped_momentum.tables["impulse_budget"]
    assert list(b[b.case == "data"]["term"]) == ["explosion", "viscous", "drag", "surface_tension", "gravity"]
    assert b.loc[b.term == "surface_tension", "impulse_n_s"].tolist() == pytest.approx([-1.0692e-6, -2.2356e-6])
    # the paper's own numbers: 0.51 / 2.51 and 0.17 / 7.17
    assert v["stated_momentum_fraction"] == pytest.approx(0.51 / 2.51)
    assert v["reference_stated_momentum_fraction"] == pytest.approx(0.17 / 7.17)
    assert v["mass_for_10pct"] == pytest.approx(2e-3 / 27)
    verdicts = shipped_momentum.claims.set_index("claim_id")["verdict"]
    # the fraction rests on robot_mass, an assumption of this spec: a discrepancy
    assert verdicts["s4-10pct-openings"] == "discrepancy" and verdicts["s4-10pct-sealed"] == "reproduced"
    assert verdicts["s4-pw-openings-2"] == "not-checkable"


def test_profile_and_mass_sensitivity_tables(shipped_momentum):
    prof = shipped_momentum.tables["profile_sensitivity"]
    d = prof[prof.case == "data"].set_index("profile")
    # drag: constant profile is the upper bound, linear is a third of it
    assert d.loc["linear", "drag_mn_s"] == pytest.approx(d.loc["constant", "drag_mn_s"] / 3, rel=1e-3)
    assert d.loc["constant", "water_momentum_mn_s"] < d.loc["impulse", "water_momentum_mn_s"] < \
        d.loc["linear", "water_momentum_mn_s"]
    ms = shipped_momentum.tables["mass_sensitivity"]
    m = ms[ms.case == "data"].set_index("mass_mg")
    # p_w falls by Δm (v_exit + g t_exit): 25 mg × (3 m/s + 9.8 m/s² × 1.1 ms) = 75.27 µN·s
    assert m.loc[170, "water_momentum_mn_s"] - m.loc[195, "water_momentum_mn_s"] == pytest.approx(
        25e-6 * (3 + 9.8 * 1.1e-3) * 1e3, rel=1e-6)


def test_water_momentum_with_a_trajectory_uses_it(tmp_path):
    t = np.arange(0, 4e-3, 1e-5)
    z = np.where(t < 1e-3, 1500 * t ** 2, 1.5e-3 + 3.0 * (t - 1e-3))  # u rises linearly to 3 m/s at 1 ms
    traj = tmp_path / "traj.csv"
    pd.DataFrame({"t_s": t, "z_m": z}).to_csv(traj, index=False)
    trace = experiments_dir() / "data" / "pressure_fig_s7_openings.csv"
    out = beerepro.fit("water-momentum", {"pressure": trace, "trajectory": traj},
                       {"exit_time": "1.1 ms", "exit_speed": 3}, write=False)
    prof = out.tables["profile_sensitivity"].set_index("profile")
    assert bool(prof.loc["trajectory", "used"])
    assert "reference" not in set(out.tables["impulse_budget"]["case"])
    # u = 3000 t for t < 1 ms, then 3 m/s: drag ∝ ∫u² = 9 (1e-3/3 + 0.1e-3)
    expect = -0.5 * 998 * 1.0 * 94e-6 * 9 * (1e-3 / 3 + 0.1e-3)
    assert prof.loc["trajectory", "drag_mn_s"] * 1e-3 == pytest.approx(expect, rel=0.02)


def test_a_track_shorter_than_the_window_is_said_and_warned(tmp_path):
    import pandas as pd

    src = EXPERIMENTS / "data" / "takeoff_fig_s6_synthetic.csv"
    df = pd.read_csv(src, comment="#")
    first = df["trial"].iloc[0]
    t0 = df.loc[df["trial"] == first, "t_s"].min()
    df = df[~((df["trial"] == first) & (df["t_s"] > t0 + 0.003))]
    f = tmp_path / "short.csv"
    df.to_csv(f, index=False)
    out = beerepro.fit("takeoff-speed", {"data": f}, write=False)
    warned = [n for n in out.result.notes if n.startswith("WARNING")]
    assert len(warned) == 1 and f"1 of {df['trial'].nunique()} trials" in warned[0] and first in warned[0]
    shipped = beerepro.fit("takeoff-speed", {"data": src}, write=False)
    assert not [n for n in shipped.result.notes if n.startswith("WARNING")]
