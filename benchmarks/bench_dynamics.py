"""Speed of the Text S5 10-DOF model, as ratios measured in this run.

Rows
  1. a full 2 s swimming run at 10 Hz with the shipped settings (numba kernels, RK45, rtol 1e-4):
     simulated seconds per wall second (numba's one-off compile is done before timing);
  2. one right-hand side: numpy route over numba kernels (same equations);
  3. one right-hand side: the straightforward route (Python loop over strips, full dD/dq
     Christoffel matrix) over the vectorised numpy route;
  4. a 0.2 s run: straightforward route at rtol 1e-6 over the shipped route, with the difference
     in final body pitch (the compiled kernels checked against the reference).
"""
from __future__ import annotations

import time

import numpy as np


def _rhs_time(model, y, n=200):
    model.rhs(0.01, y)
    t0 = time.perf_counter()
    for _ in range(n):
        model.rhs(0.01, y)
    return (time.perf_counter() - t0) / n


def main():
    from scipy.integrate import solve_ivp

    from beerepro.physics.dynamics import RobotParams, simulate
    from beerepro.physics.dynamics import kernels
    from beerepro.physics.dynamics.simulate import Model

    P = RobotParams(frequency=10.0, wing_added_mass=1.0)
    backend = "numba" if kernels.available() else "numpy"
    simulate(P, 0.01, method="RK45", rtol=1e-4, backend=backend)  # compile (or load the cache) first
    rows = []
    sim = simulate(P, 2.0, method="RK45", rtol=1e-4, backend=backend)
    rows.append((f"swim 2 s @ 10 Hz ({backend}): simulated s / wall s", sim.t_end / sim.wall_s,
                 f"{sim.wall_s:.2f} s wall for {sim.t_end:.1f} s simulated, {sim.nfev} RHS calls, status {sim.status}"))
    rng = np.random.default_rng(0)
    y = np.concatenate([rng.uniform(-0.5, 0.5, 10), rng.normal(0, 5, 10)])
    fast = Model(P, backend="numpy")
    slow = Model(P, strip_loop=True)
    slow.fast_coriolis = False
    tf, ts = _rhs_time(fast, y), _rhs_time(slow, y)
    if kernels.available():
        tn = _rhs_time(Model(P, backend="numba"), y, n=2000)
        rows.append(("RHS: numpy / numba", tf / tn, f"numba {tn * 1e6:.0f} us, numpy {tf * 1e6:.0f} us per call"))
    rows.append(("RHS: straightforward / numpy", ts / tf,
                 f"numpy {tf * 1e6:.0f} us, straightforward {ts * 1e6:.0f} us per call"))
    a = simulate(P, 0.2, method="RK45", rtol=1e-4, backend=backend)
    m = Model(P, strip_loop=True)
    m.fast_coriolis = False
    t0 = time.perf_counter()
    sol = solve_ivp(m.rhs, (0.0, 0.2), np.zeros(20), method="RK45", rtol=1e-6,
                    atol=np.concatenate([np.full(3, 1e-9), np.full(7, 1e-7), np.full(3, 1e-7), np.full(7, 1e-4)]))
    t_slow = time.perf_counter() - t0
    diff = float(np.degrees(abs(sol.y[4, -1] - a.q[-1, 4])))
    rows.append(("0.2 s run: straightforward / shipped", t_slow / a.wall_s,
                 f"shipped {a.wall_s:.2f} s ({a.nfev} RHS), straightforward {t_slow:.2f} s ({sol.nfev} RHS); "
                 f"final pitch differs by {diff:.1e} deg"))
    return rows


if __name__ == "__main__":
    for r in main():
        print(r)
