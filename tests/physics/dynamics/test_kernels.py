"""The numba kernels compute the same right-hand side as the numpy reference route.

The kernels' source is checked with numba's JIT disabled (in a subprocess), so the suite does not
pay numba's compile time; `make bench` runs the compiled kernels and compares their trajectory with
the numpy route.
"""
import json
import os
import subprocess
import sys

import pytest

pytest.importorskip("numba")

SCRIPT = r"""
import json, numpy as np
from beerepro.physics.dynamics import RobotParams
from beerepro.physics.dynamics.simulate import Model
out = []
cases = [(RobotParams(wing_added_mass=1.0, strips=5), False), (RobotParams(strips=5), False),
         (RobotParams(fluid_density=1.2, frequency=265.0, actuator_asymmetry=0.1, strips=5), True)]
rng = np.random.default_rng(11)
for P, clamp in cases:
    ref = Model(P, clamp_body=clamp, backend="numpy")
    nb = Model(P, clamp_body=clamp, backend="numba")
    assert nb.backend == "numba"
    for _ in range(3):
        y = np.concatenate([rng.uniform(-1, 1, 10), rng.normal(0, 4, 10)])
        t = float(rng.uniform(0, 0.1))
        a, b = ref.rhs(t, y), nb.rhs(t, y)
        out.append(float(np.abs(a - b).max() / np.abs(a).max()))
print(json.dumps(out))
"""


def test_numba_kernel_source_equals_numpy_rhs():
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    r = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    errs = json.loads(r.stdout.strip().splitlines()[-1])
    assert len(errs) == 9 and max(errs) < 1e-10
