"""Text S1 numbers worked by hand."""
import math

import numpy as np
import pytest

from beerepro.physics import electrolysis as el


def test_chamber_split_is_two_to_one():
    h2, o2 = el.split_stoichiometric(450e-9)
    assert h2 == pytest.approx(300e-9)
    assert o2 == pytest.approx(150e-9)


def test_moles_at_stp_by_hand():
    # 300 mm^3 of H2 at 0 °C, 1 atm: molar volume 22.414 L/mol -> 1.3385e-5 mol
    n = el.water_moles_for_chamber(450e-9, 101325.0, 273.15)
    assert n == pytest.approx(300e-9 / 22.414e-3, rel=2e-4)
    # at 25 °C there are 273.15/298.15 as many
    n25 = el.water_moles_for_chamber(450e-9, 101325.0, 298.15)
    assert n25 / n == pytest.approx(273.15 / 298.15)


def test_ideal_energy_and_charge_by_hand():
    n = 1.3385e-5
    assert el.ideal_energy(n, 286e3) == pytest.approx(3.828, rel=1e-3)
    # 2 electrons per water: 2 * 96485.33 * 1.3385e-5 = 2.5829 C
    assert el.faraday_charge(n) == pytest.approx(2.5829, rel=1e-4)


def test_thermoneutral_voltage():
    # ΔH/(2F) = 286e3 / 192970.7 = 1.482 V: at this voltage V*Q equals n*ΔH
    assert el.thermoneutral_voltage(286e3) == pytest.approx(1.4821, abs=1e-4)
    n = 2e-5
    q = el.faraday_charge(n)
    assert el.measured_energy(el.thermoneutral_voltage(286e3), q, 1.0) == pytest.approx(el.ideal_energy(n, 286e3))


def test_ohmic_current_and_onset():
    assert el.ohmic_current(7.5, 98.0) == pytest.approx(0.076531, rel=1e-4)
    assert el.ohmic_current(7.5, 98.0, 1.23) == pytest.approx(6.27 / 98.0)
    assert el.ohmic_current(1.0, 98.0, 1.23) == 0.0


def test_battery_and_flight_time():
    assert el.battery_mass(16.0, 1.8e6) == pytest.approx(8.889e-6, rel=1e-3)  # kg
    assert el.flight_time(16.0, 0.3) == pytest.approx(53.333, rel=1e-4)


def test_iv_curve_is_zero_below_onset_and_ohmic_above():
    v = np.array([0.0, 1.0, 2.0, 5.0])
    i = el.iv_curve(v, 50.0, 1.5)
    assert np.allclose(i, [0.0, 0.0, 0.5 / 50, 3.5 / 50])
    assert np.allclose(el.iv_curve(v, 50.0, 1.5, leakage_conductance=1e-3) - i, 1e-3 * v)


def test_resistance_models():
    assert el.resistance_proportional(0.1e-3, 0.1e-3, 295e3) == pytest.approx(59.0)
    assert el.resistance_affine(0.2e-3, 0.2e-3, 20.0, 195e3) == pytest.approx(98.0)
    assert math.isclose(el.resistance_proportional(0.2e-3, 0.2e-3, 1.0) / el.resistance_proportional(0.1e-3, 0.1e-3, 1.0), 2.0)
