"""Eq. 56 checked exactly: dV/dt along eq. 54 by the chain rule (complex-step partials of eq. 55's V),
so the check is rounding when eq. 56 holds and of order one of α2 θ̇² when it does not, anywhere in the
assumptions' box (a finite difference made the verdict depend on the grid)."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from beerepro.physics.stability import freefall as ff

pos = st.floats(1e-12, 1e-3)


@settings(max_examples=60, deadline=None)
@given(I=st.floats(1e-12, 1e-8), a1=pos, a2=st.floats(0.0, 1e-6), th=st.floats(-1.5, 1.5).filter(lambda x: x == 0 or abs(x) > 1e-100), w=st.floats(-50, 50).filter(lambda x: x == 0 or abs(x) > 1e-6))
def test_the_chain_rule_rate_is_eq56_to_rounding(I, a1, a2, th, w):
    # (pitch angles below 1e-100 rad are left out: there the products underflow to subnormals, where
    # rounding is no longer relative)
    exact = ff.lyapunov_rate_chain(th, w, I, a1, a2)
    scale = ff.lyapunov_rate_rounding_scale(th, w, I, a1, a2)
    assert abs(exact - ff.lyapunov_rate_linear(w, a2)) <= 8 * np.finfo(float).eps * max(scale, 1e-300)


def test_hand_worked_rate():
    # I = 2, α1 = 3, α2 = 0.5 at θ = 0.1, θ̇ = 2: θ̈ = -(0.3 + 1)/2 = -0.65; V̇ = 3·0.1·2 + 2·2·(-0.65) = -2
    assert ff.lyapunov_rate_chain(0.1, 2.0, 2.0, 3.0, 0.5) == pytest.approx(-0.5 * 2.0 ** 2, rel=1e-15)


def _params(**kw):
    base = dict(inertia=1.0e-9, drag_coefficient=1.0e-6, moment_arm=1e-3, rotational_damping=5e-11,
                descent_speed=0.1, gravity=9.8, initial_pitch=0.2, initial_pitch_rate=1.0, duration=0.5,
                eq57_decay_times=1.0, n_points=400)
    base.update(kw)
    return ff.FreefallParams(**base)


@pytest.mark.parametrize("kw", [{}, {"rotational_damping": 5e-13}, {"rotational_damping": 5e-9},
                                {"initial_pitch_rate": 30.0, "n_points": 60}])
def test_eq56_holds_with_a_margin_of_decades_whatever_the_grid_and_damping(kw):
    sol = ff.solve(_params(**kw))
    assert sol.eq56_relative_error < ff.EQ56_TOLERANCE / 100
    assert sol.eq56_holds


@pytest.mark.parametrize("factor", [0.5, 1.001, -1.0])
def test_a_wrong_eq56_fails(monkeypatch, factor):
    """Halve α2 θ̇², make it 0.1 % too large, or flip its sign: the check catches each."""
    real = ff.lyapunov_rate_linear
    monkeypatch.setattr(ff, "lyapunov_rate_linear", lambda w, a2: factor * real(w, a2))
    sol = ff.solve(_params(rotational_damping=5e-9))
    assert not sol.eq56_holds, sol.eq56_relative_error


def test_the_pitch_rate_passes_zero_at_every_turning_point_so_vdot_is_not_strictly_negative():
    oscillating = ff.solve(_params())
    # under-damped: θ̇ changes sign twice per period of the natural frequency
    periods = oscillating.natural_frequency * 0.5
    assert abs(oscillating.pitch_rate_zeros - 2 * periods) <= 2
    # over-damped and kicked from upright: one turning point, at the largest tilt
    kicked = ff.solve(_params(rotational_damping=5e-9, initial_pitch=0.0, initial_pitch_rate=30.0))
    assert kicked.roots.imag.max() == 0 and kicked.pitch_rate_zeros == 1
    # over-damped and already falling back: θ̇ keeps its sign, V̇ < 0 at every instant
    back = ff.solve(_params(rotational_damping=5e-8, initial_pitch=0.2, initial_pitch_rate=-1.0))
    assert back.roots.imag.max() == 0 and back.pitch_rate_zeros == 0
