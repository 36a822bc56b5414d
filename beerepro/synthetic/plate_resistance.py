"""Synthetic I–V sweeps of 25 interdigitated electrolysis plates (Fig. S1 F–G).

What is known (Text S1): 25 plates of varied finger width w and gap g, each
swept 0–10 V; R = 59 Ω at w = g = 0.1 mm and 98 Ω at w = g = 0.2 mm;
resistance grows with w and with g.  What is invented here (and says so):

* the grid: w, g each in {0.10, 0.15, 0.20, 0.25, 0.30} mm;
* the true resistance: r0 + C (w + g) through the two stated points exactly
  (C = 390 Ω / 2 mm = 195 Ω/mm, r0 = 20 Ω), times a log-normal plate-to-plate
  scatter of 4 % on every plate except the two anchor plates;
* the cell: no current below a decomposition onset V_on ~ N(1.8 V, 0.1 V)
  (1.23 V reversible potential plus overpotential), a leak of 10 µS, ohmic above;
* the meter: 0.5 V steps, Gaussian current noise of 0.2 mA + 1 %.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from beerepro.engine.spec.data import write_csv_with_header
from ..physics.electrolysis import affine_through, iv_curve, resistance_affine
from . import generator

LEVELS_MM = (0.10, 0.15, 0.20, 0.25, 0.30)
ANCHORS = {(0.10, 0.10): 59.0, (0.20, 0.20): 98.0}
SEED = 20171206


def true_resistance(width_mm: float, gap_mm: float) -> float:
    """r0 + C (w + g) through the two anchors (C in ohm per mm)."""
    (w1, g1), r1 = (0.10, 0.10), 59.0
    (w2, g2), r2 = (0.20, 0.20), 98.0
    r0, c = affine_through(w1 + g1, r1, w2 + g2, r2)
    return float(resistance_affine(width_mm, gap_mm, r0, c))


def make(seed: int = SEED) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(sweeps, truth): the I–V rows and the per-plate true values."""
    rng = np.random.default_rng(seed)
    volts = np.round(np.arange(0.0, 10.0001, 0.5), 3)
    rows, truth = [], []
    plate = 0
    for w in LEVELS_MM:
        for g in LEVELS_MM:
            plate += 1
            r = true_resistance(w, g)
            if (w, g) not in ANCHORS:
                r *= float(np.exp(rng.normal(0.0, 0.04)))
            v_on = float(rng.normal(1.8, 0.1))
            i_true = iv_curve(volts, r, v_on, leakage_conductance=1e-5)
            noise = rng.normal(0.0, 1.0, volts.size) * (2e-4 + 0.01 * i_true)
            i_meas = i_true + noise
            for v, i in zip(volts, i_meas):
                rows.append((plate, w, g, v, i))
            truth.append((plate, w, g, r, v_on))
    sweeps = pd.DataFrame(rows, columns=["plate", "width_mm", "gap_mm", "voltage_v", "current_a"])
    truth_df = pd.DataFrame(truth, columns=["plate", "width_mm", "gap_mm", "true_resistance_ohm", "true_onset_v"])
    return sweeps, truth_df


@generator("plate-resistance", "data/plate_resistance_synthetic.csv", SEED)
def write(path: Path, seed: int = SEED) -> None:
    sweeps, _ = make(seed)
    header = [
        "SYNTHETIC DATA - not measurements. The paper's I-V sweeps are not published.",
        f"Generator: beerepro.synthetic.plate_resistance (beerepro generate plate-resistance --seed {seed})",
        f"Seed: {seed}",
        "Anchored to Text S1: R = 59 ohm at w = g = 0.1 mm and R = 98 ohm at w = g = 0.2 mm (exact for those plates);",
        "other plates: r0 + C(w+g) through the anchors with 4% log-normal scatter; onset ~N(1.8 V, 0.1 V);",
        "leak 10 uS; current noise 0.2 mA + 1%. Columns: plate, width_mm, gap_mm, voltage_v, current_a.",
    ]
    write_csv_with_header(sweeps, path, header)
