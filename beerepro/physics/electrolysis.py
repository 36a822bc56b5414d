"""Text S1: the energy budget of filling the gas chamber by electrolysis, and
the resistance of the interdigitated plates (Fig. S1 F–H).

All quantities SI: m^3, mol, J, C, V, A, ohm, s, kg.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..params import choice, quantity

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


# ------------------------------------------------------------------ the Text S1 energy chain as one solve

CURRENT_MODELS = ("faraday", "ohmic", "ohmic-onset")
PAPER_READING = "implied-by-paper-energy"


@dataclass(frozen=True)
class EnergyParams:
    """Inputs of the Text S1 energy chain (SI)."""

    chamber_volume: float = quantity("mm^3", "gas chamber volume (Text S1)", positive=True, symbol="V_ch")
    gas_temperature: float = quantity("K", "temperature of the collected gas ('standard')", positive=True)
    gas_pressure: float = quantity("Pa", "pressure of the collected gas ('standard')", positive=True)
    enthalpy: float = quantity("kJ/mol", "enthalpy of water electrolysis ΔH", positive=True, symbol="ΔH")
    voltage: float = quantity("V", "electrolysis voltage V", positive=True, symbol="V")
    fill_time: float = quantity("s", "time to fill the chamber T", positive=True, symbol="T")
    plate_resistance: float = quantity("ohm", "water resistance of the 0.2 mm plates", positive=True, symbol="r")
    onset_voltage: float = quantity("V", "voltage below which no current flows (for ohmic-onset)", min=0)
    current_model: str = choice(*CURRENT_MODELS, doc="which current enters E = V·I·T")
    battery_energy_density: float = quantity("J/mg", "lithium battery energy density", positive=True)
    hover_power: float = quantity("mW", "power to hover", positive=True)
    paper_measured_energy: float = quantity("J", "the paper's stated E_meas (used only to show what it implies)",
                                            positive=True)


@dataclass(frozen=True)
class CurrentReading:
    """The chain from one reading of the current I in E = V·I·T (SI)."""

    model: str                   # one of CURRENT_MODELS, or PAPER_READING (I from the paper's E_meas)
    current: float               # A
    charge: float                # I·T, C
    faradaic_efficiency: float   # Faraday charge / (I·T); NaN if no current
    time_to_fill: float          # Faraday charge / I, s; inf if no current
    energy: float                # V·I·T, J
    efficiency: float            # n ΔH / (V·I·T); inf if no current
    battery_mass: float          # kg of battery storing that energy
    flight_time: float           # s of hovering that energy buys


@dataclass(frozen=True)
class EnergyResult:
    water_moles: float           # mol split to fill the chamber
    hydrogen_volume: float       # m^3
    oxygen_volume: float         # m^3
    ideal_energy: float          # n ΔH, J
    faraday_charge: float        # 2 F n, C
    readings: tuple[CurrentReading, ...]  # CURRENT_MODELS in order, then PAPER_READING
    chosen: CurrentReading       # the reading named by current_model
    thermoneutral_voltage: float  # ΔH / 2F, V
    voltage_efficiency: float    # thermoneutral voltage / V

    def reading(self, model: str) -> CurrentReading:
        return next(r for r in self.readings if r.model == model)

    @property
    def paper(self) -> CurrentReading:
        """What the paper's stated E_meas implies."""
        return self.reading(PAPER_READING)


def _reading(model: str, current: float, p: EnergyParams, q: float, e_ideal: float,
             energy: float | None = None) -> CurrentReading:
    e = measured_energy(p.voltage, current, p.fill_time) if energy is None else energy
    charge = current * p.fill_time
    return CurrentReading(
        model=model, current=current, charge=charge,
        faradaic_efficiency=q / charge if current > 0 else float("nan"),
        time_to_fill=q / current if current > 0 else float("inf"),
        energy=e, efficiency=e_ideal / e if e > 0 else float("inf"),
        battery_mass=battery_mass(e, p.battery_energy_density),
        flight_time=flight_time(e, p.hover_power))


def solve(p: EnergyParams) -> EnergyResult:
    """Moles -> ideal energy -> charge -> V·I·T -> efficiency -> battery mass -> flight time (Text S1),
    for each reading of which current enters V·I·T, and for the current the paper's E_meas implies."""
    n = water_moles_for_chamber(p.chamber_volume, p.gas_pressure, p.gas_temperature)
    v_h2, v_o2 = split_stoichiometric(p.chamber_volume)
    e_ideal = ideal_energy(n, p.enthalpy)
    q = faraday_charge(n)
    currents = {
        "faraday": q / p.fill_time,
        "ohmic": ohmic_current(p.voltage, p.plate_resistance),
        "ohmic-onset": ohmic_current(p.voltage, p.plate_resistance, p.onset_voltage),
    }
    readings = [_reading(m, i, p, q, e_ideal) for m, i in currents.items()]
    i_paper = p.paper_measured_energy / (p.voltage * p.fill_time)
    readings.append(_reading(PAPER_READING, i_paper, p, q, e_ideal, energy=p.paper_measured_energy))
    chosen = next(r for r in readings if r.model == p.current_model)
    v_tn = thermoneutral_voltage(p.enthalpy)
    return EnergyResult(n, v_h2, v_o2, e_ideal, q, tuple(readings), chosen, v_tn, v_tn / p.voltage)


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


def proportional_through(s1: float, r1: float, s2: float, r2: float) -> float:
    """Least-squares C of r = C s through (s1, r1) and (s2, r2)."""
    return (s1 * r1 + s2 * r2) / (s1 ** 2 + s2 ** 2)


def affine_through(s1: float, r1: float, s2: float, r2: float) -> tuple[float, float]:
    """(r0, C) of the line r = r0 + C s through (s1, r1) and (s2, r2)."""
    c = (r2 - r1) / (s2 - s1)
    return r1 - c * s1, c
