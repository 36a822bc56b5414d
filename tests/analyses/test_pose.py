"""The pose and scale analyses: shipped synthetic round trip, per-frame status, bad files."""
import numpy as np
import pandas as pd
import pytest

import beerepro
from beerepro.errors import SpecError
from beerepro.physics import tracking
from beerepro.synthetic import pose as sp

from ..conftest import EXPERIMENTS

POSE_COLUMNS = ["frame", "roll_deg", "pitch_deg", "yaw_deg", "rms_residual_m", "roll_stderr_deg",
                "pitch_stderr_deg", "yaw_stderr_deg", "status"]


def test_shipped_pose_recovers_generator_pitch(shipped_run):
    out = shipped_run("pose")
    t = out.tables["pose"]
    assert list(t.columns[:1]) == ["frame"] and set(POSE_COLUMNS) <= set(t.columns)
    assert len(t) == 180 and (t["status"] == "ok").all()
    # per frame: within a few predicted errors of the generator's motion
    truth = np.degrees(sp.true_motion(t["frame"].to_numpy() / sp.FRAME_RATE))
    z = (t["pitch_deg"] - truth[:, 1]) / t["pitch_stderr_deg"]
    assert np.abs(z).max() < 5 and 0.7 < z.std() < 1.4
    amp = out.tables["pitch_amplitude"].set_index("method")
    per = amp.loc["periodic fit (half peak-to-peak)"]
    assert abs(per["amplitude_deg"] - sp.PITCH_AMP_DEG) < 3 * per["stderr_deg"]
    ext = amp.loc["extreme frames (Text S6)"]
    # the extreme-frame method takes the two most noise-inflated frames: biased upwards
    assert ext["amplitude_deg"] > per["amplitude_deg"]
    assert out.values["pitch_amplitude"] == pytest.approx(np.radians(per["amplitude_deg"]))
    c = out.claims.set_index("claim_id")
    assert c.loc["s6-synthetic-pitch-amplitude", "verdict"] == "not-checkable"
    assert c.loc["fig-s2b-pitch-below-5deg", "verdict"] == "not-checkable"


def test_shipped_scale_round_trip(shipped_run):
    out = shipped_run("scale")
    assert out.values["scale"] == pytest.approx(sp.SCALE_M_PER_PX, rel=2e-3)
    assert 0 < out.values["scale_stderr"] < 1e-3 * sp.SCALE_M_PER_PX


def _files(tmp_path, labels: pd.DataFrame, geometry: pd.DataFrame | None = None):
    lp, gp = tmp_path / "labels.csv", tmp_path / "geometry.csv"
    labels.to_csv(lp, index=False)
    (sp.robot_geometry() if geometry is None else geometry).to_csv(gp, index=False)
    return {"labels": lp, "geometry": gp}


def _labels(n=6, view="paper"):
    df, ang = sp.make_labels(seed=1, view=view, n_frames=n)
    return df, ang


def test_side_view_and_paper_loss_on_user_files(tmp_path):
    df, ang = _labels(8, view="side")
    out = beerepro.fit("pose", _files(tmp_path, df), {"scale": "0.125 mm", "view": "side", "loss": "paper"},
                       write=False)
    t = out.tables["pose"]
    assert (t["status"] == "ok").all()
    assert np.abs(t["pitch_deg"] - np.degrees(ang[:, 1])).max() < 5 * t["pitch_stderr_deg"].max()


def test_coplanar_labels_are_flagged_ambiguous(tmp_path):
    # only the four beam ends and a fictitious centroid in their plane: the Necker pair fits equally well
    geo = sp.robot_geometry()
    beams = geo[geo["point"].str.startswith("beam_end")].copy()
    beams["z_m"] = 0.0
    rng = np.random.default_rng(4)
    ang = np.radians([[5.0, 20.0, 30.0], [-10.0, 15.0, 80.0]])
    img = tracking.project(ang, beams[["x_m", "y_m", "z_m"]].to_numpy()) / 1e-4
    rows = []
    for f in range(2):
        rows.append((f, "centroid", 500.0, 400.0))
        for k, name in enumerate(beams["point"]):
            u, v = img[f, k] + rng.normal(0, 0.3, 2)
            rows.append((f, name, 500.0 + u, 400.0 + v))
    df = pd.DataFrame(rows, columns=["frame", "point", "u_px", "v_px"])
    out = beerepro.fit("pose", _files(tmp_path, df, beams), {"scale": "0.1 mm", "centroid": "labelled"},
                       write=False)
    t = out.tables["pose"]
    assert (t["status"] == "ambiguous").all()
    assert t[["alt_roll_deg", "alt_pitch_deg", "alt_yaw_deg"]].notna().all().all()
    assert np.allclose(t["alt_rms_residual_m"], t["rms_residual_m"], rtol=0.05)


def _bad(tmp_path, labels=None, geometry=None, params=None):
    df, _ = _labels(4)
    files = _files(tmp_path, df if labels is None else labels(df), geometry)
    with pytest.raises(SpecError) as exc:
        beerepro.fit("pose", files, {"scale": "0.125 mm", **(params or {})}, write=False)
    return str(exc.value)


def test_bad_label_files(tmp_path):
    msg = _bad(tmp_path, labels=lambda d: d.replace({"point": {"beam_end_xp": "wing_tip"}}))
    assert "unknown point 'wing_tip'" in msg and "labels.csv:" in msg
    msg = _bad(tmp_path, labels=lambda d: d[d["point"] != "centroid"])
    assert "no point named 'centroid'" in msg
    msg = _bad(tmp_path, labels=lambda d: d[~((d["frame"] == 2) & ~d["point"].isin(["centroid", "body_top",
                                                                                      "beam_end_xp"]))])
    assert "frame 2 has 2 labelled reference point(s)" in msg and "at least 3" in msg
    msg = _bad(tmp_path, labels=lambda d: pd.concat([d, d.iloc[[3]]]))
    assert "labelled twice" in msg
    msg = _bad(tmp_path, labels=lambda d: d.assign(u_px=d["u_px"].where(d.index != 5, np.nan)))
    assert "missing value" in msg and "u_px" in msg
    msg = _bad(tmp_path, labels=lambda d: d.assign(frame=d["frame"] + 0.5))
    assert "whole number" in msg


def test_bad_geometry_files(tmp_path):
    geo = sp.robot_geometry()
    msg = _bad(tmp_path, geometry=pd.concat([geo, geo.iloc[[2]]]))
    assert "listed twice" in msg
    g2 = pd.concat([geo, pd.DataFrame([{"point": "centroid", "x_m": 0.001, "y_m": 0, "z_m": 0}])])
    assert "origin" in _bad(tmp_path, geometry=g2)
    assert "at least 3" in _bad(tmp_path, geometry=geo.iloc[:2])


def test_collinear_geometry_frames_are_degenerate(tmp_path):
    geo = pd.DataFrame({"point": ["a", "b", "c"], "x_m": [0.01, -0.01, 0.02], "y_m": 0.0, "z_m": 0.0})
    rows = []
    for f in range(3):
        rows += [(f, "centroid", 100.0, 100.0), (f, "a", 200.0, 100.0 + f), (f, "b", 0.0, 100.0 - f),
                 (f, "c", 300.0, 100.0 + 2 * f)]
    df = pd.DataFrame(rows, columns=["frame", "point", "u_px", "v_px"])
    # every frame degenerate: no pose at all is a failure with its reason, not a success with n_ok = 0
    with pytest.raises(SpecError, match="no frame can be solved: all 3 are degenerate.*lie on one line"):
        beerepro.fit("pose", _files(tmp_path, df, geo), {"scale": "0.1 mm"}, write=False)


def test_scale_bad_points(tmp_path):
    p = EXPERIMENTS / "data" / "scale_aquarium_synthetic.csv"
    with pytest.raises(SpecError, match="no point named 'nope'"):
        beerepro.fit("scale", {"labels": p}, {"point_a": "nope"}, write=False)
    with pytest.raises(SpecError, match="two different points"):
        beerepro.fit("scale", {"labels": p}, {"point_b": "tank_top_left"}, write=False)
    out = beerepro.fit("scale", {"labels": p}, {"known_length": "15 cm", "point_b": "tank_bottom_left"},
                       write=False)
    assert out.values["scale"] == pytest.approx(sp.SCALE_M_PER_PX, rel=3e-3)


@pytest.mark.slow
@pytest.mark.figures
def test_frame_image_is_drawn_under_the_fit(tmp_path):
    from matplotlib import image

    df, _ = _labels(5)
    files = _files(tmp_path, df)
    (tmp_path / "frames").mkdir()
    for f in range(5):
        image.imsave(tmp_path / "frames" / f"f{f:03d}.png", np.full((60, 80), 0.5), cmap="gray", vmin=0, vmax=1)
    params = {"scale": "0.125 mm", "frame_image": "frames/f{frame:03d}.png"}
    out = beerepro.fit("pose", files, params, results=tmp_path / "res")
    assert (out.outdir / "figures" / "fig_s11f_model_projection.png").is_file()
    with pytest.raises(SpecError, match="frame image not found"):
        beerepro.fit("pose", files, {**params, "frame_image": "frames/g{frame}.png"}, write=False)


@pytest.mark.slow
@pytest.mark.figures
def test_figures_redraw_from_stored_results(tmp_path):
    from beerepro import api

    for exp, names in (("pose", ("fig_s11f_model_projection", "pose_time_series")), ("scale", ("scale_per_frame",))):
        out = beerepro.run(exp, results=tmp_path)
        figdir = out.outdir / "figures"
        for n in names:
            (figdir / f"{n}.png").unlink()
        written = api.figures(exp, results=tmp_path)
        assert {p.name for p in written} >= {f"{n}.png" for n in names}
        assert all((figdir / f"{n}.png").is_file() for n in names)
    # what the projection figure draws is in the tables: the two extreme frames, every reference point
    proj = pd.read_csv(tmp_path / "pose" / "tables" / "projection.csv")
    amp = pd.read_csv(tmp_path / "pose" / "tables" / "pitch_amplitude.csv").iloc[0]
    assert list(dict.fromkeys(proj["frame"])) == [amp["frame_a"], amp["frame_b"]]
    assert len(proj) == 2 * proj["point"].nunique() and proj["u_px"].notna().sum() == 2 * len(sp.LABELLED)
    assert proj["model_u_px"].notna().all()  # unlabelled points of the model are drawn too
    assert np.sqrt(np.nanmean((proj["model_u_px"] - proj["u_px"]) ** 2)) < 3 * sp.PIXEL_NOISE
    seg = pd.read_csv(tmp_path / "pose" / "tables" / "segments.csv")
    assert set(seg["point_a"]) <= set(proj["point"]) and len(seg) > 0


def test_scale_errors_name_the_parameter_not_a_flag(tmp_path):
    p = EXPERIMENTS / "data" / "scale_aquarium_synthetic.csv"
    with pytest.raises(SpecError) as exc:
        beerepro.fit("scale", {"labels": p}, {"point_b": "nope"}, write=False)
    assert exc.value.param == "point_b" and "point_b" in str(exc.value) and "--" not in str(exc.value)
