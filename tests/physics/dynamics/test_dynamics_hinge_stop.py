"""The hinge stop: a stiff one-sided spring beyond |β| = hinge_stop (not in the paper's model)."""
import numpy as np
import pytest

from beerepro.physics.dynamics import RobotParams, simulate
from beerepro.physics.dynamics.forces import joint_tau

STOP = np.radians(70)


def test_stop_torque_is_one_sided_and_linear_beyond_the_stop():
    P = RobotParams(hinge_stop=STOP, hinge_stop_stiffness=4e-3, hinge_damping=0.0)
    for beta, extra in ((STOP - 0.1, 0.0), (STOP + 0.05, -4e-3 * 0.05), (-STOP - 0.02, 4e-3 * 0.02)):
        q = np.zeros(10)
        q[7] = q[9] = beta
        tau = joint_tau(q, np.zeros(10), 0.0, P)
        assert tau[7] == pytest.approx(-P.hinge_stiffness * beta + extra, rel=1e-12)
        assert tau[9] == tau[7]


def test_no_stop_is_the_papers_model_exactly():
    """inf stop, zero stop stiffness and a stop the hinge never reaches give the same trajectory, bit for bit."""
    base = dict(frequency=20.0, wing_added_mass=1.0, strips=8)
    runs = [simulate(RobotParams(**base, **kw), 0.3, method="RK45", rtol=1e-4)
            for kw in ({}, {"hinge_stop": np.inf}, {"hinge_stop": 0.2, "hinge_stop_stiffness": 0.0},
                       {"hinge_stop": np.radians(170)})]
    for s in runs[1:]:
        assert np.array_equal(s.q, runs[0].q) and np.array_equal(s.t, runs[0].t)
    # and the check can fail: a stop the hinge does reach changes the run
    hit = simulate(RobotParams(**base, hinge_stop=STOP), 0.3, method="RK45", rtol=1e-4)
    assert np.degrees(np.abs(runs[0].q[:, 7]).max()) > 75
    assert not np.allclose(hit.q[-1], runs[0].q[-1])


@pytest.mark.slow
@pytest.mark.parametrize("f,drive", [(12.0, 28e-6), (16.0, 28e-6), (20.0, 28e-6), (15.0, 90e-6), (19.0, 90e-6)])
def test_hinge_never_passes_its_stop_by_more_than_the_margin(f, drive):
    """Margin 3° at the shipped stop stiffness (4000 µN·m/rad), for the shipped drive and for a drive about
    as strong as the one swim-sweep calibrates: the overshoot is the hinge torque at the peak over K_s."""
    P = RobotParams(frequency=f, wing_added_mass=1.0, hinge_stop=STOP, hinge_stop_stiffness=4e-3,
                    actuator_amplitude=drive)
    s = simulate(P, 1.5, method="RK45", rtol=1e-4, samples_per_period=400)  # fine output: the peak is sampled
    assert s.status == "ok"
    over = np.abs(s.q[:, [7, 9]]).max() - STOP
    assert over < np.radians(3.0)
    if f == 19.0:  # a softer stop lets the hinge further past it, and the free hinge goes far past it
        soft = simulate(P.with_(hinge_stop_stiffness=1e-3), 1.5, method="RK45", rtol=1e-4, samples_per_period=400)
        assert np.abs(soft.q[:, [7, 9]]).max() - STOP > 1.5 * over
        free = simulate(P.with_(hinge_stop=np.inf), 1.5, method="RK45", rtol=1e-4)
        assert np.abs(free.q[:, [7, 9]]).max() > STOP + np.radians(10)
