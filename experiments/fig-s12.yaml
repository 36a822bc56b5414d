# Fig. S12 D–F: the simplified swimming pitch model of Text S7.2 (eq. 62) against frequency.
id: fig-s12
title: Swimming pitch amplitude and bias against flapping frequency
source: {section: Text S7.2, figure: "Fig. S12 D-F", equation: "eqs. 59-62"}
analysis: fig-s12
description: >
  Eq. 62 with the printed coefficients, driven by α = α0 sin(2π f t). The periodic
  response is found by shooting on the one-period map (Newton with the monodromy
  matrix, Floquet multipliers checked), not by a fixed-length transient. R, R' and
  α0 are not stated; they are assumptions with plausible RoboBee ranges, and the
  factor of three is also tested under other readings and a calibration search.
params:
  A0: {value: 1e-9 kg*m^2, symbol: A_0, source: Text S7.2}
  A1: {value: 2e-4 kg, symbol: A_1, source: Text S7.2}
  A2: {value: 5e-8 kg*m^2, symbol: A_2, source: Text S7.2}
  buoyancy_force: {value: 0.2 mN, symbol: "F_b,b", source: Text S7.2}
  buoyancy_arm: {value: 2 mm, symbol: l, source: Text S7.2}
  bias_torque: {value: 1e-7 N*m, symbol: τ_o, source: Text S7.2}
  frequency: {value: 10 Hz, symbol: f, source: "Fig. S12 E (the sweep replaces it)"}
  robot_mass: {value: 175 mg, symbol: m, source: "Movie S1 legend (175 mg robot); Table S2 gives 170 mg"}
  gravity: {value: 9.8 m/s^2, symbol: g, source: Table S2}
  low_frequency: {value: 5 Hz, source: Fig. S12 D}
  high_frequency: {value: 10 Hz, source: Fig. S12 E}
  trace_duration: {value: 3 s, description: "length of the θ(t) traces from rest; not stated"}
  fixed_duration: {value: 2 s, description: "length of the fixed-length-from-rest reading; not stated"}
  steps_per_period: {value: 200, description: "RK4 steps per period; 800 changes the amplitudes by < 1e-4°"}
  tolerance: {value: 1e-9 rad, description: "shooting: |Δθ| and |Δθ̇|/ω over one period"}
  warmup_periods: {value: 20, description: "periods from rest before Newton starts"}
  batch_size: {value: 0, description: "most sweep points per batch; 0: points ÷ executor workers (speed only)"}
  calibration_grid: {value: 9, description: "grid points per axis of the (R α0, R') search"}
assumptions:
  wing_span:
    value: 12 mm
    range: [7.8 mm, 17 mm]
    symbol: R
    source: "standard RoboBee wing membrane 12.0-12.4 mm (CAD constants quoted in franklin-h/aeromechanical_wing_constants.h; avikde/flapopt wingDims); 7.8 mm if the hybrid wing is scaled by 0.65 to balance the weight at 265 Hz; 15.8-17 mm wing-tip radius from the stroke axis (Jafferis 2016 via avikde/flapopt)"
  mean_chord:
    value: 4.41 mm
    range: [2.9 mm, 4.5 mm]
    symbol: "R'"
    source: "mean chord S_w/R = 53 mm^2 / 12 mm (franklin-h CAD constants); 2.9 mm for the 0.65-scaled wing; 3.2-3.5 mm with the S_w/17 mm and S_w/15 mm conventions"
  stroke_amplitude:
    value: 30 deg
    range: [15 deg, 60 deg]
    symbol: α0
    source: "no underwater stroke amplitude is reported; ±20-35° from the quasi-static actuator torque over the stroke stiffness (robobee-parameters sheet, estimate), widened to 15-60°"
  visible_change:
    value: 5 %
    range: [1 %, 10 %]
    source: "not stated; the smallest change over the sweep, as a share of a curve's mean level, that a reader of Fig. S12 F could see on its axes (1 % of the level is about a line width on a figure of this size, 10 % is plain to see)"
  wing_span_min: {value: 7.8 mm, source: "lower end of the R range (calibration box)"}
  wing_span_max: {value: 17 mm, source: "upper end of the R range (calibration box)"}
  mean_chord_min: {value: 2.9 mm, source: "lower end of the R' range (calibration box)"}
  mean_chord_max: {value: 4.5 mm, source: "upper end of the R' range (calibration box)"}
  stroke_amplitude_min: {value: 15 deg, source: "lower end of the α0 range (calibration box)"}
  stroke_amplitude_max: {value: 60 deg, source: "upper end of the α0 range (calibration box)"}
sweep:
  frequency: {start: 3 Hz, stop: 15 Hz, num: 25}
seed: 0
claims:
  - id: s7-factor-three
    claim: "The pitch amplitude at 5 Hz is three times the amplitude at 10 Hz (steady state, model as printed)."
    where: "Text S7.2 para 8; Fig. S12 E caption"
    paper_value: 3
    computed: amplitude_ratio
    tolerance: {rel: 0.15}
    note: "With α0 fixed every term but buoyancy and τ_o scales with f², so the amplitude barely changes between 5 and 10 Hz."
  - id: s7-factor-three-calibrated
    observes: [s7-factor-three]
    claim: "Some plausible (R, R', α0) reproduce the factor of three."
    where: "Text S7.2 para 8"
    paper_value: 3
    computed: calibrated_amplitude_ratio
    tolerance: {rel: 0.15}
    note: "Closest ratio over the plausible box (the calibration targets 3, and misses)."
  - id: s7-amplitude-monotonic
    claim: "The steady pitch amplitude decreases monotonically as the flapping frequency increases."
    where: "Text S7.2 para 8; Fig. S12 F"
    paper_value: true
    computed: amplitude_monotonic_decreasing
    note: "Judged on the steady states of the sweep: a step counts as a fall only when it is beyond the numerical error and falls at every corner of the plausible R, R', α0 box; any other step is flat, and a flat step does not fall."
  - id: s7-bias-monotonic
    claim: "The magnitude of the mean pitch bias decreases monotonically as the flapping frequency increases."
    where: "Text S7.2 para 8; Fig. S12 F"
    paper_value: true
    computed: bias_monotonic_decreasing
  - id: s7-bias-monotonic-from-rest
    claim: "Read over the window of Fig. S12 D/E from rest, the magnitude of the mean pitch bias decreases monotonically as the flapping frequency increases."
    where: "Text S7.2 para 8; Fig. S12 D-F"
    paper_value: true
    computed: bias_from_rest_monotonic_decreasing
    note: "A reading, not the paper's stated method: the mean of θ(t) over trace_duration from rest at each frequency of the sweep, judged by the same rule as the steady curves."
  - id: s7-bias-nonzero
    claim: "The bias torque gives a non-zero mean pitch offset."
    where: "Text S7.2 para 8; Fig. S12 F"
    paper_value: true
    computed: bias_nonzero
  - id: s7-buoyancy-fraction
    claim: "The buoyancy force of the model, F_b,b = 0.2 mN, is about 25 % of the robot's weight."
    where: "Text S7.2 para 7 and 8"
    paper_value: 0.25
    computed: buoyancy_weight_fraction
    tolerance: {rel: 0.2}
    note: "F_b,b over m g with the 175 mg of Movie S1 (170 mg, Table S2, gives nearly the same); all three numbers are the paper's own."
  - id: s7-text-direction
    claim: "Text: the amplitude is lower at 5 Hz than at 10 Hz ('reduced ... when the flapping frequency reduces from 10 Hz to 5 Hz')."
    where: "Text S7.2 para 8"
    paper_value: true
    computed: text_direction_holds
    note: "Contradicts the caption of Fig. S12 E, Fig. S12 F and the section's conclusion (amplitude decreases as f increases); at most one of the two can hold, and a difference within resolution supports neither."
  - id: s7-caption-direction
    claim: "Caption of Fig. S12 E: the amplitude decreases when the frequency increases from 5 Hz to 10 Hz."
    where: "Fig. S12 E caption"
    paper_value: true
    computed: caption_direction_holds
    note: "The caption and the text state opposite directions; see s7-text-direction."
