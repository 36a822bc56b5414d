"""The first compile of the kernels on a machine says what it compiles and how far along it is (issue 24,
item 23): a line when it starts, a line per interval with the functions done out of those the modules
define, and the total time."""
from __future__ import annotations

import importlib.util
import io
import sys

import pytest

from beerepro.physics import _numba

SOURCE = '''
from numba import njit


@njit(cache=False)
def inner(x):
    return 2.0 * x


@njit(cache=False)
def outer(x):
    return inner(x) + 1.0
'''


@pytest.mark.skipif(not _numba.available(), reason="numba is not installed")
def test_the_compile_is_counted_function_by_function(tmp_path):
    path = tmp_path / "tiny_kernels_for_progress.py"
    path.write_text(SOURCE)
    spec = importlib.util.spec_from_file_location("tiny_kernels_for_progress", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    try:
        spec.loader.exec_module(mod)
        out = io.StringIO()
        with _numba.compile_progress("tiny kernels", (mod,), every=0.01, stream=out):
            assert mod.outer(1.0) == 3.0  # compiles outer and, inside it, inner
        lines = out.getvalue().splitlines()
    finally:
        sys.modules.pop(spec.name, None)
    assert lines[0].startswith("tiny kernels: compiling, 2 functions defined")
    assert lines[-1].startswith("tiny kernels: compiled 2 functions in ")
    beats = [ln for ln in lines[1:-1] if "functions compiled" in ln]
    assert all(" of the 2 functions compiled" in ln for ln in beats)
