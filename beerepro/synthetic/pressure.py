"""Calibrated synthetic pressure traces under the chamber (Fig. S7 A/B), sealed and with openings.

The paper's Kistler 601B1 traces are not published.  What Text S4 states, and what
these traces are calibrated to (so every such claim is a calibration target):

* the peak pressure is 3.4 times lower with micro-openings;
* the initial positive pulse is 39 % wider with micro-openings;
* eq. 2 with Table S2 and the default (impulse-following) velocity profile gives
  p_w = 7 mN·s (sealed; t_exit = 2.3 ms, v_exit = 1 m/s) and 2 mN·s (openings;
  1.1 ms, 3 m/s), with m = 170 mg (Table S2).

The shape is the model of :func:`beerepro.physics.takeoff.friedlander_pulse` (a finite
rise, a Friedlander primary decay, a damped gas-cavity oscillation; Friedlander 1946,
Cole 1948).  Invented here, and said so in the file header: the rise delay after
ignition (0.1 ms), the rise times, the sealed pulse width (0.85 ms, so that the openings
pulse, 1.39 × as wide, is still positive at its exit at 1.1 ms as Fig. S7D shows, while the
sealed one turns negative long before its exit at 2.3 ms, Fig. S7C), the cavity periods and damping, the
sample rate (500 kHz), the sensor noise (0.5 kPa) and a baseline offset (+0.8 kPa).
The amplitudes are solved so the impulses hold; the sealed decay constant is solved so
that the peak ratio holds.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from scipy import optimize

from beerepro.engine.spec.data import write_csv_with_header
from ..physics import takeoff as tk
from . import generator

SEED_SEALED = 74
SEED_OPENINGS = 75

TABLE_S2 = dict(top_area=94e-6, wetted_area=180e-6, viscosity=1.002e-3, kinematic_viscosity=1.004e-6,
                water_density=998.0, drag_coefficient=1.0, surface_tension=24.3e-3, beam_length=20e-3,
                gravity=9.8)
MASS = 170e-6
TARGETS = {  # Text S4 (t_exit, v_exit, p_w)
    "sealed": dict(exit_time=2.3e-3, exit_speed=1.0, water_momentum=7e-3),
    "openings": dict(exit_time=1.1e-3, exit_speed=3.0, water_momentum=2e-3),
}
PEAK_RATIO = 3.4
WIDTH_RATIO = 1.39
SHAPES = {  # invented (see module docstring); decay of 'sealed' is solved
    "sealed": dict(t_rise=0.10e-3, rise_time=12e-6, width=0.85e-3, decay=1.0, bubble_period=1.0e-3,
                   tail_decay=0.8e-3),
    "openings": dict(t_rise=0.10e-3, rise_time=25e-6, width=0.85e-3 * WIDTH_RATIO, decay=2.0,
                     bubble_period=1.3e-3, tail_decay=0.8e-3),
}
T_START, T_END, RATE = -0.5e-3, 4.0e-3, 500e3
NOISE, OFFSET = 500.0, 800.0
FINE = np.linspace(-0.5e-3, 4.0e-3, 90001)  # calibration grid (50 ns)


def _amplitude(case: str, shape: dict) -> float:
    """Amplitude for which eq. 2 (default profile) gives the target p_w."""
    tg = TARGETS[case]
    unit = tk.friedlander_pulse(FINE, amplitude=1.0, **shape)
    u = tk.velocity_profile("impulse", exit_time=tg["exit_time"], exit_speed=tg["exit_speed"], t=FINE, pressure=unit)
    b = tk.impulse_budget(FINE, unit, u, exit_time=tg["exit_time"], exit_speed=tg["exit_speed"], mass=MASS,
                          **TABLE_S2)
    others = b.net_impulse - b.terms["explosion"]  # independent of the amplitude for this profile
    need = MASS * tg["exit_speed"] + tg["water_momentum"] - others
    return need / b.terms["explosion"]


def _peak(amplitude: float, shape: dict) -> float:
    sh = {k: v for k, v in shape.items() if k != "amplitude"}
    return float(tk.friedlander_pulse(FINE, amplitude=amplitude, **sh).max())


def calibrated_shapes() -> dict[str, dict]:
    """The model parameters of both cases after calibration (amplitude in Pa)."""
    op = dict(SHAPES["openings"])
    op["amplitude"] = _amplitude("openings", op)
    peak_o = _peak(op["amplitude"], op)

    def miss(decay):
        sh = dict(SHAPES["sealed"], decay=decay)
        return _peak(_amplitude("sealed", sh), sh) / peak_o - PEAK_RATIO

    decay = optimize.brentq(miss, 0.05, 6.0, xtol=1e-10)
    se = dict(SHAPES["sealed"], decay=decay)
    se["amplitude"] = _amplitude("sealed", se)
    return {"sealed": se, "openings": op}


def make(case: str, seed: int) -> pd.DataFrame:
    shape = calibrated_shapes()[case]
    rng = np.random.default_rng(seed)
    n = int(round((T_END - T_START) * RATE)) + 1
    t = T_START + np.arange(n) / RATE
    p = tk.friedlander_pulse(t, **shape) + OFFSET + NOISE * rng.standard_normal(n)
    return pd.DataFrame({"t_s": np.round(t, 10), "pressure_pa": np.round(p, 2)})


def _write(case: str, path: Path, seed: int) -> None:
    sh = calibrated_shapes()[case]
    tg = TARGETS[case]
    header = [
        f"SYNTHETIC DATA - not a measurement. Calibrated model of the Fig. S7 {'A (sealed)' if case == 'sealed' else 'B (micro-openings)'} pressure trace.",
        f"Generator: beerepro.synthetic.pressure (beerepro generate pressure-{case} --seed {seed}); seed {seed}.",
        "Model: rise x Friedlander primary pulse + damped gas-cavity oscillation (Friedlander 1946; Cole 1948).",
        f"Calibrated to Text S4: peak sealed/openings = {PEAK_RATIO}, width openings/sealed = {WIDTH_RATIO}, and eq. 2 with Table S2,",
        f"m = 170 mg, the impulse-following velocity profile, t_exit = {tg['exit_time'] * 1e3:g} ms, v_exit = {tg['exit_speed']:g} m/s "
        f"giving p_w = {tg['water_momentum'] * 1e3:g} mN s.",
        f"Parameters: amplitude {sh['amplitude']:.6g} Pa, rise at {sh['t_rise'] * 1e3:g} ms, rise time {sh['rise_time'] * 1e6:g} us, "
        f"width {sh['width'] * 1e3:.5g} ms, decay {sh['decay']:.5g}, cavity period {sh['bubble_period'] * 1e3:g} ms, "
        f"tail decay {sh['tail_decay'] * 1e3:g} ms (invented, see module docs).",
        f"Sensor: {RATE / 1e3:g} kHz, noise {NOISE:g} Pa rms, baseline offset {OFFSET:g} Pa. t = 0 at ignition. "
        "Columns: t_s, pressure_pa.",
    ]
    write_csv_with_header(make(case, seed), path, header)


@generator("pressure-sealed", "data/pressure_fig_s7_sealed.csv", SEED_SEALED)
def write_sealed(path: Path, seed: int = SEED_SEALED) -> None:
    _write("sealed", path, seed)


@generator("pressure-openings", "data/pressure_fig_s7_openings.csv", SEED_OPENINGS)
def write_openings(path: Path, seed: int = SEED_OPENINGS) -> None:
    _write("openings", path, seed)
