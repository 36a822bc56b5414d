"""A geometric model of the robot and synthetic labelled swimming frames (Text S6, Fig. S11 E/F, Fig. S2 B).

The paper's video frames and its robot CAD model are not published.  What is
stated: four balance beams 20 mm long (Table S2, L), a gas chamber whose top
plate is 94 mm² (Table S2, A_t) and 5.75 mm tall (Text S2), swimming at
9 Hz with a pitch amplitude below 5° (Fig. S2 B), an aquarium 30 × 15 × 15 cm
used for the length scale (Text S6).  What is invented here, and says so:

* the chamber is a square of side √94 mm = 9.70 mm, its top 4 mm below the
  centre of mass, its bottom 9.75 mm below;
* the beams leave the middles of the chamber's bottom edges along ±x and ±y;
* the airframe's top is 13 mm above the centre of mass (a RoboBee airframe
  is about 13-15 mm tall);
* the camera: 60 frames/s, 0.125 mm per pixel (8 px/mm; the 30 cm tank is
  2400 px wide), orthographic, view as given (default the paper's);
* the motion: pitch 1° + 3° sin(2π·9 Hz·t + 0.4), roll -0.5° + 1° sin(2π·9 Hz·t + 1.9),
  yaw 30° + 4°/s·t, for 3 s; the centroid drifts across the image;
* the labelling: Gaussian noise of 1.5 px on every coordinate, centroid included.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from beerepro.engine.spec.data import write_csv_with_header
from ..physics import tracking
from . import generator

SEED = 20170906
SCALE_SEED = 20170907
HALF_SIDE_MM = 0.5 * np.sqrt(94.0)  # Table S2: A_t = 94 mm^2, taken as a square
CHAMBER_TOP_MM = -4.0  # assumed
CHAMBER_BOTTOM_MM = CHAMBER_TOP_MM - 5.75  # Text S2: 5.75 mm tall
BEAM_MM = 20.0  # Table S2: L = 20 mm
BODY_TOP_MM = 13.0  # assumed

FRAME_RATE = 60.0
SCALE_M_PER_PX = 0.125e-3
PIXEL_NOISE = 1.5
FLAP_HZ = 9.0
PITCH_MEAN_DEG, PITCH_AMP_DEG, PITCH_PHASE = 1.0, 3.0, 0.4
ROLL_MEAN_DEG, ROLL_AMP_DEG, ROLL_PHASE = -0.5, 1.0, 1.9
YAW0_DEG, YAW_RATE_DEG = 30.0, 4.0
DURATION_S = 3.0
LABELLED = ("body_top", "chamber_top_1", "chamber_top_2", "chamber_bottom_1", "chamber_bottom_2",
            "chamber_bottom_3", "chamber_bottom_4", "beam_end_xp", "beam_end_xn", "beam_end_yp", "beam_end_yn")


def robot_geometry() -> pd.DataFrame:
    """Named body points [m] relative to the centre of mass, with the segments to draw (``connect_to``)."""
    h = HALF_SIDE_MM
    rows = [("body_top", 0.0, 0.0, BODY_TOP_MM, "chamber_top_centre"),
            ("chamber_top_centre", 0.0, 0.0, CHAMBER_TOP_MM, "")]
    corners = [(h, h), (-h, h), (-h, -h), (h, -h)]
    for level, z in (("top", CHAMBER_TOP_MM), ("bottom", CHAMBER_BOTTOM_MM)):
        for k, (x, y) in enumerate(corners, 1):
            nxt = f"chamber_{level}_{k % 4 + 1}"
            links = nxt if level == "top" else f"{nxt};chamber_top_{k}"
            rows.append((f"chamber_{level}_{k}", x, y, z, links))
    for tag, (ux, uy) in (("xp", (1, 0)), ("xn", (-1, 0)), ("yp", (0, 1)), ("yn", (0, -1))):
        rows.append((f"beam_root_{tag}", ux * h, uy * h, CHAMBER_BOTTOM_MM, ""))
        rows.append((f"beam_end_{tag}", ux * (h + BEAM_MM), uy * (h + BEAM_MM), CHAMBER_BOTTOM_MM, f"beam_root_{tag}"))
    df = pd.DataFrame(rows, columns=["point", "x_mm", "y_mm", "z_mm", "connect_to"])
    out = pd.DataFrame({"point": df["point"], "x_m": df["x_mm"] * 1e-3, "y_m": df["y_mm"] * 1e-3,
                        "z_m": df["z_mm"] * 1e-3, "connect_to": df["connect_to"]})
    return out


def true_motion(t: np.ndarray) -> np.ndarray:
    """(roll, pitch, yaw) [rad] of the synthetic swimming sequence at times t [s]."""
    w = 2 * np.pi * FLAP_HZ
    roll = np.radians(ROLL_MEAN_DEG + ROLL_AMP_DEG * np.sin(w * t + ROLL_PHASE))
    pitch = np.radians(PITCH_MEAN_DEG + PITCH_AMP_DEG * np.sin(w * t + PITCH_PHASE))
    yaw = np.radians(YAW0_DEG + YAW_RATE_DEG * t)
    return np.column_stack([roll, pitch, yaw])


def make_labels(seed: int = SEED, view: str = "paper", n_frames: int | None = None) -> tuple[pd.DataFrame, np.ndarray]:
    """(labels, true angles): long-format labels ``frame, point, u_px, v_px`` with noise."""
    rng = np.random.default_rng(seed)
    n = int(round(DURATION_S * FRAME_RATE)) if n_frames is None else int(n_frames)
    frames = np.arange(n)
    t = frames / FRAME_RATE
    ang = true_motion(t)
    geo = robot_geometry().set_index("point")
    S = geo.loc[list(LABELLED), ["x_m", "y_m", "z_m"]].to_numpy()
    img = tracking.project(ang, S, view) / SCALE_M_PER_PX  # pixels relative to the centroid
    cu = 1280.0 + 60.0 * np.sin(2 * np.pi * 0.3 * t)
    cv = 720.0 - 40.0 * t
    u = img[..., 0] + cu[:, None]
    v = img[..., 1] + cv[:, None]
    noise = rng.normal(0.0, PIXEL_NOISE, (n, len(LABELLED) + 1, 2))
    rows = []
    for f in range(n):
        rows.append((int(frames[f]), "centroid", cu[f] + noise[f, 0, 0], cv[f] + noise[f, 0, 1]))
        for k, name in enumerate(LABELLED):
            rows.append((int(frames[f]), name, u[f, k] + noise[f, k + 1, 0], v[f, k] + noise[f, k + 1, 1]))
    df = pd.DataFrame(rows, columns=["frame", "point", "u_px", "v_px"])
    df["u_px"] = df["u_px"].round(2)
    df["v_px"] = df["v_px"].round(2)
    return df, ang


@generator("pose", "data/pose_labels_synthetic.csv", SEED)
def write_labels(path: Path, seed: int = SEED) -> None:
    df, _ = make_labels(seed)
    header = [
        "SYNTHETIC DATA - not measurements. The paper's swimming frames and labels are not published.",
        f"Generator: beerepro.synthetic.pose (beerepro generate pose --seed {seed}); Seed: {seed}",
        "Anchored to Fig. S2 B (9 Hz flapping, pitch amplitude < 5 deg) and the model in pose_geometry.csv.",
        f"Truth: pitch {PITCH_MEAN_DEG:g} + {PITCH_AMP_DEG:g} sin(2 pi {FLAP_HZ:g} Hz t + {PITCH_PHASE:g}) deg, "
        f"roll {ROLL_MEAN_DEG:g} + {ROLL_AMP_DEG:g} sin(2 pi {FLAP_HZ:g} Hz t + {ROLL_PHASE:g}) deg, "
        f"yaw {YAW0_DEG:g} + {YAW_RATE_DEG:g} deg/s t; t = frame / {FRAME_RATE:g} fps.",
        f"Camera: orthographic, view 'paper' (u = row 1, v = row 2 of R), {SCALE_M_PER_PX * 1e3:g} mm/px; "
        f"label noise {PIXEL_NOISE:g} px per coordinate (centroid too).",
        "Columns: frame, point, u_px, v_px (point 'centroid' = x_c of eq. 51).",
    ]
    write_csv_with_header(df, path, header)


@generator("pose-geometry", "data/pose_geometry.csv", 0)
def write_geometry(path: Path, seed: int = 0) -> None:
    header = [
        "SYNTHETIC robot model: ASSUMED dimensions, not a measured CAD model "
        "(beerepro generate pose-geometry; nothing random).",
        "Displacements s_i of eq. 49 in the body frame from the centre of mass (the labelled 'centroid').",
        "From the paper: beams 20 mm (Table S2 L); chamber top 94 mm^2 (Table S2 A_t, taken square: 9.70 mm);",
        "chamber height 5.75 mm (Text S2). Assumed: chamber top 4 mm below the COM, body top 13 mm above,",
        "beams from the middles of the chamber's bottom edges. x, y horizontal (roll, pitch axes), z up.",
        "connect_to: ';'-separated points to join by a line in figures (drawing only).",
    ]
    write_csv_with_header(robot_geometry(), path, header)


def make_scale_labels(seed: int = SCALE_SEED) -> pd.DataFrame:
    """Aquarium corners (30 x 15 cm front face) labelled in 5 frames, same camera and noise."""
    rng = np.random.default_rng(seed)
    w_px, h_px = 0.30 / SCALE_M_PER_PX, 0.15 / SCALE_M_PER_PX
    u0, v0 = 80.0, 120.0
    pts = {"tank_top_left": (u0, v0), "tank_top_right": (u0 + w_px, v0),
           "tank_bottom_left": (u0, v0 + h_px), "tank_bottom_right": (u0 + w_px, v0 + h_px)}
    rows = []
    for f in range(5):
        for name, (u, v) in pts.items():
            du, dv = rng.normal(0.0, PIXEL_NOISE, 2)
            rows.append((f, name, round(u + du, 2), round(v + dv, 2)))
    return pd.DataFrame(rows, columns=["frame", "point", "u_px", "v_px"])


@generator("scale", "data/scale_aquarium_synthetic.csv", SCALE_SEED)
def write_scale(path: Path, seed: int = SCALE_SEED) -> None:
    header = [
        "SYNTHETIC DATA - not measurements: the aquarium's front-face corners labelled in 5 frames.",
        f"Generator: beerepro.synthetic.pose (beerepro generate scale --seed {seed}); Seed: {seed}",
        "Anchored to Text S6: the 30 x 15 x 15 cm aquarium sets the length scale. Truth: "
        f"{SCALE_M_PER_PX * 1e3:g} mm/px; label noise {PIXEL_NOISE:g} px per coordinate.",
        "Columns: frame, point, u_px, v_px.",
    ]
    write_csv_with_header(make_scale_labels(seed), path, header)
