"""The stiff integrator ROS34PW2 (kernel_rosw.py): its coefficients' order, its accuracy on both models,
its tip-over event and its failure as data."""
import numpy as np
import pytest
from scipy.linalg import expm

from beerepro.physics.dynamics import RobotParams, kernels, simulate
from beerepro.physics.dynamics.kernel_rosw import ros34pw2
from beerepro.physics.dynamics.simulate import initial_state

A, C, M, E, P_DENSE, ALPHA, GAMMA, _ = ros34pw2()


def _step(f, W_jac, t, y, h):
    """One ROS34PW2 step with the tables of ros34pw2() (transformed variables), any matrix W_jac for J."""
    W = np.eye(y.size) / (h * GAMMA) - W_jac
    U = np.zeros((4, y.size))
    for s in range(4):
        U[s] = np.linalg.solve(W, f(t + ALPHA[s] * h, y + A[s, :s] @ U[:s]) + C[s, :s] @ U[:s] / h)
    return y + M @ U, U


def _dense(y, U, x):
    return y + (P_DENSE @ (x ** np.arange(1, P_DENSE.shape[1] + 1))) @ U


def _orders(errors):
    e = np.asarray(errors)
    return np.log2(e[:-1] / e[1:])


def _solve(f, jac, y0, T, N, at=None):
    y, t, h = y0.copy(), 0.0, T / N
    mid = None
    for k in range(N):
        y_new, U = _step(f, jac(t, y), t, y, h)
        if at is not None and t <= at < t + h:
            mid = _dense(y, U, (at - t) / h)
        y, t = y_new, t + h
    return y, mid


def test_linear_stiff_problem_converges_with_order_three():
    """y' = L y with eigenvalues -1, -2 and -1e4 (stiff), exact solution expm(L t) y0, steps h >> 1e-4: global
    order 3 with the exact Jacobian, and with only its stiff part (the W-method property this integrator relies
    on when it keeps a Jacobian over many steps)."""
    rng = np.random.default_rng(3)
    Q = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    L = Q @ np.diag([-1.0, -2.0, -1e4]) @ Q.T
    stiff_part = Q @ np.diag([0.0, 0.0, -1e4]) @ Q.T
    y0 = np.array([1.0, -0.5, 0.25])
    exact = expm(L * 1.0) @ y0
    for Wj in (L, stiff_part):
        err = [np.abs(_solve(lambda t, y: L @ y, lambda t, y: Wj, y0, 1.0, N)[0] - exact).max()
               for N in (10, 20, 40, 80)]
        assert np.all(_orders(err) > 2.8), err


def test_nonautonomous_nonlinear_order_three_with_any_jacobian_and_dense_output():
    """A non-autonomous nonlinear problem (no ∂f/∂t is used): order 3 with J = 0 and with an unrelated matrix,
    and the dense output between steps is third-order as well."""
    from scipy.integrate import solve_ivp

    def f(t, y):
        return np.array([-y[0] ** 2 * np.cos(t) + t, y[0] - y[1] * np.sin(3 * t)])

    y0 = np.array([1.0, 0.5])
    at = 0.9 - 1 / 320  # inside a step for every N below
    ref = solve_ivp(f, (0, 1.0), y0, rtol=1e-13, atol=1e-14, method="DOP853", dense_output=True)
    for Wj in (np.zeros((2, 2)), np.array([[3.0, -1.0], [2.0, 0.5]])):
        end, mid = [], []
        for N in (20, 40, 80, 160):
            y, ym = _solve(f, lambda t, y: Wj, y0, 1.0, N, at=at)
            end.append(np.abs(y - ref.y[:, -1]).max())
            mid.append(np.abs(ym - ref.sol(at)).max())
        assert np.all(np.abs(_orders(end) - 3) < 0.3), end
        assert np.all(_orders(mid) > 2.7), mid


def test_tables_are_consistent():
    assert np.allclose(P_DENSE.sum(axis=1), M)           # the dense output ends at the step's solution
    assert np.allclose(ALPHA, [0.0, 0.87173304301691801, 0.7315799577888523, 1.0])


# ----------------------------------------------------------------------------- on the Text S5 model

MODELS = {"paper": 0.0, "added-mass": 1.0}


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_final_state_agrees_with_a_tight_reference(model):
    """Both models at 9 Hz over 0.2 s: ROS34PW2 at rtol 1e-4 against compiled RK45 at rtol 1e-10: height within
    5 µm and every angle within 0.01°; the same run at rtol 1e-1 misses that (so the check can fail)."""
    P = RobotParams(frequency=9.0, wing_added_mass=MODELS[model], hinge_stop=np.radians(70))
    ref = simulate(P, 0.2, method="RK45", rtol=1e-10, atol=1e-13)
    s = simulate(P, 0.2, method="ROS34PW2", rtol=1e-4)
    assert s.status == ref.status == "ok"
    assert np.array_equal(s.t, ref.t)
    assert abs(s.q[-1, 2] - ref.q[-1, 2]) < 5e-6
    assert np.degrees(np.abs(s.q[-1, 3:] - ref.q[-1, 3:]).max()) < 1e-2
    # the whole sampled trajectory, not just its end
    assert np.degrees(np.abs(s.q[:, 3:] - ref.q[:, 3:]).max()) < 2e-2
    loose = simulate(P, 0.2, method="ROS34PW2", rtol=1e-1)
    assert abs(loose.q[-1, 2] - ref.q[-1, 2]) > 5e-6 or np.degrees(np.abs(loose.q[-1, 3:] - ref.q[-1, 3:]).max()) > 1e-2


@pytest.mark.slow
@pytest.mark.parametrize("clamp", [False, True])
def test_rate_is_the_time_derivative_of_the_right_hand_side(clamp):
    """rhs_and_rate: its first part is rhs to the bit, its second ∂f/∂t at fixed state (central difference)."""
    from beerepro.physics.dynamics.kernel_loads import rhs_and_rate

    P = RobotParams(frequency=9.0, wing_added_mass=0.0, hinge_stop=np.radians(70))
    c, rs, chords, M6 = kernels.pack(P, clamp_body=clamp)
    rng = np.random.default_rng(5)
    for _ in range(3):
        y = np.concatenate([rng.uniform(-0.5, 0.5, 10), rng.normal(0, 2, 10)])
        t = rng.uniform(0, 0.2)
        f, ft = rhs_and_rate(t, y, c, rs, chords, M6, True)
        assert np.array_equal(f, kernels.rhs(t, y, c, rs, chords, M6))
        dt = 1e-6
        fd = (kernels.rhs(t + dt, y, c, rs, chords, M6) - kernels.rhs(t - dt, y, c, rs, chords, M6)) / (2 * dt)
        assert np.abs(ft).max() > 1.0                      # the drive does move the stroke accelerations
        assert np.allclose(ft, fd, rtol=1e-5, atol=1e-6 * np.abs(fd).max())
        assert np.array_equal(rhs_and_rate(t, y, c, rs, chords, M6, False)[1], np.zeros(20))


@pytest.mark.slow
def test_the_drive_rate_keeps_the_stiff_hinge_from_limiting_the_step():
    """Without ∂f/∂t in the stages (a W-method with a zero time column, as before), the light hinge of the paper's
    model held ROS34PW2 to steps of ~0.2 ms at rtol 1e-2 (9,570 right-hand sides for 0.3 s at 9 Hz); with it the
    run takes about a third of those.  The run must stay well under the old count and still be accurate."""
    P = RobotParams(frequency=9.0, wing_added_mass=0.0, hinge_stop=np.radians(70))
    s = simulate(P, 0.3, method="ROS34PW2", rtol=1e-2)
    ref = simulate(P, 0.3, method="RK45", rtol=1e-10, atol=1e-13)
    assert s.nfev < 0.5 * 9570
    assert abs(s.q[-1, 2] - ref.q[-1, 2]) < 5e-5 and np.degrees(np.abs(s.q[-1, 3:] - ref.q[-1, 3:]).max()) < 0.2


def test_tip_over_event_at_the_time_rk45_finds():
    Q = RobotParams(actuator_amplitude=0.0, fluid_density=0.0, buoyancy_height=0.0)
    q0, qd0 = initial_state(pitch=np.radians(80))
    qd0[4] = 20.0
    a = simulate(Q, 0.5, q0=q0, qd0=qd0, method="ROS34PW2", rtol=1e-8, fluid=False)
    b = simulate(Q, 0.5, q0=q0, qd0=qd0, method="RK45", rtol=1e-8, fluid=False)
    assert a.status == b.status == "tipped-over"
    assert a.t[-1] == pytest.approx(b.t[-1], rel=1e-5)
    assert abs(a.q[-1, 4]) == pytest.approx(np.radians(85), abs=1e-9)
    assert a.t[-2] < a.t[-1] and np.all(np.abs(a.q[:-1, 4]) < np.radians(85))


def test_a_failed_run_is_data_not_an_exception(monkeypatch):
    """A model whose mass matrix is not positive definite (negative body mass and inertia) gives NaN
    accelerations: the run ends as solver-failed with the finite rows before the failure."""
    orig = kernels.pack

    def broken(*a, **k):
        c, rs, chords, M6 = orig(*a, **k)
        c = c.copy()
        c[kernels.K_MT0:kernels.K_MT2 + 1] *= -1
        c[kernels.K_IB0:kernels.K_IB2 + 1] *= -1
        return c, rs, chords, -M6

    monkeypatch.setattr(kernels, "pack", broken)
    s = simulate(RobotParams(frequency=9.0), 0.1, method="ROS34PW2")
    assert s.status == "solver-failed"
    assert s.t.size >= 1 and np.all(np.isfinite(s.q)) and s.t_end < 0.1


def test_numpy_backend_is_refused():
    with pytest.raises(ValueError, match="ROS34PW2"):
        simulate(RobotParams(), 0.01, method="ROS34PW2", backend="numpy")


def test_both_methods_run_in_one_compiled_driver():
    """RK45 and ROS34PW2 are the same compiled loop (kernels.integrate), one signature for both methods."""
    P = RobotParams(frequency=9.0, wing_added_mass=1.0, strips=4)
    a = simulate(P, 0.02, method="RK45", rtol=1e-4)
    b = simulate(P, 0.02, method="ROS34PW2", rtol=1e-4)
    assert a.status == b.status == "ok" and a.t.size == b.t.size
    assert np.abs(a.q[-1] - b.q[-1]).max() < 1e-3 * np.abs(a.q[-1]).max()
    if kernels.available():
        assert len(kernels.integrate.signatures) == 1
