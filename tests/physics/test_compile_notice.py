"""stderr says when numba compiles kernels on first use (and how far along it is), nothing once they are cached."""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

from beerepro.physics import _numba

pytestmark = pytest.mark.skipif(not _numba.available(), reason="numba is not installed")

SNIPPET = """
from beerepro.physics.stability import eq62
from beerepro import api
r = api.show("fig-s12")
p = r.analysis.build_params(r.params)
print(eq62.window_amplitude(eq62.stack([p.at(5.0)]), 0.5)[2][0])
"""


@pytest.mark.slow
def test_eq62_kernels_say_once_that_they_compile(tmp_path):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"), MPLBACKEND="Agg")
    runs = [subprocess.run([sys.executable, "-c", SNIPPET], env=env, capture_output=True, text=True, timeout=600)
            for _ in range(2)]
    assert all(r.returncode == 0 for r in runs), runs[0].stderr[-2000:]
    assert runs[0].stderr.count("eq. 62 kernels: compiling") == 1
    assert "eq. 62 kernels: compiled 5 functions in " in runs[0].stderr
    assert "compiling" not in runs[1].stderr  # loaded from the cache this time
    assert runs[0].stdout == runs[1].stdout  # and the compiled copy computes the same bits


def test_text_s5_kernels_say_when_they_compile(monkeypatch, capsys):
    from beerepro.physics.dynamics import kernels

    monkeypatch.setattr(kernels, "_WARM", False)
    monkeypatch.setattr(kernels, "_needs_compile", lambda: True)
    kernels.warm()
    assert "Text S5 kernels: compiling" in capsys.readouterr().err
    monkeypatch.setattr(kernels, "_needs_compile", lambda: False)
    monkeypatch.setattr(kernels, "_WARM", False)
    kernels.warm()
    assert "compiling" not in capsys.readouterr().err
