"""D(q), dD/dq, Christoffel C and g(q) of the Text S5 model: invariants and a second (symbolic) route."""
import numpy as np
import pytest

from beerepro.physics.dynamics import RobotParams
from beerepro.physics.dynamics.inertia import (christoffel_matrix, christoffel_matrix_as_printed, coriolis_vector,
                                               gravity_vector, mass_matrix, mass_matrix_and_derivatives)
from beerepro.physics.dynamics.kinematics import Frames, body_rotation, euler_from_rotation

from .oracle import potential_energy

RNG = np.random.default_rng(20170906)
STATES = [RNG.uniform(-1.2, 1.2, 10) for _ in range(4)]
PARAMS = [RobotParams(), RobotParams(wing_added_mass=1.0), RobotParams(fluid_density=1.2)]


@pytest.mark.parametrize("P", PARAMS)
def test_D_symmetric_positive_definite(P):
    for q in STATES:
        D = mass_matrix(q, P)[0]
        assert np.allclose(D, D.T, rtol=0, atol=1e-12 * np.abs(D).max())
        ev = np.linalg.eigvalsh(0.5 * (D + D.T))
        assert ev.min() > 0
        # the translational block is the total (body + wings + added) mass along each body axis
        assert np.trace(D[:3, :3]) > 3 * P.total_mass


def test_D_independent_of_position_and_rotational_block_of_yaw():
    P = RobotParams(wing_added_mass=1.0)
    q = STATES[0].copy()
    D0 = mass_matrix(q, P)[0]
    q2 = q.copy()
    q2[:3] += [0.3, -1.0, 2.0]
    assert np.allclose(mass_matrix(q2, P)[0], D0, rtol=1e-12, atol=1e-22)
    q2[5] += 0.7  # yaw turns the world-frame translation rows but not the rotational/wing block
    assert np.allclose(mass_matrix(q2, P)[0][3:, 3:], D0[3:, 3:], rtol=1e-12, atol=1e-22)
    assert not np.allclose(mass_matrix(q2, P)[0][:3, 3:], D0[:3, 3:], rtol=1e-6, atol=0)


@pytest.mark.parametrize("P", PARAMS[:2])
def test_complex_step_derivative_matches_finite_differences(P):
    q = STATES[1]
    _, dD = mass_matrix_and_derivatives(q, P)
    h = 1e-6
    for k in range(10):
        e = np.zeros(10)
        e[k] = h
        fd = (mass_matrix(q + e, P)[0] - mass_matrix(q - e, P)[0]) / (2 * h)
        scale = np.abs(mass_matrix(q, P)[0]).max()
        assert np.abs(fd - dD[k]).max() < 1e-7 * scale


@pytest.mark.parametrize("P", PARAMS[:2])
def test_Ddot_minus_2C_is_skew_symmetric(P):
    for q in STATES:
        qd = RNG.normal(0, 3, 10)
        _, dD = mass_matrix_and_derivatives(q, P)
        C = christoffel_matrix(dD, qd)
        Ddot = np.einsum("i,ikj->kj", qd, dD)
        N = Ddot - 2 * C
        assert np.abs(N + N.T).max() < 1e-12 * np.abs(Ddot).max()
        assert np.allclose(C @ qd, coriolis_vector(dD, qd), rtol=1e-12, atol=1e-25)


def test_printed_eq12_breaks_skew_symmetry():
    """The misprint recorded as an erratum: eq. 12's first term differentiates by q_j, not q_i."""
    P = RobotParams()
    q, qd = STATES[2], RNG.normal(0, 3, 10)
    _, dD = mass_matrix_and_derivatives(q, P)
    Ddot = np.einsum("i,ikj->kj", qd, dD)
    N = Ddot - 2 * christoffel_matrix_as_printed(dD, qd)
    assert np.abs(N + N.T).max() > 1e-3 * np.abs(Ddot).max()


@pytest.mark.slow
def test_symbolic_route_agrees():
    pytest.importorskip("sympy")
    from .symbolic_reference import build_jacobians, mass_matrix_symbolic

    P = RobotParams(fluid_density=1000.0)
    jac = build_jacobians(P)
    for q in STATES[:3]:
        Dn = mass_matrix(q, P)[0]
        Ds = mass_matrix_symbolic(jac, q, P)
        assert np.abs(Dn - Ds).max() < 1e-12 * np.abs(Dn).max()
        # and the symbolic Jacobians give the same Christoffel derivatives
        _, dD = mass_matrix_and_derivatives(q, P)
        h = 1e-6
        e = np.zeros(10)
        e[4] = h
        fd = (mass_matrix_symbolic(jac, q + e, P) - mass_matrix_symbolic(jac, q - e, P)) / (2 * h)
        assert np.abs(fd - dD[4]).max() < 1e-7 * np.abs(Dn).max()


def test_gravity_vector_is_gradient_of_potential():
    P = RobotParams()  # water: buoyancy at the centre of buoyancy included
    for q in STATES[:2]:
        g = gravity_vector(q, P)[0]
        springs = np.zeros(10)
        springs[[6, 8]] = P.transmission_stiffness * q[[6, 8]]
        springs[[7, 9]] = P.hinge_stiffness * q[[7, 9]]
        h = 1e-6
        fd = np.array([(potential_energy(q + h * e, P)[0] - potential_energy(q - h * e, P)[0]) / (2 * h)
                       for e in np.eye(10)])
        assert np.allclose(g + springs, fd, rtol=1e-6, atol=1e-14)


def test_upright_gravity_hand_values():
    """Upright at rest: g_z = (m - rho V) g and no torque; tilted, buoyancy above the COM rights the robot."""
    P = RobotParams()
    g = gravity_vector(np.zeros(10), P)[0]
    assert g[2] == pytest.approx((P.total_mass - P.fluid_density * P.displaced_volume) * P.gravity, rel=1e-12)
    assert np.allclose(g[3:6], 0, atol=1e-15)
    q = np.zeros(10)
    q[4] = 0.1  # pitch
    g = gravity_vector(q, P)[0]
    # generalised pitch "force" = dP/dtheta; buoyancy alone would give +rho g V l sin(theta) (restoring)
    # the wings' weight (above the COM) gives -2 m_w g (h sin + ...) (destabilising); check the sum by hand
    # buoyancy at l above the COM: +rho g V l sin(theta) (restoring); the wings' COMs, (h - z_cm) above the
    # COM: -2 m_w g (h - z_cm) sin(theta) (destabilising)
    mw, h = P.wing_mass, P.pivot_height
    expect = (P.fluid_density * P.displaced_volume * P.buoyancy_height
              - 2 * mw * (h - P.wing_cm_chord)) * P.gravity * np.sin(0.1)
    assert g[4] == pytest.approx(expect, rel=1e-9)
    assert g[4] > 0


def test_euler_round_trip_and_frame_axes():
    for q in STATES:
        R = body_rotation(q[3], q[4], q[5])
        phi, th, psi = euler_from_rotation(R)
        if abs(q[4]) < np.pi / 2:
            assert np.allclose([phi, th, psi], q[3:6])
        fr = Frames(q[None], RobotParams())
        for R in (fr.Rb[0], fr.Rr[0], fr.Rl[0]):
            assert np.allclose(R @ R.T, np.eye(3), atol=1e-14)
            assert np.linalg.det(R) == pytest.approx(1.0)
