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


def _energy_params(**kw):
    base = dict(chamber_volume=450e-9, gas_temperature=273.15, gas_pressure=101325.0, enthalpy=286e3,
                voltage=7.5, fill_time=120.0, plate_resistance=98.0, onset_voltage=1.23, current_model="faraday",
                battery_energy_density=1.8e6, hover_power=0.3, paper_measured_energy=16.0)
    base.update(kw)
    return el.EnergyParams(**base)


def test_energy_solve_by_hand():
    sol = el.solve(_energy_params())
    n = 101325.0 * 300e-9 / (el.GAS_CONSTANT * 273.15)
    assert sol.water_moles == pytest.approx(n)
    assert sol.ideal_energy == pytest.approx(n * 286e3)
    assert sol.faraday_charge == pytest.approx(2 * el.FARADAY * n)
    assert [r.model for r in sol.readings] == ["faraday", "ohmic", "ohmic-onset", "implied-by-paper-energy"]
    f = sol.reading("faraday")
    # the Faraday reading passes exactly the Faraday charge in the stated time, at 100 % Faradaic efficiency
    assert f.charge == pytest.approx(sol.faraday_charge)
    assert f.faradaic_efficiency == pytest.approx(1.0)
    assert f.time_to_fill == pytest.approx(120.0)
    assert f.energy == pytest.approx(7.5 * sol.faraday_charge)
    ohm = sol.reading("ohmic")
    assert ohm.current == pytest.approx(7.5 / 98)
    assert ohm.energy == pytest.approx(7.5 ** 2 / 98 * 120)
    assert sol.reading("ohmic-onset").current == pytest.approx((7.5 - 1.23) / 98)
    paper = sol.paper
    assert paper.energy == 16.0
    assert paper.current == pytest.approx(16 / 900)
    assert paper.faradaic_efficiency > 1.0  # the paper's 16 J needs more than 100 %
    assert paper.battery_mass == pytest.approx(16 / 1.8e6)
    assert paper.flight_time == pytest.approx(16 / 0.3)
    assert sol.chosen is f
    assert sol.voltage_efficiency == pytest.approx(sol.thermoneutral_voltage / 7.5)


def test_energy_solve_chosen_reading_and_zero_current():
    assert el.solve(_energy_params(current_model="ohmic")).chosen.model == "ohmic"
    r = el.solve(_energy_params(onset_voltage=8.0)).reading("ohmic-onset")
    assert r.current == 0.0 and math.isnan(r.faradaic_efficiency) and math.isinf(r.time_to_fill)
    assert r.energy == 0.0 and math.isinf(r.efficiency)
