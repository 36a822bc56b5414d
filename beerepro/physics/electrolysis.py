"""Text S1: the energy budget of filling the gas chamber by electrolysis, and
the resistance of the interdigitated plates (Fig. S1 F–H).

All quantities SI: m^3, mol, J, C, V, A, ohm, s, kg.
"""
from __future__ import annotations

import numpy as np

FARADAY = 96485.33212  # C/mol (CODATA 2018, exact with the 2019 SI)
GAS_CONSTANT = 8.314462618  # J/(mol K)
ELECTRONS_PER_WATER = 2  # 2 H2O -> 2 H2 + O2: two electrons per water molecule (per H2)


def ideal_gas_moles(volume: float, pressure: float, temperature: float) -> float:
    """Moles of an ideal gas, n = P V / (R T)."""
    return pressure * volume / (GAS_CONSTANT * temperature)


def split_stoichiometric(chamber_volume: float) -> tuple[float, float]:
    """Hydrogen and oxygen volumes filling a chamber in the 2:1 ratio of electrolysis.

    Text S1: 450 mm^3 -> 300 mm^3 H2 + 150 mm^3 O2.
    """
    return 2.0 * chamber_volume / 3.0, chamber_volume / 3.0


def water_moles_for_chamber(chamber_volume: float, pressure: float, temperature: float) -> float:
    """Moles of water split to fill the chamber: one H2O per H2 molecule (Text S1)."""
    v_h2, _ = split_stoichiometric(chamber_volume)
    return ideal_gas_moles(v_h2, pressure, temperature)


def ideal_energy(moles_water: float, enthalpy: float) -> float:
    """Energy at perfect efficiency, E = n ΔH (Text S1, ΔH = 286 kJ/mol)."""
    return moles_water * enthalpy


def faraday_charge(moles_water: float) -> float:
    """Charge that must pass to split ``moles_water``: Q = 2 F n (Faraday's law)."""
    return ELECTRONS_PER_WATER * FARADAY * moles_water


def measured_energy(voltage: float, current: float, duration: float) -> float:
    """E_meas ≈ V · I · T (Text S1, the integral of v(t) i(t) with constant V and mean I)."""
    return voltage * current * duration


def ohmic_current(voltage: float, resistance: float, onset_voltage: float = 0.0) -> float:
    """Current through the cell by Ohm's law above the decomposition onset.

    I = max(V - V_onset, 0) / R.  With ``onset_voltage = 0`` this is the plain
    V/R reading; with the 1.23 V reversible potential (or a measured onset) it
    subtracts the part of the voltage that drives the reaction rather than the
    electrolyte resistance.
    """
    return max(voltage - onset_voltage, 0.0) / resistance


def battery_mass(energy: float, energy_density: float) -> float:
    """Battery mass that stores ``energy`` at ``energy_density`` (J/kg)."""
    return energy / energy_density


def flight_time(energy: float, power: float) -> float:
    """Hover time the same energy would buy at ``power`` (W)."""
    return energy / power


def thermoneutral_voltage(enthalpy: float) -> float:
    """ΔH / (2F): 1.48 V for 286 kJ/mol — the voltage at which V·Q equals n ΔH."""
    return enthalpy / (ELECTRONS_PER_WATER * FARADAY)


# ------------------------------------------------------------------ plate resistance (Fig. S1 G/H)


def iv_curve(voltage, resistance: float, onset_voltage: float, leakage_conductance: float = 0.0):
    """Model I–V of an electrolysis cell: ohmic above the onset, a small leak below.

    I(V) = G_leak V + max(V - V_onset, 0) / R.  Used by the synthetic generator
    and by the fit's onset handling.
    """
    v = np.asarray(voltage, dtype=float)
    return leakage_conductance * v + np.clip(v - onset_voltage, 0.0, None) / resistance


def resistance_proportional(width, gap, c: float):
    """The paper's model r = C (w + g) (Text S1, Fig. S1H)."""
    return c * (np.asarray(width) + np.asarray(gap))


def resistance_affine(width, gap, r0: float, c: float):
    """r = r0 + C (w + g): the paper's model with a constant (contact/lead) term."""
    return r0 + c * (np.asarray(width) + np.asarray(gap))
