"""Speed of the Text S5 10-DOF model, as rates and ratios measured in this run (CPU time, BLAS pinned to 1 thread).

Shipped path: the one-source kernels (analytic C q̇, scalar strip loops) integrated by
``kernels.integrate`` (scipy's RK45 algorithm as one compiled loop).  Previous path (the fair
baseline): the kernels of commit 31ad347 (C q̇ by complex steps of D and of the kinetic energy),
integrated by scipy's ``solve_ivp(method="RK45")``, exactly as that commit shipped them.  Both run
the same 2 s swim at 10 Hz with the same rtol, absolute tolerances and output grid, after
compilation (numba's one-off compile is done before timing).  Accuracy is measured, not assumed:
each run's final state against a tight-tolerance reference (rtol 1e-9, atol 1e-13).

Rows
  1. shipped: simulated seconds per CPU second, RHS calls, final-state error;
  2. previous path: the same, and the ratio shipped / previous at equal tolerances;
  3. one right-hand side called from Python: previous / shipped;
  4. the cost and accuracy at rtol 1e-3 and 1e-5 beside the shipped 1e-4 (errors against the reference);
  5. the paper's model (no wing added mass, the stiff one): compiled RK45 at rtol 1e-4 against the
     compiled Rosenbrock-W ROS34PW2 at rtol 1e-3, 1e-4 and 1e-5, each against its own tight reference
     (RK45 at rtol 1e-9), and the CPU time of one identification sample of each model (the three 2 s
     swims at 9, 5 and 11 Hz and the clamped hover in air at 265 Hz for 0.0755 s) with each solver.
"""
from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

BASELINE_COMMIT = "31ad347"
DURATION = 2.0


def _previous_kernels():
    """The kernels module of BASELINE_COMMIT, imported beside today's package (None if git cannot show it)."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    try:
        src = subprocess.run(["git", "-C", root, "show", f"{BASELINE_COMMIT}:beerepro/physics/dynamics/kernels.py"],
                             capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    path = os.path.join(tempfile.mkdtemp(prefix="bee-bench-"), "previous_kernels.py")
    with open(path, "w") as fh:
        fh.write(src)
    spec = importlib.util.spec_from_file_location("beerepro.physics.dynamics._previous_kernels", path,
                                                  submodule_search_locations=None)
    mod = importlib.util.module_from_spec(spec)
    mod.__package__ = "beerepro.physics.dynamics"
    spec.loader.exec_module(mod)
    return mod


def _errors(sim, ref):
    d = np.degrees
    return (abs(sim.q[-1, 2] - ref.q[-1, 2]), d(abs(sim.q[-1, 4] - ref.q[-1, 4])),
            d(np.abs(sim.q[-1, 6:] - ref.q[-1, 6:]).max()))


def _fmt_err(e):
    return f"final-state error vs reference: z {e[0] * 1e6:.2g} µm, pitch {e[1]:.2g}°, wing angles {e[2]:.2g}°"


def _rows():
    from scipy.integrate import solve_ivp

    from beerepro.physics.dynamics import RobotParams, kernels, simulate
    from beerepro.physics.dynamics.simulate import initial_state

    P = RobotParams(frequency=10.0, wing_added_mass=1.0)
    kernels.warm()
    rows = []
    ref = simulate(P, DURATION, method="RK45", rtol=1e-9, atol=1e-13)
    simulate(P, 0.01, method="RK45", rtol=1e-4)
    t0 = time.process_time()
    new = simulate(P, DURATION, method="RK45", rtol=1e-4)
    cpu_new = time.process_time() - t0
    rate_new = new.t_end / cpu_new
    rows.append(("shipped: simulated s per CPU s, swim 2 s @ 10 Hz, rtol 1e-4", rate_new,
                 f"{cpu_new:.2f} CPU s, {new.nfev} RHS calls, status {new.status}; " + _fmt_err(_errors(new, ref))))

    old = _previous_kernels()
    if old is not None:
        packed = old.pack(P, True, False)
        y = np.concatenate(initial_state())
        old.rhs(0.0, y, *packed)  # compile (or load its cache) before timing
        atol = np.concatenate([np.full(3, 1e-9), np.full(7, 1e-7), np.full(3, 1e-7), np.full(7, 1e-4)])
        t_eval = new.t
        nfev = [0]

        def f(t, yy):
            nfev[0] += 1
            return old.rhs(t, yy, *packed)

        t0 = time.process_time()
        sol = solve_ivp(f, (0.0, DURATION), y, method="RK45", rtol=1e-4, atol=atol, t_eval=t_eval)
        cpu_old = time.process_time() - t0

        class _S:  # the previous run as a trajectory, for the error
            q = sol.y.T[:, :10]

        rows.append(("previous path (31ad347): simulated s per CPU s, same run", DURATION / cpu_old,
                     f"{cpu_old:.2f} CPU s, {nfev[0]} RHS calls; " + _fmt_err(_errors(_S, ref))))
        rows.append(("shipped / previous, simulated s per CPU s at equal tolerances", rate_new / (DURATION / cpu_old),
                     "same solver algorithm, tolerances and output grid"))
        rng = np.random.default_rng(0)
        yr = np.concatenate([rng.uniform(-0.5, 0.5, 10), rng.normal(0, 5, 10)])
        pk = kernels.pack(P)
        tn = _per_call(lambda: kernels.rhs(0.01, yr, *pk))
        to = _per_call(lambda: old.rhs(0.01, yr, *packed))
        rows.append(("one RHS from Python: previous / shipped", to / tn,
                     f"shipped {tn * 1e6:.1f} µs, previous {to * 1e6:.1f} µs per call"))
    for rt in (1e-3, 1e-5):
        s = simulate(P, DURATION, method="RK45", rtol=rt)
        rows.append((f"rtol {rt:g}: RHS calls / shipped's", s.nfev / new.nfev, _fmt_err(_errors(s, ref))))
    rows.extend(_stiff_rows())
    return rows


def _timed(P, duration, **kw):
    from beerepro.physics.dynamics import simulate

    t0 = time.process_time()
    s = simulate(P, duration, **kw)
    return s, time.process_time() - t0


def _stiff_rows():
    """Rows for the paper's model: RK45 against ROS34PW2 at measured accuracy, and one identification sample."""
    from dataclasses import replace

    from beerepro.physics.dynamics import RobotParams

    rows = []
    P = RobotParams(frequency=10.0, wing_added_mass=0.0, hinge_stop=np.radians(70))
    ref = _timed(P, DURATION, method="RK45", rtol=1e-9, atol=1e-13)[0]
    for m in ("RK45", "ROS34PW2"):
        _timed(P, 0.01, method=m, rtol=1e-4)  # compiled before timing
    rk, cpu_rk = _timed(P, DURATION, method="RK45", rtol=1e-4)
    rows.append(("paper model, RK45 rtol 1e-4: simulated s per CPU s, swim 2 s @ 10 Hz", rk.t_end / cpu_rk,
                 f"{cpu_rk:.2f} CPU s, {rk.nfev} RHS calls, status {rk.status}; " + _fmt_err(_errors(rk, ref))))
    for rt in (1e-3, 1e-4, 1e-5):
        ro, cpu_ro = _timed(P, DURATION, method="ROS34PW2", rtol=rt)
        rows.append((f"paper model, ROS34PW2 rtol {rt:g}: simulated s per CPU s", ro.t_end / cpu_ro,
                     f"{cpu_ro:.2f} CPU s, {ro.nfev} RHS calls, status {ro.status}, "
                     f"speed / RK45 rtol 1e-4 = {(ro.t_end / cpu_ro) / (rk.t_end / cpu_rk):.2f}; "
                     + _fmt_err(_errors(ro, ref))))
    # one identification sample (observations.measure's runs) at the default parameters
    for w, name in ((0.0, "paper"), (1.0, "shipped")):
        Pw = RobotParams(frequency=9.0, wing_added_mass=w, hinge_stop=np.radians(70))
        air = replace(Pw, frequency=265.0, fluid_density=1.2)
        base = None
        # the last two: the identification's screening settings (screen_rtol 1e-2; ROS34PW2 for the paper model)
        for m, rt in (("RK45", 1e-4), ("ROS34PW2", 1e-4), ("ROS34PW2", 1e-3), ("ROS34PW2", 1e-2), ("RK45", 1e-2)):
            cpu, nfev = 0.0, 0
            for f in (9.0, 5.0, 11.0):
                s, c = _timed(replace(Pw, frequency=f), DURATION, method=m, rtol=rt)
                cpu, nfev = cpu + c, nfev + s.nfev
            h, ch = _timed(air, 0.0755, method=m, rtol=rt, clamp_body=True)
            base = base or cpu + ch
            rows.append((f"{name} model, one identification sample, {m} rtol {rt:g}: speed / RK45 1e-4", base / (cpu + ch),
                         f"{cpu + ch:.2f} CPU s: 3 swims {cpu:.2f} CPU s ({nfev} RHS), hover {ch:.3f} CPU s ({h.nfev} RHS)"))
    return rows


def _per_call(fn, n=3000):
    fn()
    t0 = time.process_time()
    for _ in range(n):
        fn()
    return (time.process_time() - t0) / n


def main():
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        return _rows()


if __name__ == "__main__":
    for r in main():
        print(r, file=sys.stdout)
