# Text S1: the energy cost of one take-off, from the chamber volume to flight time.
id: text-s1
title: Electrolysis energy budget of one take-off
source: {section: Text S1, equation: "E_meas = ∫ v i dt ≈ V·I·T"}
analysis: text-s1
description: >
  Chamber volume -> moles of water split (ideal gas) -> ideal energy n·ΔH ->
  Faraday charge -> measured energy V·I·T -> efficiency -> battery mass ->
  hover time. The paper does not say which current enters V·I·T; every reading
  is computed in tables/current_models.csv.
params:
  chamber_volume: {value: 450 mm^3, symbol: V_ch, source: Text S1}
  enthalpy: {value: 286 kJ/mol, symbol: ΔH, source: Text S1}
  voltage: {value: 7.5 V, symbol: V, source: Text S1}
  fill_time: {value: 120 s, symbol: T, source: Text S1}
  plate_resistance: {value: 98 ohm, symbol: r, source: Text S1 (w = g = 0.2 mm)}
  battery_energy_density: {value: 1.8 J/mg, source: Text S1}
  hover_power: {value: 300 mW, source: Text S1}
  paper_measured_energy: {value: 16 J, source: "Text S1 (stated result; used only to show what it implies)"}
  # the paper states standard temperature and pressure: a stated condition, not an unknown. Of its
  # definitions, 0 °C and 1 atm (IUPAC before 1982) is the one the paper's own 1.3e-5 mol pins; a
  # user may give another (e.g. --set gas_temperature="20 degC", NIST's)
  gas_temperature: {value: 273.15 K, source: "Text S1 ('standard temperature and pressure'), 0 °C"}
  gas_pressure: {value: 101325 Pa, source: "Text S1 ('standard temperature and pressure'), 1 atm"}
assumptions:
  current_model:
    value: faraday
    alternatives: [faraday, ohmic, ohmic-onset]
    source: "Not stated. faraday: the charge Faraday's law needs (2F per water) spread over the stated 120 s; ohmic: 7.5 V / 98 ohm; ohmic-onset: (7.5 V - onset) / 98 ohm."
  onset_voltage:
    value: 1.23 V
    range: [1.23 V, 2.0 V]
    source: "reversible potential of water (Text S1 quotes 1.23 V as the minimum); practical onsets with overpotential are 1.6–2 V"
seed: 0
claims:
  - id: s1-moles
    claim: Filling the 450 mm^3 chamber splits about 1.3e-5 mol of water at standard conditions.
    where: Text S1, para 1
    paper_value: 1.3e-5
    unit: mol
    computed: water_moles
    tolerance: {rounding: true}
  - id: s1-ideal-3.8j
    claim: At 286 kJ/mol the ideal energy per take-off is 3.8 J.
    where: Text S1, para 1
    paper_value: 3.8
    unit: J
    computed: ideal_energy
  - id: s1-energy-16j
    claim: The measured energy per take-off at 7.5 V over 120 s is 16 J.
    where: Text S1, para 4
    paper_value: 16
    unit: J
    computed: measured_energy
    note: "Faraday's law needs {faraday_charge|C:.2f} C ({faraday_current|mA:.1f} mA over the stated time) for {water_moles|mol:.3g} mol; at {voltage|V:g} V that charge costs {measured_energy|J:.1f} J, more than the paper's 16 J. The recomputation rests on the current reading (current_model), which the paper leaves unstated."
  # The chain after the energy (efficiency, battery mass, flight time): each claim is judged on the paper's own
  # inputs, its 3.8 J and 16 J, as the paper computes it; the reading corrected to the recomputed energy
  # stands beside it as its own claim (...-corrected).
  - id: s1-efficiency-23pct
    claim: The device efficiency (ideal over measured energy) is 23 %.
    where: Text S1, para 4
    paper_value: 23
    unit: "%"
    computed: efficiency_from_paper_energy
    tolerance: {abs: 1.25}
    note: "On the paper's own energies: {ideal_energy|J:.2f} J over 16 J. The tolerance covers the rounding of '23 %' (half a point) and of the paper's 16 J. With the recomputed {measured_energy|J:.1f} J it is {efficiency|percent:.1f} % (s1-efficiency-corrected)."
  - id: s1-efficiency-corrected
    claim: "The 23 % efficiency, with the measured energy recomputed from Faraday's charge at 7.5 V."
    where: Text S1, para 4
    paper_value: 23
    unit: "%"
    computed: efficiency
    tolerance: {abs: 1.25}
    note: "{ideal_energy|J:.2f} J over the recomputed {measured_energy|J:.1f} J."
  - id: s1-battery-10mg
    claim: Each take-off uses the energy of about 10 mg of lithium battery (1.8 J/mg).
    where: Text S1, para 4
    paper_value: 10
    unit: mg
    computed: battery_mass_from_paper_energy
    tolerance: {rel: 0.15}
    note: "On the paper's own 16 J at {battery_energy_density|J/mg:g} J/mg; 'approximately 10 mg' read as ±15 %. With the recomputed {measured_energy|J:.1f} J it is {battery_mass|mg:.1f} mg (s1-battery-corrected)."
  - id: s1-battery-corrected
    claim: "The 10 mg of battery, with the measured energy recomputed from Faraday's charge at 7.5 V."
    where: Text S1, para 4
    paper_value: 10
    unit: mg
    computed: battery_mass
    tolerance: {rel: 0.15}
    note: "The recomputed {measured_energy|J:.1f} J at {battery_energy_density|J/mg:g} J/mg; 'approximately 10 mg' read as ±15 %."
  - id: s1-flight-40-60s
    claim: That energy would buy 40–60 s of hovering at 300 mW.
    where: Text S1, para 4
    paper_value: [40, 60]
    unit: s
    computed: flight_time_from_paper_energy
    tolerance: {abs: 0}
    note: "On the paper's own 16 J at {hover_power|mW:g} mW. With the recomputed {measured_energy|J:.1f} J it is {flight_time|s:.1f} s (s1-flight-corrected)."
  - id: s1-flight-corrected
    claim: "The 40–60 s of hovering, with the measured energy recomputed from Faraday's charge at 7.5 V."
    where: Text S1, para 4
    paper_value: [40, 60]
    unit: s
    computed: flight_time
    tolerance: {abs: 0}
    note: "The recomputed {measured_energy|J:.1f} J at {hover_power|mW:g} mW."
