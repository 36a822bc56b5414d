# Text S4 / Fig. S7 A/B: the detonation pressure under the chamber, sealed (reference) and with micro-openings (data).
id: pressure
title: Detonation pressure events, peak, positive pulse and impulse, sealed vs micro-openings
source: {section: Text S4, figure: "Fig. S7 A/B"}
analysis: pressure
fit: true
description: >
  Finds the four events of Fig. S7 (ignition, start of rise, peak, first fall below
  zero) on each trace, with zero taken as the mean before ignition, and reports the peak
  pressure, the positive-pulse width (rise to first fall below zero) and the positive
  impulse over the same interval. The shipped run compares the chamber with
  micro-openings (data) with the reinforced sealed chamber (reference). Run it on one
  trace with `beerepro fit pressure --data FILE.csv` (add `--reference FILE.csv` to compare).
params:
  ignition_time: {value: 0 ms, source: "t = 0 at ignition (trigger of the spark)"}
  exit_time: {value: 1.1 ms, symbol: t_exit, source: "Text S4 (robot with micro-openings)"}
  reference_exit_time: {value: 2.3 ms, symbol: t_exit, source: "Text S4 (robot without micro-openings)"}
assumptions:
  rise_fraction:
    value: 0.05
    range: [0.02, 0.2]
    source: "detection choice: the rise is located from the 5 %-of-peak crossing back to the last zero"
  noise_factor:
    value: 5
    range: [3, 10]
    source: "detection choice: a pulse must stand 5 σ above the baseline noise"
  smooth_window:
    value: 10 us
    range: [0 us, 50 us]
    source: "detection choice: 10 µs is short against the 12–25 µs rise and 0.6–0.8 ms pulse, and removes most sensor noise"
inputs:
  data:
    path: data/pressure_fig_s7_openings.csv
    synthetic: true
    generator: beerepro generate pressure-openings --seed 75
    description: calibrated synthetic trace, robot with micro-openings (Fig. S7B)
  reference:
    path: data/pressure_fig_s7_sealed.csv
    synthetic: true
    generator: beerepro generate pressure-sealed --seed 74
    description: calibrated synthetic trace, reinforced sealed robot (Fig. S7A)
seed: 0
claims:
  - id: s4-peak-3.4x
    claim: Micro-openings lower the peak detonation pressure 3.4 times.
    where: Text S4, para 9; Fig. S7 A/B
    paper_value: 3.4
    unit: "1"
    computed: peak_reduction_factor
    tolerance: {rel: 0.03}
    target: true
    verdict: not-checkable
  - id: s4-width-39pct
    claim: Micro-openings widen the initial positive pressure pulse by 39 %.
    where: Text S4, para 9; Fig. S7 A/B
    paper_value: 39
    unit: "%"
    computed: pulse_width_increase
    tolerance: {abs: 2}
    target: true
    verdict: not-checkable
  - id: s4-sealed-negative-before-exit
    claim: Without micro-openings the pressure turns negative before the chamber has left the water (Fig. S7C).
    where: Text S4, para 11; Fig. S7C
    paper_value: true
    computed: reference_negative_before_exit
    target: true
    verdict: not-checkable
    note_shipped: "The absolute pulse widths of the shipped synthetic traces were chosen to match this observation."
  - id: s4-openings-positive-until-exit
    claim: With micro-openings the chamber has left the water before the pressure turns negative (Fig. S7D).
    where: Text S4, para 11; Fig. S7D
    paper_value: false
    computed: negative_before_exit
    target: true
    verdict: not-checkable
    note_shipped: "The absolute pulse widths of the shipped synthetic traces were chosen to match this observation."
