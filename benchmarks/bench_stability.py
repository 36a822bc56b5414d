"""Fig. S12 / stability-map sweep speed (Text S7.2, eq. 62).

1. Compiled RK4 against the numpy RK4 (the issue-9 speed item).  Both sides run the same
   shooting solver on the same 360 points of the stability-map grid (2-16 Hz x 5-120 deg),
   the same 200 RK4 steps per period, tolerance 1e-9 rad, 20 warm-up periods and accuracy
   check; the only difference is the per-step loop of ``integrate_periods``: numba-compiled
   scalar code (``Eq62Kernel.integrate_periods``) or one numpy operation per array per RK4
   stage (``shooting.integrate_periods_numpy``).  The two give bit-identical results (checked
   here and in tests/physics/test_stability.py), so the ratio is for the same answer.  The
   numpy side is timed as one batch of all 360 points, its best case (the per-step overhead
   is paid once per batch, whatever its size).

2. The vectorised shooting solver against the straightforward loop.  Baseline: for each sweep
   point on its own, ``solve_ivp`` (DOP853) period after period from rest until the
   period-to-period change of θ and θ̇/ω is below 1e-7 rad (about 1e-4° in the amplitude once
   the slow bias mode's multiplier is accounted for).  Candidate: all 40 points of a fig-s12
   sweep solved together (RK4, 200 steps per period), Newton shooting on the period map with
   Floquet multipliers, and the 2N accuracy check.  Both are compared against a fine
   reference (800 steps per period) so the accuracy is matched, not assumed.  The baseline
   takes seconds per point (the bias transient lasts hundreds of periods), so it is timed on
   every 8th point and scaled to the 40-point sweep; the text says so.

BLAS threads are pinned to one (threadpoolctl) on both sides of every ratio; the numba warm-up
(compilation or cache load) is done before timing.
"""
from __future__ import annotations

import importlib.util
import math
import time
from pathlib import Path

import numpy as np

NOMINAL = dict(A0=1e-9, A1=2e-4, A2=5e-8, buoyancy_force=0.2e-3, buoyancy_arm=2e-3, bias_torque=1e-7,
               wing_span=12e-3, mean_chord=4.41e-3, stroke_amplitude=math.radians(30))


def _reference():
    path = Path(__file__).resolve().parents[1] / "tests" / "physics" / "stability_reference.py"
    spec = importlib.util.spec_from_file_location("stability_reference", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _best(fn, repeat=3):
    best, out = math.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def compiled_vs_numpy():
    from beerepro.physics import stability as st
    from beerepro.physics.stability import eq62, shooting

    if not eq62.compiled_kernels().available():
        return [("eq. 62 RK4: numpy / compiled", float("nan"), "numba not installed: nothing to compare")]
    grid = [st.PitchModel(**dict(NOMINAL, frequency=float(f), stroke_amplitude=math.radians(float(a))))
            for f in np.linspace(2, 16, 15) for a in np.linspace(5, 120, 24)]
    model = st.stack(grid)
    opts = dict(n_steps=200, tol=1e-9, warmup_periods=20)
    st.steady_state(st.stack(grid[:2]), **opts)  # compile or load the numba cache
    t_fast, fast = _best(lambda: st.steady_state(model, **opts))
    t_slow, slow = _best(lambda: shooting.steady_state(eq62.kernel_for(model, compiled=False), **opts), repeat=1)
    same = list(fast.status) == list(slow.status) and all(
        np.array_equal(getattr(fast, k), getattr(slow, k), equal_nan=True)
        for k in ("theta", "thetadot", "amplitude", "bias", "max_abs", "multipliers", "steps"))
    return [("eq. 62 RK4: numpy / compiled", t_slow / t_fast,
             f"360-point stability-map grid, same shooting, 200 steps/period, tol 1e-9: compiled {t_fast:.3f} s, "
             f"numpy {t_slow:.2f} s (one batch); results bit-identical: {same}")]


def loop_vs_vectorised():
    from beerepro.physics import stability as st

    ref_mod = _reference()
    freqs = np.linspace(3.0, 15.0, 40)
    points = [st.PitchModel(**dict(NOMINAL, frequency=float(f))) for f in freqs]
    model = st.stack(points)
    st.steady_state(st.stack(points[:2]))  # warm the imports and the compiled kernel
    t_fast, fast = _best(lambda: st.steady_state(model))
    fine = st.steady_state(model, n_steps=800, max_refine=0)
    sub = list(range(0, 40, 8))
    t0 = time.perf_counter()
    ref = [ref_mod.steady_state_reference(points[i], rtol=1e-8, tol=1e-7) for i in sub]
    t_ref_sub = time.perf_counter() - t0
    t_ref = t_ref_sub * len(points) / len(sub)
    err_fast = np.degrees(np.max(np.abs(fast.amplitude - fine.amplitude)))
    err_ref = np.degrees(max(abs(r[0] - fine.amplitude[i]) for r, i in zip(ref, sub)))
    berr_fast = np.degrees(np.max(np.abs(fast.bias - fine.bias)))
    berr_ref = np.degrees(max(abs(r[1] - fine.bias[i]) for r, i in zip(ref, sub)))
    periods = [r[2] for r in ref]
    return [("fig-s12 40-point sweep: loop / shooting", t_ref / t_fast,
             f"shooting {t_fast:.3f} s; solve_ivp loop {t_ref_sub:.1f} s on {len(sub)} points "
             f"({min(periods)}-{max(periods)} periods each) -> {t_ref:.0f} s for 40; max error vs 800-step "
             f"reference: amplitude {err_fast:.1e}° vs {err_ref:.1e}°, bias {berr_fast:.1e}° vs {berr_ref:.1e}°")]


def main():
    from threadpoolctl import threadpool_limits

    from beerepro.physics.stability import memo

    # every timing solves afresh: a repeat would otherwise be a lookup in the in-process memo
    with threadpool_limits(limits=1), memo.disabled():
        return compiled_vs_numpy() + loop_vs_vectorised()


if __name__ == "__main__":
    for row in main():
        print(f"{row[0]:<40} {row[1]:8.1f}x  {row[2]}")
