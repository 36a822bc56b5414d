"""`beerepro fit pose`, `fit scale`, `run pose`, `run scale` through click's runner."""
import pandas as pd
import pytest
from click.testing import CliRunner

from beerepro.cli import main

from ..conftest import EXPERIMENTS

DATA = EXPERIMENTS / "data"
LABELS = DATA / "pose_labels_synthetic.csv"
GEOMETRY = DATA / "pose_geometry.csv"


@pytest.fixture
def cli():
    return CliRunner()


@pytest.mark.slow
def test_fit_pose_with_view_loss_and_scale(cli, tmp_path):
    r = cli.invoke(main, ["fit", "pose", "--labels", str(LABELS), "--geometry", str(GEOMETRY), "--scale", "0.125 mm",
                          "--view", "paper", "--loss", "paper", "--results", str(tmp_path)])
    assert r.exit_code == 0, r.output
    t = pd.read_csv(tmp_path / "user" / "pose" / "tables" / "pose.csv")  # a fit writes under user/
    for c in ("frame", "roll_deg", "pitch_deg", "yaw_deg", "rms_residual_m", "roll_stderr_deg", "pitch_stderr_deg",
              "yaw_stderr_deg", "status"):
        assert c in t.columns
    assert set(t["status"]) <= {"ok", "ambiguous", "degenerate"}
    a = pd.read_csv(tmp_path / "user" / "pose" / "tables" / "pitch_amplitude.csv")
    assert len(a) == 2 and (a["amplitude_deg"] > 0).all()
    # a different scale changes the residuals in metres but not the angles
    r = cli.invoke(main, ["fit", "pose", "--labels", str(LABELS), "--geometry", str(GEOMETRY), "--scale", "0.05 mm",
                          "--view", "side", "--results", str(tmp_path / "b")])
    assert r.exit_code == 0, r.output


@pytest.mark.parametrize("extra,frag", [
    (["--scale", "0 mm"], "must be > 0"),
    (["--scale", "0.05 mm", "--view", "top"], "must be one of paper, side"),
    (["--scale", "0.05 mm", "--loss", "l1"], "must be one of squares, paper"),
    (["--scale", "3 s"], "scale"),
])
def test_fit_pose_bad_options_exit_2_and_write_nothing(cli, tmp_path, extra, frag):
    out = tmp_path / "res"
    r = cli.invoke(main, ["fit", "pose", "--labels", str(LABELS), "--geometry", str(GEOMETRY), *extra,
                          "--results", str(out)])
    assert r.exit_code == 2, r.output
    assert frag in r.output and len(r.output.strip().splitlines()) == 1
    assert not out.exists() or not any(out.rglob("*"))


def test_fit_pose_bad_file_exit_2(cli, tmp_path):
    bad = tmp_path / "labels.csv"
    bad.write_text("frame,point,u_px,v_px\n0,centroid,1,2\n0,wing_tip,3,4\n", encoding="utf-8")
    out = tmp_path / "res"
    r = cli.invoke(main, ["fit", "pose", "--labels", str(bad), "--geometry", str(GEOMETRY), "--scale", "0.05 mm",
                          "--results", str(out)])
    assert r.exit_code == 2 and "labels.csv:3: point: unknown point 'wing_tip'" in r.output
    assert not out.exists() or not any(out.rglob("*"))


@pytest.mark.slow
@pytest.mark.figures
def test_fit_scale_and_runs(cli, tmp_path):
    r = cli.invoke(main, ["fit", "scale", "--labels", str(DATA / "scale_aquarium_synthetic.csv"),
                          "--known-length", "30 cm", "--results", str(tmp_path)])
    assert r.exit_code == 0, r.output
    t = pd.read_csv(tmp_path / "user" / "scale" / "tables" / "scale.csv")
    assert len(t) == 5 and t["scale_mm_per_px"].between(0.124, 0.126).all()
    r = cli.invoke(main, ["fit", "scale", "--labels", str(DATA / "scale_aquarium_synthetic.csv"),
                          "--known-length", "0 cm", "--results", str(tmp_path / "z")])
    assert r.exit_code == 2 and "must be > 0" in r.output
    for exp in ("pose", "scale"):
        r = cli.invoke(main, ["run", exp, "--results", str(tmp_path / "runs")])
        assert r.exit_code == 0, r.output
        assert (tmp_path / "runs" / exp / "claims.csv").is_file()
    assert (tmp_path / "runs" / "pose" / "figures" / "fig_s11f_model_projection.png").is_file()
