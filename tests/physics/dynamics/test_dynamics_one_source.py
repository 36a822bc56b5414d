"""One source for the dynamics: the loads that are reported are the loads that were integrated.

A coefficient changed through the parameter set must move both the trajectory and the reported
loads, and the reported loads recomputed from the trajectory must rebuild the integrator's own
accelerations (with D, C q̇ and g from the independent numpy derivation of inertia.py).
"""
from dataclasses import replace

import numpy as np
import pytest

from beerepro.physics.dynamics import RobotSpec, kernels
from beerepro.physics.dynamics.blade_element import wing_loads
from beerepro.physics.dynamics.forces import body_fluid_tau, joint_tau
from beerepro.physics.dynamics.inertia import gravity_vector, mass_matrix_and_coriolis
from beerepro.physics.dynamics.kinematics import Frames
from beerepro.physics.dynamics.scenarios import RunSettings, swim

SPEC = RobotSpec(frequency=12.0, wing_added_mass=1.0, strips=8, hinge_stop=np.radians(70))
SETTINGS = RunSettings(duration=0.4, steady_periods=2, samples_per_period=20)


@pytest.fixture(scope="module", params=["RK45", "ROS34PW2"])
def runs(request):
    """The same run by each compiled integrator (both call kernel_loads.rhs)."""
    s = replace(SETTINGS, solver=request.param)
    base = swim(SPEC.robot_params(), s, np.random.default_rng(0))
    half = swim(replace(SPEC, lift_coefficient=SPEC.lift_coefficient / 2).robot_params(),
                s, np.random.default_rng(0))
    assert base.sim.method == request.param
    return base, half


def test_halving_the_lift_coefficient_moves_trajectory_and_reported_loads(runs):
    base, half = runs
    assert base.sim.status == half.sim.status == "ok"
    # the trajectory moves: the wings' stroke and the body's height
    assert np.abs(base.sim.q[-1, [2, 6, 7]] - half.sim.q[-1, [2, 6, 7]]).max() > 1e-3 * np.abs(base.sim.q[-1, [6, 7]]).max()
    # the reported loads move, along the same trajectory as well as along the new one
    assert abs(half.mean_wing_vertical_force - base.mean_wing_vertical_force) > 0.05 * abs(base.mean_wing_vertical_force)
    P_half = half.sim.params
    i = base.sim.t.size // 2
    q, qd = base.sim.q[i], base.sim.qd[i]
    f_base = wing_loads(Frames(q[None], base.sim.params), qd, base.sim.params).force.sum(axis=(0, 1))
    f_half = wing_loads(Frames(q[None], P_half), qd, P_half).force.sum(axis=(0, 1))
    assert not np.allclose(f_base, f_half, rtol=1e-3)


def test_reported_loads_rebuild_the_integrated_accelerations(runs):
    base, _ = runs
    sim, P = base.sim, base.sim.params
    c, rs, chords, M6 = kernels.pack(P)
    for i in np.linspace(1, sim.t.size - 1, 5).astype(int):
        t, q, qd = sim.t[i], sim.q[i], sim.qd[i]
        fr = Frames(q[None], P)
        L = wing_loads(fr, qd, P)
        tau = joint_tau(q, qd, t, P) + L.tau + body_fluid_tau(fr, qd, P)[0]
        D, h = mass_matrix_and_coriolis(q, qd, P)
        acc = np.linalg.solve(D, tau - h - gravity_vector(q, P)[0])
        integrated = kernels.rhs(float(t), np.concatenate([q, qd]), c, rs, chords, M6)[10:]
        assert np.allclose(acc, integrated, rtol=1e-9, atol=1e-9 * np.abs(integrated).max())
        # and the reported force table is the sum of those strip forces
        assert np.allclose(base.wing_force[i], L.force.sum(axis=(0, 1)), rtol=1e-12, atol=1e-18)
