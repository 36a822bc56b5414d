"""The kernels (the one definition the integrator uses) against the independent numpy derivation of D and C q̇.

inertia.py builds D(q) from explicit point Jacobians and C q̇ by the complex step of D and of the
kinetic energy; the kernels use body twists and the analytic Kirchhoff form.  Same loads (both call
the kernels' loads), so this compares the inertia terms only.
"""
import numpy as np
import pytest

from beerepro.physics.dynamics import RobotParams, kernels
from beerepro.physics.dynamics.inertia import gravity_vector, mass_matrix, mass_matrix_and_coriolis
from beerepro.physics.dynamics.simulate import Model

CASES = [(RobotParams(wing_added_mass=1.0, strips=5), False), (RobotParams(strips=5), False),
         (RobotParams(fluid_density=1.2, frequency=265.0, actuator_asymmetry=0.1, strips=5), True),
         (RobotParams(wing_added_mass=1.0, strips=5, hinge_stop=0.3), False)]


@pytest.mark.parametrize("P,clamp", CASES)
def test_kernel_rhs_equals_reference_route(P, clamp):
    ref = Model(P, clamp_body=clamp, backend="numpy")
    nb = Model(P, clamp_body=clamp)
    assert nb.backend != "numpy"
    rng = np.random.default_rng(11)
    for _ in range(3):
        y = np.concatenate([rng.uniform(-1, 1, 10), rng.normal(0, 4, 10)])
        t = float(rng.uniform(0, 0.1))
        a, b = ref.rhs(t, y), nb.rhs(t, y)
        assert np.abs(a - b).max() < 1e-10 * np.abs(a).max()


@pytest.mark.slow
@pytest.mark.parametrize("P,clamp", CASES[:2])
def test_analytic_mass_matrix_coriolis_and_gravity(P, clamp):
    c, rs, chords, M6 = kernels.pack(P)
    rng = np.random.default_rng(4)
    for _ in range(3):
        q, qd = rng.uniform(-1, 1, 10), rng.normal(0, 4, 10)
        D, h = kernels.mass_matrix_and_bias(q, qd, c, M6)
        D_ref, h_ref = mass_matrix_and_coriolis(q, qd, P)
        assert np.allclose(D, mass_matrix(q, P)[0], rtol=1e-12, atol=1e-12 * np.abs(D_ref).max())
        assert np.allclose(D, D.T, rtol=0, atol=1e-14 * np.abs(D).max())
        assert np.allclose(h, h_ref, rtol=1e-9, atol=1e-11 * np.abs(h_ref).max())
        g_ref = gravity_vector(q, P)[0]
        assert np.allclose(kernels.gravity(q, c), g_ref, rtol=1e-12, atol=1e-12 * np.abs(g_ref).max())


def test_coriolis_is_quadratic_in_the_velocities():
    P = RobotParams(wing_added_mass=1.0, strips=5)
    c, rs, chords, M6 = kernels.pack(P)
    rng = np.random.default_rng(2)
    q, qd = rng.uniform(-1, 1, 10), rng.normal(0, 4, 10)
    h1 = kernels.mass_matrix_and_bias(q, qd, c, M6)[1]
    h3 = kernels.mass_matrix_and_bias(q, 3 * qd, c, M6)[1]
    assert np.allclose(h3, 9 * h1, rtol=1e-12, atol=1e-18)
    assert np.abs(h1).max() > 0


def test_kernel_cache_is_keyed_by_every_kernel_source(tmp_path, monkeypatch):
    """numba tracks no cross-file dependency: editing any kernel file must move the whole group's cache."""
    from beerepro.physics import _numba

    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    (tmp_path / "a.py").write_text("x = 1\n")
    (tmp_path / "b.py").write_text("y = 2\n")
    anchor = str(tmp_path / "a.py")
    d1 = _numba.cache_dir(anchor, ("a.py", "b.py"))
    assert d1 == _numba.cache_dir(anchor, ("a.py", "b.py"))
    (tmp_path / "b.py").write_text("y = 3\n")
    d2 = _numba.cache_dir(anchor, ("a.py", "b.py"))
    assert d2 != d1 and d2.startswith(str(tmp_path))
    assert not _numba.cached(d2, "a.f-")
    (tmp_path / "__pycache__" / d2.rsplit("/", 1)[1] / "sub").mkdir(parents=True)
    (tmp_path / "__pycache__" / d2.rsplit("/", 1)[1] / "sub" / "a.f-3.py311.nbi").write_text("")
    assert _numba.cached(d2, "a.f-")
