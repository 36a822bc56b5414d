"""Speed of the Text S5 10-DOF model, as ratios measured in this run.

The baseline ("straightforward") is the same model written the obvious way: the wing loads by a
Python loop over the blade-element strips and C q̇ from the full dD/dq Christoffel matrix
(``STRAIGHTFORWARD`` below), on numpy.  It computes the same
right-hand side as the shipped route (the tests hold the routes equal), so comparing their
run times at the *same* solver, tolerances and output grid compares implementations only.
BLAS is pinned to one thread (threadpoolctl) for every row, so the small 10x10 solves are not
timed against OpenBLAS's threading.

Rows
  1. a full 2 s swimming run at 10 Hz with the shipped settings (numba kernels when installed,
     RK45, rtol 1e-4): simulated seconds per wall second (numba's one-off compile done before timing);
  2. one right-hand side: numpy route over numba kernels (same equations);
  3. one right-hand side: straightforward route over the vectorised numpy route;
  4. a 0.2 s run, both at RK45 and rtol 1e-4 with the same absolute tolerances: straightforward
     over shipped, with the difference in final body pitch.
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


#: the straightforward route: numpy, a Python loop over the strips, C q̇ from the full dD/dq Christoffel matrix
STRAIGHTFORWARD = {"strip_loop": True, "fast_coriolis": False}


def _rows():
    from beerepro.physics.dynamics import RobotParams, kernels, simulate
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
    tf, ts = _rhs_time(Model(P, backend="numpy"), y), _rhs_time(Model(P, **STRAIGHTFORWARD), y)
    if kernels.available():
        tn = _rhs_time(Model(P, backend="numba"), y, n=2000)
        rows.append(("RHS: numpy / numba", tf / tn, f"numba {tn * 1e6:.0f} us, numpy {tf * 1e6:.0f} us per call"))
    rows.append(("RHS: straightforward / numpy", ts / tf,
                 f"numpy {tf * 1e6:.0f} us, straightforward {ts * 1e6:.0f} us per call"))
    # the same solve_ivp call (RK45, rtol 1e-4, simulate's absolute tolerances and output grid),
    # only the right-hand side differs
    a = simulate(P, 0.2, method="RK45", rtol=1e-4, backend=backend)
    b = simulate(P, 0.2, method="RK45", rtol=1e-4, **STRAIGHTFORWARD)
    diff = float(np.degrees(abs(b.q[-1, 4] - a.q[-1, 4])))
    rows.append(("0.2 s run @ rtol 1e-4: straightforward / shipped", b.wall_s / a.wall_s,
                 f"shipped {a.wall_s:.2f} s ({a.nfev} RHS), straightforward {b.wall_s:.2f} s ({b.nfev} RHS); "
                 f"final pitch differs by {diff:.1e} deg"))
    return rows


def main():
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        return _rows()


if __name__ == "__main__":
    for r in main():
        print(r)
