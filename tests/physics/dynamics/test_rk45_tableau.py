"""The RK45 tableau kept between processes is scipy's to the bit, and a copy that is missing, damaged or
unwritable falls back to scipy without an error."""
from __future__ import annotations

import numpy as np
import pytest

from beerepro.physics.dynamics import kernel_rk45 as rk45


@pytest.fixture
def store(tmp_path, monkeypatch):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path))
    return tmp_path


def _same(a, b):
    return len(a) == len(b) and all(x.dtype == y.dtype and np.array_equal(x, y) for x, y in zip(a, b))


def test_stored_copy_is_scipys(store):
    first = rk45.tableau()                       # read from scipy, then kept
    assert list(store.glob("rk45-tableau-scipy-*.npz"))
    assert _same(first, rk45._scipy_tableau())
    assert _same(rk45.tableau(), first)          # read from the copy


def test_copy_is_what_is_read(store, monkeypatch):
    """The second call reads the kept file, not scipy: a planted copy is returned as stored."""
    rk45.tableau()
    path = rk45._stored_tableau_path()
    planted = [np.full_like(a, 7.0) for a in rk45._scipy_tableau()]
    np.savez(path, **dict(zip(rk45._TABLEAU_KEYS, planted)))
    assert _same(rk45.tableau(), planted)


def test_damaged_copy_falls_back(store):
    path = rk45._stored_tableau_path()
    with open(path, "wb") as fh:
        fh.write(b"not a zip")
    assert _same(rk45.tableau(), rk45._scipy_tableau())


def test_unwritable_store_falls_back(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(blocker / "below"))  # a folder under a file cannot exist
    assert _same(rk45.tableau(), rk45._scipy_tableau())
