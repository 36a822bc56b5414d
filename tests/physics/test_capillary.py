"""Text S2 capillary limit: h = 2γ cosθ / (ρ g r)."""
import math

import numpy as np
import pytest

from beerepro.physics import capillary as cap


def test_max_height_by_hand():
    # γ = 72.8 mN/m, θ = 0, ρ = 1000, g = 9.8, r = 1 mm: h = 0.1456 / 9.8 = 14.857 mm
    h = cap.max_chamber_height(1e-3, 72.8e-3, 0.0, 1000.0, 9.8)
    assert float(h) == pytest.approx(0.0148571, rel=1e-5)


def test_height_scales_as_one_over_r_and_with_cos():
    r = np.array([10e-6, 20e-6, 40e-6])
    h = cap.max_chamber_height(r, 24.3e-3, 0.3, 1000.0, 9.8)
    assert np.allclose(h[0] / h, [1, 2, 4])
    h90 = cap.max_chamber_height(r, 24.3e-3, math.pi / 2, 1000.0, 9.8)
    assert np.allclose(h90, 0.0, atol=1e-12)  # a non-wetting-limit surface holds nothing


def test_inverse_and_back_solve_round_trip():
    gamma, rho, g = 24.3e-3, 1000.0, 9.8
    theta = cap.contact_angle_for(5.75e-3, 500e-6, gamma, rho, g)
    # cos θ = 1000*9.8*5.75e-3*500e-6/(2*24.3e-3) = 0.579733 -> θ = 54.57°
    assert math.degrees(theta) == pytest.approx(54.566, abs=0.01)
    assert cap.max_opening_radius(5.75e-3, gamma, theta, rho, g) == pytest.approx(500e-6)
    assert float(cap.max_chamber_height(500e-6, gamma, theta, rho, g)) == pytest.approx(5.75e-3)


def test_clean_water_back_solve():
    theta = cap.contact_angle_for(5.75e-3, 500e-6, 72.8e-3, 1000.0, 9.8)
    assert math.degrees(theta) == pytest.approx(78.84, abs=0.02)


def test_impossible_back_solve_raises():
    with pytest.raises(ValueError, match="no contact angle"):
        cap.contact_angle_for(5.75e-3, 1e-3, 24.3e-3, 1000.0, 9.8)  # needs cos θ = 1.16


def test_force_balance_holds_at_the_limit():
    # ρ g h π r² = 2 π r γ cos θ at h = h_max
    r, gamma, theta = 34e-6, 24.3e-3, 0.4
    h = float(cap.max_chamber_height(r, gamma, theta, 1000.0, 9.8))
    assert 1000.0 * 9.8 * h * math.pi * r ** 2 == pytest.approx(2 * math.pi * r * gamma * math.cos(theta))
    assert cap.hydrostatic_pressure(h, 1000.0, 9.8) == pytest.approx(cap.capillary_pressure(r, gamma, theta))


def test_bad_radius():
    with pytest.raises(ValueError):
        cap.max_chamber_height([1e-6, 0.0], 0.07, 0.0, 1000.0, 9.8)
