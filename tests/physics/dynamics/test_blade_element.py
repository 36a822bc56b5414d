"""Blade-element strip forces (eqs. 32-42) against closed forms for a fixed body and a simple stroke."""
import numpy as np
import pytest

from beerepro.physics.dynamics import Planform, RobotParams
from beerepro.physics.dynamics import blade_element as be
from beerepro.physics.dynamics.kinematics import Frames

from . import oracle

TRI = Planform((0.0, 1.0), (2.0, 0.0))  # chord 2 c_mean at the root, closing linearly at the tip


def tri_moment(P, k):
    """Closed form of the integral of r^k c(r) dr over the triangular planform (c = 2 c_mean (1 - s/R))."""
    a, R, c = P.root_offset, P.wing_length, P.mean_chord
    # r = a + s, c(s) = 2c (1 - s/R); integrate exactly with numpy's polynomial tools
    s = np.polynomial.Polynomial([a, 1.0]) ** k * np.polynomial.Polynomial([2 * c, -2 * c / R])
    S = s.integ()
    return S(R) - S(0.0)


def loads_at(P, q, qd):
    fr = Frames(np.asarray(q, float)[None], P)
    return be.wing_loads(fr, np.asarray(qd, float), P)


@pytest.mark.parametrize("beta_deg", [0.0, -30.0, -60.0])
def test_strip_sum_matches_closed_form(beta_deg):
    P = RobotParams(planform=TRI, strips=400, fluid_density=1000.0)
    w = 20.0  # rad/s stroke rate of the right wing, body fixed
    q = np.zeros(10)
    q[7] = np.radians(beta_deg)
    qd = np.zeros(10)
    qd[6] = w
    L = loads_at(P, q, qd)
    aoa = np.radians(90.0 + beta_deg)
    cl, cd = oracle.coefficients(aoa, P)
    I2 = tri_moment(P, 2)
    F = L.force[0].sum(axis=0)
    # leading edge of the right wing (along +y) moves along -x for a positive stroke rate
    assert F[0] == pytest.approx(0.5 * P.fluid_density * cd * w ** 2 * I2, rel=2e-5)       # drag opposes motion
    assert F[2] == pytest.approx(0.5 * P.fluid_density * cl * w ** 2 * I2, rel=2e-5, abs=1e-15)  # lift up
    assert abs(F[1]) < 1e-12 * abs(F[0])
    assert np.all(L.force[1] == 0)  # the left wing does not move
    assert np.allclose(L.aoa[0], aoa)


def test_stroke_torque_closed_form_vertical_wing():
    P = RobotParams(planform=TRI, strips=400)
    w = 15.0
    qd = np.zeros(10)
    qd[6] = w
    L = loads_at(P, np.zeros(10), qd)
    cd = P.drag_coefficient_max  # AoA = 90 deg
    expect = -0.5 * P.fluid_density * cd * w ** 2 * tri_moment(P, 3)
    assert L.tau[6] == pytest.approx(expect, rel=2e-5)
    # the same force pushes the body: generalised x force = total drag
    assert L.tau[0] == pytest.approx(L.force[0, :, 0].sum(), rel=1e-12)


def test_no_speed_no_force_and_finite():
    P = RobotParams()
    L = loads_at(P, np.zeros(10), np.zeros(10))
    assert np.all(L.force == 0) and np.all(np.isfinite(L.tau)) and np.all(L.tau == 0)


def test_generalised_force_is_the_jacobian_projection_of_the_strip_forces():
    """Eq. 40 strip by strip: tau = sum_i J(x_cp,i)^T f_i with the Jacobians of kinematics.Frames
    (an independent route from the kernel's summed moments), and each strip's own force law (eqs. 34-39)."""
    from beerepro.physics.dynamics.kinematics import MASK_LEFT, MASK_RIGHT

    P = RobotParams(strips=12)
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = rng.uniform(-0.8, 0.8, 10)
        qd = rng.normal(0, 5, 10)
        fr = Frames(q[None], P)
        L = be.wing_loads(fr, qd, P)
        tau = np.zeros(10)
        for w, mask in enumerate((MASK_RIGHT, MASK_LEFT)):
            J = fr.point_jacobian(L.cop[w][None], mask)[0]             # (N, 3, 10)
            tau += np.einsum("nij,ni->j", J, L.force[w])
            # the strip force law, from the printed coefficients: |f| = q_dyn sqrt(C_L^2 + C_D^2)
            cl, cd = oracle.coefficients(L.aoa[w], P)
            st = be.strips(P)
            qdyn = 0.5 * P.fluid_density * L.speed[w] ** 2 * st.chord * st.dr
            assert np.allclose(np.linalg.norm(L.force[w], axis=1), qdyn * np.hypot(cl, cd), rtol=1e-10)
        assert np.allclose(L.tau, tau, rtol=1e-10, atol=1e-18)


def test_body_motion_enters_strip_velocity():
    """A body translating along +x with wings still: every strip sees the same relative wind."""
    P = RobotParams(planform=TRI, strips=200)
    qd = np.zeros(10)
    qd[0] = 0.1
    L = loads_at(P, np.zeros(10), qd)
    assert np.allclose(L.speed, 0.1)
    area = P.wing_length * P.mean_chord
    F = L.force.sum(axis=(0, 1))
    assert F[0] == pytest.approx(-2 * 0.5 * P.fluid_density * P.drag_coefficient_max * 0.01 * area, rel=1e-4)


def test_torque_about_com_matches_body_rotation_forces():
    P = RobotParams()
    rng = np.random.default_rng(5)
    q, qd = rng.uniform(-0.5, 0.5, 10), rng.normal(0, 4, 10)
    fr = Frames(q[None], P)
    L = be.wing_loads(fr, qd, P)
    G = be.torque_about_com(L, q[:3])
    # eq. 40 projects the same forces: the Euler-angle components are a_j . Gamma (eq. 42)
    for j in (3, 4, 5):
        assert L.tau[j] == pytest.approx(fr.A[0, j] @ G, rel=1e-9, abs=1e-18)


def test_centre_of_pressure_eq41():
    """The model's eq. 41 (kernels.cop_fraction) at its limits and midpoint, and against the printed formula."""
    from beerepro.physics.dynamics import kernels

    assert kernels.cop_fraction(np.pi / 4, 5.0) == pytest.approx(0.375)
    assert kernels.cop_fraction(0.0, 50.0) == pytest.approx(0.25)
    assert kernels.cop_fraction(np.pi / 2, 50.0) == pytest.approx(0.5)
    aoa = np.linspace(0.0, np.pi / 2, 7)
    assert np.allclose([kernels.cop_fraction(a, 3.0) for a in aoa], oracle.cop_fraction(aoa, 3.0), rtol=1e-14)


@pytest.mark.parametrize("aoa_deg", [0.0, 10.0, 45.0, 60.0, 90.0])
def test_force_coefficients_are_eqs_34_35(aoa_deg):
    """kernels.force_coefficients, trigonometry-free, against eqs. 34-35 as printed: a unit relative velocity at
    angle of attack α to the chord in the plane of normal n and chord h gives |lift (n - (n.v̂) v̂)| = C_L0 sin 2α,
    the lift vector normal to v̂, and C_D of eq. 35 (both signs of the normal component)."""
    from beerepro.physics.dynamics import kernels

    P = RobotParams()
    a = np.radians(aoa_deg)
    cl, cd = oracle.coefficients(a, P)
    n, h = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, -1.0])
    for sign in (1.0, -1.0):
        v = np.cos(a) * h + sign * np.sin(a) * n
        nv, cv = v @ n, v @ h
        lift, cd_k = kernels.force_coefficients(nv, cv, P.lift_coefficient, P.drag_coefficient_min,
                                                P.drag_coefficient_max)
        L = lift * (n - nv * v)
        assert np.linalg.norm(L) == pytest.approx(cl, rel=1e-12, abs=1e-15)
        assert abs(L @ v) < 1e-15
        assert cd_k == pytest.approx(cd, rel=1e-12)
        # the lift pushes the plate away from the side the flow comes from: opposite to the normal component
        assert L @ n * sign <= 1e-15


@pytest.mark.parametrize("span,chord,msg", [
    ((0.0, 0.5, 1.0), (1.0, 1.0, 0.5), "does not close"),
    ((0.0, 0.7, 0.6, 1.0), (1.0, 1.0, 1.0, 0.0), "increase"),
    ((0.1, 1.0), (1.0, 0.0), "from 0"),
    ((0.0, 1.0), (-1.0, 0.0), ">= 0"),
])
def test_bad_planforms_rejected(span, chord, msg):
    with pytest.raises(ValueError, match=msg):
        Planform(span, chord).validate()
