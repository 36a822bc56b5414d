"""The compiled kernels' elementary rotation is the one of beerepro.physics.rotations (the same source, compiled)."""
import numpy as np
import pytest

from beerepro.physics import rotations
from beerepro.physics.dynamics import kernel_core, kernels


def test_the_kernels_compile_the_one_rotation():
    assert getattr(kernel_core._fill_rotation, "py_func", kernel_core._fill_rotation) is rotations.fill_rotation


@pytest.mark.slow
@pytest.mark.parametrize("axis,ref", [(0, rotations.rot_x), (1, rotations.rot_y), (2, rotations.rot_z)])
@pytest.mark.parametrize("a", [0.0, 0.3, -1.2, np.pi])
def test_kernel_rotation_agrees_with_rotations(axis, ref, a):
    R = np.full((3, 3), np.nan)
    kernels._rot_into(a, axis, R)
    assert np.array_equal(R, ref(a))
    # and is a rotation about that axis: orthogonal, det 1, the axis fixed, the angle a
    assert np.allclose(R @ R.T, np.eye(3), atol=1e-15) and np.linalg.det(R) == pytest.approx(1.0)
    assert np.array_equal(R[:, axis], np.eye(3)[axis])
    assert np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1)) == pytest.approx(abs(np.angle(np.exp(1j * a))), abs=1e-7)
