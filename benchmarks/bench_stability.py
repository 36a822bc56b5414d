"""Fig. S12 sweep speed: the vectorised shooting solver against the straightforward loop.

Baseline: for each sweep point on its own, ``solve_ivp`` (DOP853) period after period from
rest until the period-to-period change of θ and θ̇/ω is below 1e-7 rad (about 1e-4° in the
amplitude once the slow bias mode's multiplier is accounted for).  Candidate: all 40 points
advanced together as one numpy state (RK4, 200 steps per period), Newton shooting on the
period map with Floquet multipliers, and the 2N accuracy check.  Both are compared against a
fine reference (800 steps per period) so the accuracy is matched, not assumed.

The baseline takes seconds per point (the bias transient lasts hundreds of periods), so it is
timed on every 8th point and scaled to the 40-point sweep; the text says so.
"""
from __future__ import annotations

import math
import time

import numpy as np

NOMINAL = dict(A0=1e-9, A1=2e-4, A2=5e-8, buoyancy_force=0.2e-3, buoyancy_arm=2e-3, bias_torque=1e-7,
               wing_span=12e-3, mean_chord=4.41e-3, stroke_amplitude=math.radians(30))


def main():
    from beerepro.physics import stability as st

    freqs = np.linspace(3.0, 15.0, 40)
    points = [dict(NOMINAL, frequency=float(f)) for f in freqs]
    model = st.model_from_points(points)
    st.steady_state(st.model_from_points(points[:2]))  # warm the imports
    t0 = time.perf_counter()
    fast = st.steady_state(model)
    t_fast = time.perf_counter() - t0
    fine = st.steady_state(model, n_steps=800, max_refine=0)
    sub = list(range(0, 40, 8))
    t0 = time.perf_counter()
    ref = [st.steady_state_reference(points[i], rtol=1e-8, tol=1e-7) for i in sub]
    t_ref_sub = time.perf_counter() - t0
    t_ref = t_ref_sub * len(points) / len(sub)
    err_fast = np.degrees(np.max(np.abs(fast.amplitude - fine.amplitude)))
    err_ref = np.degrees(max(abs(r[0] - fine.amplitude[i]) for r, i in zip(ref, sub)))
    berr_fast = np.degrees(np.max(np.abs(fast.bias - fine.bias)))
    berr_ref = np.degrees(max(abs(r[1] - fine.bias[i]) for r, i in zip(ref, sub)))
    periods = [r[2] for r in ref]
    return [("fig-s12 40-point sweep: loop / vectorised", t_ref / t_fast,
             f"vectorised {t_fast:.2f} s; solve_ivp loop {t_ref_sub:.1f} s on {len(sub)} points "
             f"({min(periods)}-{max(periods)} periods each) -> {t_ref:.0f} s for 40; max error vs 800-step "
             f"reference: amplitude {err_fast:.1e}° vs {err_ref:.1e}°, bias {berr_fast:.1e}° vs {berr_ref:.1e}°")]


if __name__ == "__main__":
    for row in main():
        print(f"{row[0]:<40} {row[1]:8.1f}x  {row[2]}")
