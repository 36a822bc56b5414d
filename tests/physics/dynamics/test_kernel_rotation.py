"""The compiled kernels' scalar elementary rotation is the one of beerepro.physics.rotations."""
import numpy as np
import pytest

from beerepro.physics import rotations
from beerepro.physics.dynamics import kernels

ROT = getattr(kernels._rot, "py_func", kernels._rot)  # the kernel's source, without paying numba's compile


@pytest.mark.slow
@pytest.mark.parametrize("axis,ref", [(0, rotations.rot_x), (1, rotations.rot_y), (2, rotations.rot_z)])
@pytest.mark.parametrize("a", [0.0, 0.3, -1.2, np.pi, 2.5 + 1e-20j])
def test_kernel_rotation_agrees_with_rotations(axis, ref, a):
    dt = np.complex128 if isinstance(a, complex) else np.float64
    R = ROT(a, axis, dt)
    assert R.dtype == dt
    np.testing.assert_allclose(R, ref(a), rtol=0, atol=1e-15)
    if dt is np.complex128:  # the complex step survives: same derivative as rotations' complex route
        assert np.allclose(R.imag, ref(a).imag, atol=1e-35, rtol=1e-12)
