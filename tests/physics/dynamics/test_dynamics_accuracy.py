"""The compiled integrator: scipy's RK45 algorithm, and the accuracy the shipped tolerance keeps."""
import numpy as np
import pytest

from beerepro.physics.dynamics import RobotParams, simulate
from beerepro.physics.dynamics.simulate import initial_state

P = RobotParams(frequency=10.0, wing_added_mass=1.0, hinge_stop=np.radians(70))


@pytest.fixture(scope="module")
def reference():
    return simulate(P, 1.0, method="RK45", rtol=1e-9, atol=1e-13)


def test_compiled_loop_is_scipys_rk45():
    a = simulate(P, 0.3, method="RK45", rtol=1e-4)
    b = simulate(P, 0.3, method="RK45", rtol=1e-4, compiled=False)
    assert a.nfev == b.nfev
    assert np.array_equal(a.t, b.t)
    assert np.allclose(a.q, b.q, rtol=1e-9, atol=1e-12)
    assert np.allclose(a.qd, b.qd, rtol=1e-9, atol=1e-9)


@pytest.mark.slow
def test_shipped_tolerance_keeps_the_final_state(reference):
    """rtol 1e-4 (the specs' value): the final height within 2 µm, body pitch and wing angles within 0.005°
    of a run at rtol 1e-9; a 100x looser tolerance does not, so the check can fail."""
    s = simulate(P, 1.0, method="RK45", rtol=1e-4)
    assert s.status == reference.status == "ok"
    assert abs(s.q[-1, 2] - reference.q[-1, 2]) < 2e-6
    assert np.degrees(np.abs(s.q[-1, 3:] - reference.q[-1, 3:]).max()) < 5e-3
    loose = simulate(P, 1.0, method="RK45", rtol=1e-2)
    assert abs(loose.q[-1, 2] - reference.q[-1, 2]) > 2e-6 or \
        np.degrees(np.abs(loose.q[-1, 3:] - reference.q[-1, 3:]).max()) > 5e-3


def test_tip_over_event_located_on_the_dense_output():
    Q = RobotParams(actuator_amplitude=0.0, fluid_density=0.0, buoyancy_height=0.0)
    q0, qd0 = initial_state(pitch=np.radians(80))
    qd0[4] = 20.0
    a = simulate(Q, 0.5, q0=q0, qd0=qd0, method="RK45", fluid=False)
    b = simulate(Q, 0.5, q0=q0, qd0=qd0, method="RK45", fluid=False, compiled=False)
    assert a.status == b.status == "tipped-over"
    assert a.t[-1] == pytest.approx(b.t[-1], rel=1e-8)
    assert abs(a.q[-1, 4]) == pytest.approx(np.radians(85), abs=1e-9)
