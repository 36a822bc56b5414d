"""Synthetic tracked take-off trajectories for Fig. S6 D/E (16 trials in four groups).

The paper gives only summary numbers (Text S4); the tracked points are not published.
What the generator is anchored to (all of them targets, so their claims are not checkable):

* groups: chamber sealed ×5, chamber with openings ×5, robot with openings ×5, robot sealed ×1;
* the example trials: vertical speed 2.0 m/s (sealed chamber, Fig. S6A) and 1.4 m/s
  (chamber with openings, Fig. S6B) — the first trial of each chamber group;
* the chambers' horizontal speed is six times smaller than their vertical speed (pooled means);
* the chamber's mean vertical speed is 57 % lower with openings;
* the robot's mean horizontal and vertical speeds are 83 % and 37 % lower with openings.

Invented (and said so in the header): the sealed-chamber mean vertical speed (2.6 m/s),
the robot-sealed speeds (0.55, 2.8 m/s), the trial-to-trial scatter (15 % vertical, 35 %
horizontal, then shifted so each group mean is exactly its target), the in-water phase
(speed rising as 1 − e^(−t/0.25 ms) along a fixed direction until the tracked point has
risen 3 mm, the chamber's submerged depth, where the target speed is reached), then free
flight with gravity and quadratic air drag (ρ 1.2 kg/m³, C_D 1, 94 mm², 170 mg), filmed at
9500 frames/s for 14 ms at 50 µm per pixel with 0.5 px tracking noise, rounded to whole pixels.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from scipy import integrate, optimize

from beerepro.engine.spec.data import write_csv_with_header
from . import generator

SEED = 9500
FPS = 9500.0
DURATION = 14e-3
PIXEL = 50e-6
PIXEL_NOISE = 0.5
EXIT_DEPTH = 3e-3
TAU = 0.25e-3
G = 9.8
DRAG_PER_MASS = 0.5 * 1.2 * 1.0 * 94e-6 / 170e-6  # 1/m

VZ_CHAMBER_SEALED = 2.6
VZ_CHAMBER_OPENINGS = VZ_CHAMBER_SEALED * (1 - 0.57)
VX_CHAMBER_SEALED = 0.42
VX_CHAMBER_OPENINGS = 2 * (VZ_CHAMBER_SEALED + VZ_CHAMBER_OPENINGS) / 2 / 6 - VX_CHAMBER_SEALED
VX_ROBOT_SEALED, VZ_ROBOT_SEALED = 0.55, 2.8
GROUPS = [  # name, prefix, n, mean |vx|, mean vz, first-trial vz (example) or None
    ("chamber-sealed", "CS", 5, VX_CHAMBER_SEALED, VZ_CHAMBER_SEALED, 2.0),
    ("chamber-openings", "CO", 5, VX_CHAMBER_OPENINGS, VZ_CHAMBER_OPENINGS, 1.4),
    ("robot-openings", "RO", 5, VX_ROBOT_SEALED * (1 - 0.83), VZ_ROBOT_SEALED * (1 - 0.37), None),
    ("robot-sealed", "RS", 1, VX_ROBOT_SEALED, VZ_ROBOT_SEALED, None),
]


def _scatter(rng, n, mean, rel, first=None):
    """n positive values with exactly the given mean (first value fixed if given)."""
    if n == 1:
        return np.array([mean])
    v = mean * (1 + rel * rng.standard_normal(n))
    if first is not None:
        v[0] = first
        rest = v[1:]
        v[1:] = rest + (n * mean - first - rest.sum()) / (n - 1)
    else:
        v = v + (mean - v.mean())
    if np.any(v <= 0):
        raise RuntimeError("scatter produced a non-positive speed; choose another seed")
    return v


def trajectory(vx: float, vz: float, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Noise-free (x, z) at times ``t`` and the exit time, for exit velocity (vx, vz)."""
    speed = np.hypot(vx, vz)
    ez = vz / speed

    def exit_state(V):
        # displacement along the direction: V (t - tau (1 - e^{-t/tau})); exit when z-rise = EXIT_DEPTH
        te = optimize.brentq(lambda s: ez * V * (s - TAU * (1 - np.exp(-s / TAU))) - EXIT_DEPTH, 1e-9, 1.0)
        return te, V * (1 - np.exp(-te / TAU))

    V = optimize.brentq(lambda V: exit_state(V)[1] - speed, speed, 2 * speed)
    te, _ = exit_state(V)

    def rhs(_, y):
        u, w = y[2], y[3]
        s = np.hypot(u, w)
        return [u, w, -DRAG_PER_MASS * s * u, -G - DRAG_PER_MASS * s * w]

    de = V * (te - TAU * (1 - np.exp(-te / TAU)))
    y0 = [de * vx / speed, de * ez, vx, vz]
    sol = integrate.solve_ivp(rhs, (te, t[-1] + 1e-6), y0, rtol=1e-10, atol=1e-12, dense_output=True)
    x = np.empty_like(t)
    z = np.empty_like(t)
    inw = t < te
    d = V * (t[inw] - TAU * (1 - np.exp(-t[inw] / TAU)))
    x[inw], z[inw] = d * vx / speed, d * ez
    yy = sol.sol(t[~inw])
    x[~inw], z[~inw] = yy[0], yy[1]
    return x, z, te


def make(seed: int = SEED) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(points, truth): the tracked points and each trial's true exit velocity."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(DURATION * FPS) + 1) / FPS
    rows, truth = [], []
    for name, prefix, n, vx_mean, vz_mean, first in GROUPS:
        vzs = _scatter(rng, n, vz_mean, 0.15, first)
        vxs = _scatter(rng, n, vx_mean, 0.35)
        signs = rng.choice([-1.0, 1.0], size=n)
        for k in range(n):
            vx, vz = signs[k] * vxs[k], vzs[k]
            x, z, te = trajectory(vx, vz, t)
            x0, z0 = rng.uniform(0.02, 0.04), rng.uniform(0.01, 0.02)
            xn = np.round((x0 + x) / PIXEL + PIXEL_NOISE * rng.standard_normal(t.size)) * PIXEL
            zn = np.round((z0 + z) / PIXEL + PIXEL_NOISE * rng.standard_normal(t.size)) * PIXEL
            trial = f"{prefix}{k + 1}"
            for ti, xi, zi in zip(t, xn, zn):
                rows.append((trial, name, round(float(ti), 9), round(float(xi), 7), round(float(zi), 7)))
            truth.append((trial, name, vx, vz, te))
    pts = pd.DataFrame(rows, columns=["trial", "group", "t_s", "x_m", "z_m"])
    return pts, pd.DataFrame(truth, columns=["trial", "group", "vx_mps", "vz_mps", "exit_time_s"])


@generator("takeoff-speed", "data/takeoff_fig_s6_synthetic.csv", SEED)
def write(path: Path, seed: int = SEED) -> None:
    pts, truth = make(seed)
    header = [
        "SYNTHETIC DATA - not measurements. The paper's tracked take-off trials (Fig. S6 D/E) are not published.",
        f"Generator: beerepro.synthetic.takeoff (beerepro generate takeoff-speed --seed {seed}); seed {seed}.",
        "Anchored to Text S4 (targets): example vertical speeds 2.0 and 1.4 m/s (first trial of each chamber group);",
        "chamber horizontal speed 1/6 of vertical (pooled means); chamber mean vertical speed 57 % lower with openings;",
        "robot mean horizontal and vertical speeds 83 % and 37 % lower with openings (robot-sealed: 1 trial).",
        "Invented: sealed-chamber mean vz 2.6 m/s, robot-sealed (0.55, 2.8) m/s, 15 %/35 % scatter; exit after 3 mm rise;",
        "then gravity 9.8 m/s^2 + quadratic air drag (rho 1.2, C_D 1, 94 mm^2, 170 mg); 9500 frames/s; 50 um/px;",
        "0.5 px noise, whole pixels. t = 0 at ignition; x parallel to the water surface, z up. "
        "Columns: trial, group, t_s, x_m, z_m.",
    ]
    write_csv_with_header(pts, path, header)
