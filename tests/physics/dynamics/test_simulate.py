"""Whole-model behaviour: energy conservation, free fall, mirror symmetry, failures as data."""
import numpy as np
import pytest

from beerepro.physics.dynamics import RobotParams, simulate, summarize
from beerepro.physics.dynamics.simulate import Model, initial_state

from .oracle import total_energy


def test_energy_conserved_without_fluid_forces_damping_or_drive():
    # water density kept: buoyancy at the centre of buoyancy, body and wing added mass are all conservative
    P = RobotParams(hinge_damping=0.0, transmission_damping=0.0, actuator_amplitude=0.0, wing_added_mass=1.0)
    q0 = np.zeros(10)
    q0[3:10] = [0.2, -0.3, 0.1, 0.5, 0.4, -0.3, 0.2]
    qd0 = np.array([0.01, -0.02, 0.03, 1.0, -2.0, 0.5, 20.0, -30.0, 10.0, 15.0])
    P = P.with_(strips=8)
    s = simulate(P, 0.1, q0=q0, qd0=qd0, method="DOP853", rtol=1e-8, atol=1e-12, fluid=False,
                 samples_per_period=20, stop_on_tip=False)
    assert s.status == "ok"
    E = total_energy(s.q, s.qd, P)
    swing = np.ptp(0.5 * np.einsum("bi,bi->b", s.qd, s.qd))  # the energy really moves around
    assert swing > 0
    assert np.abs(E - E[0]).max() < 1e-7 * np.abs(E).max()
    # several periods of the stroke and hinge modes: the test covers drift, not just one swing
    assert np.sum(np.diff(np.sign(s.q[:, 6])) != 0) >= 8
    assert np.sum(np.diff(np.sign(s.q[:, 7])) != 0) >= 8


@pytest.mark.slow
def test_energy_check_catches_a_wrong_coriolis_term():
    P = RobotParams(fluid_density=0.0, hinge_damping=0.0, transmission_damping=0.0, actuator_amplitude=0.0)
    q0 = np.zeros(10)
    q0[3:10] = [0.2, -0.3, 0.1, 0.5, 0.4, -0.3, 0.2]
    qd0 = np.array([0, 0, 0, 1.0, -2.0, 0.5, 20.0, -30.0, 10.0, 15.0])
    import importlib

    sim_mod = importlib.import_module("beerepro.physics.dynamics.simulate")

    orig = sim_mod.mass_matrix_and_coriolis

    def no_coriolis(q, qd, P):
        D, h = orig(q, qd, P)
        return D, 0.0 * h

    try:
        sim_mod.mass_matrix_and_coriolis = no_coriolis  # drop C qdot
        s = simulate(P, 0.02, q0=q0, qd0=qd0, method="DOP853", rtol=1e-8, atol=1e-12, fluid=False,
                     stop_on_tip=False, backend="numpy")  # the reference route, whose C q̇ can be patched
    finally:
        sim_mod.mass_matrix_and_coriolis = orig
    E = total_energy(s.q, s.qd, P)
    assert np.abs(E - E[0]).max() > 1e-3 * abs(E[0])


def test_free_fall_without_fluid():
    P = RobotParams(fluid_density=0.0, actuator_amplitude=0.0, gravity=9.8)
    s = simulate(P, 0.2, method="RK45", rtol=1e-9, samples_per_period=10, fluid=False)
    assert s.status == "ok"
    assert np.allclose(s.q[:, 2], -0.5 * 9.8 * s.t ** 2, rtol=1e-7, atol=1e-10)
    assert np.allclose(s.q[:, [0, 1, 3, 4, 5, 6, 7, 8, 9]], 0, atol=1e-10)
    P2 = P.with_(gravity=3.7)
    s2 = simulate(P2, 0.2, method="RK45", rtol=1e-9, samples_per_period=10, fluid=False)
    assert s2.q[-1, 2] == pytest.approx(-0.5 * 3.7 * 0.2 ** 2, rel=1e-7)


def test_symmetric_drive_gives_no_roll_yaw_or_drift():
    P = RobotParams(frequency=10.0, wing_added_mass=1.0)
    s = simulate(P, 0.1, method="RK45", rtol=1e-6)
    assert s.status == "ok"
    assert np.abs(s.q[:, [1, 3, 5]]).max() < 1e-10           # y, roll, yaw
    # the slow route (full dD/dq Christoffel matrix) gives the same trajectory as the fast one
    from beerepro.physics.dynamics.simulate import Model
    m_fast, m_slow = Model(P), Model(P, backend="numpy", fast_coriolis=False)
    y = np.concatenate([s.q[-1], s.qd[-1]])
    assert np.allclose(m_fast.rhs(0.1, y), m_slow.rhs(0.1, y), rtol=1e-9, atol=1e-9)
    assert np.allclose(s.q[:, 8], -s.q[:, 6], atol=1e-10)     # mirror-symmetric strokes
    assert np.allclose(s.q[:, 9], -s.q[:, 7], atol=1e-10)
    assert np.abs(s.q[:, 6]).max() > np.radians(5)            # and the wings really flap
    # an imbalanced drive does roll and yaw the robot: the check above can fail
    s2 = simulate(P.with_(actuator_asymmetry=0.2), 0.1, method="RK45", rtol=1e-6)
    assert np.abs(s2.q[:, [3, 5]]).max() > 1e-4


def test_buoyancy_above_com_rights_a_tilted_robot():
    P = RobotParams(actuator_amplitude=0.0, wing_added_mass=1.0, displaced_volume=250e-9)  # net upward
    q0, qd0 = initial_state(pitch=np.radians(20))
    s = simulate(P, 0.3, q0=q0, qd0=qd0, method="RK45", samples_per_period=10)
    assert s.q[-1, 4] < np.radians(15)  # pitch decays towards upright
    assert s.q[-1, 2] > 0                 # and it rises


@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_solver_failure_is_reported_not_nan(monkeypatch):
    P = RobotParams(frequency=10.0, wing_added_mass=1.0)
    orig = Model.rhs

    def broken(self, t, y):
        out = orig(self, t, y)
        return out * np.nan if t > 0.02 else out

    monkeypatch.setattr(Model, "rhs", broken)
    s = simulate(P, 0.1, method="RK45", compiled=False)  # scipy's solve_ivp calls Model.rhs
    assert s.status == "solver-failed"
    assert np.all(np.isfinite(s.q)) and s.t_end < 0.1
    summ = summarize(s)
    assert summ["stable"] is False


def test_tip_over_stops_run_and_is_unstable():
    P = RobotParams(actuator_amplitude=0.0, fluid_density=0.0, buoyancy_height=0.0)
    q0, qd0 = initial_state(pitch=np.radians(80))
    qd0[4] = 20.0
    s = simulate(P, 0.5, q0=q0, qd0=qd0, method="RK45", fluid=False)
    assert s.status == "tipped-over"
    summ = summarize(s, steady_periods=1)
    assert summ["stable"] is False and summ["max_abs_pitch"] >= np.radians(85) - 1e-8


def test_summary_definitions_on_a_synthetic_run():
    from beerepro.physics.dynamics.simulate import SimResult

    P = RobotParams(frequency=10.0)
    t = np.linspace(0, 1.0, 401)
    q = np.zeros((t.size, 10))
    q[:, 4] = np.radians(2.0 + 3.0 * np.sin(2 * np.pi * 10 * t))
    q[:, 2] = 0.02 * t
    s = SimResult(t, q, np.zeros_like(q), "ok", "", P)
    out = summarize(s, steady_periods=3)
    assert out["pitch_amplitude"] == pytest.approx(np.radians(3.0), rel=1e-3)  # SI: rad
    assert out["pitch_bias"] == pytest.approx(np.radians(2.0), abs=np.radians(0.02))
    assert out["mean_ascent_speed_mps"] == pytest.approx(0.02, rel=1e-9)
    assert out["stable"] is True


@pytest.mark.parametrize("kw,msg", [({"fluid_density": -1.0}, "fluid_density"), ({"frequency": 0.0}, "frequency")])
def test_bad_constants_rejected(kw, msg):
    with pytest.raises(ValueError, match=msg):
        simulate(RobotParams(**kw), 0.1)
