"""The in-process memo of eq. 62's solves: a lookup gives the bits a fresh solve gives, a caller cannot
change what is stored, it is bounded, and it can be switched off."""
from __future__ import annotations

import numpy as np
import pytest

from beerepro.physics.stability import eq62, factor_of_three as rd, memo


@pytest.fixture
def p():
    from beerepro import api
    r = api.show("fig-s12")
    return r.analysis.build_params(r.params)


@pytest.fixture(autouse=True)
def fresh_memo():
    memo.clear()
    yield
    memo.clear()


def _same(a, b) -> bool:
    return all(np.array_equal(x, y, equal_nan=True) for x, y in zip(a, b))


def test_a_lookup_is_the_solve_it_replaces(p):
    model = eq62.stack([p.at(f, **c) for f in (4.0, 9.0) for c in rd.box_corners(p)[:3]])
    with memo.disabled():
        ss0 = eq62.steady_state(model, n_steps=200, tol=1e-9)
        w0 = eq62.window_amplitude(model, 2.0, n_steps=200)
    assert memo.stats()["entries"] == 0  # nothing stored while off
    ss1 = eq62.steady_state(model, n_steps=200, tol=1e-9)
    ss2 = eq62.steady_state(model, n_steps=200, tol=1e-9)
    w1, w2 = eq62.window_amplitude(model, 2.0, n_steps=200), eq62.window_amplitude(model, 2.0, n_steps=200)
    assert memo.stats()["hits"] == 2 and memo.stats()["misses"] == 2
    for f in ("theta", "thetadot", "amplitude", "bias", "multipliers", "residual", "iterations", "status"):
        assert np.array_equal(getattr(ss0, f), getattr(ss1, f)) and np.array_equal(getattr(ss0, f), getattr(ss2, f)), f
    assert _same(w0, w1) and _same(w0, w2)


def test_the_key_is_every_input(p):
    base = eq62.stack([p.at(5.0)])
    eq62.window_amplitude(base, 2.0, n_steps=200)
    # another coefficient, another duration, another step count, other solver options: all solved afresh
    eq62.window_amplitude(eq62.stack([p.at(5.0, mean_chord=p.mean_chord * (1 + 1e-12))]), 2.0, n_steps=200)
    eq62.window_amplitude(base, 2.5, n_steps=200)
    eq62.window_amplitude(base, 2.0, n_steps=400)
    eq62.steady_state(base, n_steps=200, tol=1e-9)
    eq62.steady_state(base, n_steps=200, tol=1e-10)
    assert memo.stats()["misses"] == 6 and memo.stats()["hits"] == 0
    # the keyed fields are eq. 62's coefficients: a setting the solve never reads does not miss
    eq62.window_amplitude(eq62.stack([p.at(5.0, visible_change=0.07)]), 2.0, n_steps=200)
    assert memo.stats()["hits"] == 1


def test_a_caller_cannot_change_what_is_stored(p):
    model = eq62.stack([p.at(6.0)])
    for _ in range(2):  # what a miss returned, then what a hit returned, changed by the caller
        ss = eq62.steady_state(model)
        w = eq62.window_amplitude(model, 2.0)
        keep_a, keep_w = ss.amplitude.copy(), w[2].copy()
        ss.amplitude[:] = -1.0
        w[2][:] = -1.0
        assert np.array_equal(eq62.steady_state(model).amplitude, keep_a)
        assert np.array_equal(eq62.window_amplitude(model, 2.0)[2], keep_w)


def test_it_is_bounded(p, monkeypatch):
    monkeypatch.setattr(memo, "MAX_ENTRIES", 3)
    for f in (3.0, 4.0, 5.0, 6.0, 7.0):
        eq62.window_amplitude(eq62.stack([p.at(f)]), 1.0, n_steps=100)
    assert memo.stats()["entries"] == 3
    eq62.window_amplitude(eq62.stack([p.at(3.0)]), 1.0, n_steps=100)  # the oldest went first
    assert memo.stats()["hits"] == 0
    monkeypatch.setattr(memo, "MAX_BYTES", 1)
    memo.clear()
    eq62.window_amplitude(eq62.stack([p.at(3.0)]), 1.0, n_steps=100)
    assert memo.stats()["entries"] == 0  # larger than the whole budget: computed, not kept
