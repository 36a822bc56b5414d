"""The take-off signals' moving average: the direct sum and the running sums it takes for long traces with
wide windows are the same average (centred, edges over the samples available)."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from beerepro.physics.takeoff import signals as sg


def _both(y, n, monkeypatch):
    monkeypatch.setattr(sg, "DIRECT_WORK", 1e18)
    direct = sg.moving_average(y, n)
    monkeypatch.setattr(sg, "DIRECT_WORK", 0.0)
    return direct, sg.moving_average(y, n)


def test_by_hand():
    y = np.array([1.0, 2.0, 3.0, 4.0, 5.0])
    # window 3, centred: edges average the two samples available
    assert sg.moving_average(y, 3) == pytest.approx([1.5, 2.0, 3.0, 4.0, 4.5])


@settings(max_examples=60, deadline=None)
@given(n_samples=st.integers(2, 3000), frac=st.floats(0.0, 1.0), offset=st.floats(-1e5, 1e5),
       seed=st.integers(0, 2**16))
def test_running_sums_equal_the_direct_sum(n_samples, frac, offset, seed):
    with pytest.MonkeyPatch.context() as mp:
        y = np.random.default_rng(seed).normal(size=n_samples) * 1e3 + offset
        n = max(2, int(round(frac * n_samples)))
        direct, running = _both(y, n, mp)
    assert running.shape == direct.shape == y.shape
    assert np.max(np.abs(running - direct)) <= 1e-12 * max(1.0, float(np.max(np.abs(y))))


def test_a_long_trace_with_a_wide_window_takes_the_running_sums(monkeypatch):
    calls = []
    real = np.convolve
    monkeypatch.setattr(np, "convolve", lambda *a, **k: calls.append(1) or real(*a, **k))
    y = np.zeros(200_000)
    sg.moving_average(y, 1000)  # 2e8 multiply-adds: past the direct sum's bound
    assert calls == []
    sg.moving_average(y[:1000], 10)
    assert calls  # a short one is still summed directly
