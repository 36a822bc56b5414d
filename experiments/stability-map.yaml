# Text S7.2 criterion 1 over (frequency, stroke amplitude) for the simplified pitch model (eq. 62).
id: stability-map
title: Upright stability map of the swimming pitch model
source: {section: Text S7.2, figure: "Fig. S12 F (extended)", equation: "eq. 62, criterion max |pitch| < 90°"}
analysis: stability-map
description: >
  The steady periodic response of eq. 62 (shooting, Floquet-checked) over a grid of
  flapping frequency and stroke amplitude α0; a point is upright-stable when its
  attracting orbit stays within max |θ| < 90° (the first condition of Text S7.2).
  Points that tumble have no periodic orbit in θ and are marked in the status column.
params:
  A0: {value: 1e-9 kg*m^2, symbol: A_0, source: Text S7.2}
  A1: {value: 2e-4 kg, symbol: A_1, source: Text S7.2}
  A2: {value: 5e-8 kg*m^2, symbol: A_2, source: Text S7.2}
  buoyancy_force: {value: 0.2 mN, symbol: "F_b,b", source: Text S7.2}
  buoyancy_arm: {value: 2 mm, symbol: l, source: Text S7.2}
  bias_torque: {value: 1e-7 N*m, symbol: τ_o, source: Text S7.2}
  frequency: {value: 10 Hz, symbol: f, source: "swept"}
  stroke_amplitude: {value: 30 deg, symbol: α0, source: "swept"}
  max_pitch: {value: 90 deg, source: "Text S7.2, condition 1"}
  steps_per_period: {value: 200}
  tolerance: {value: 1e-9 rad}
  warmup_periods: {value: 20}
  batch_size: {value: 0, description: "most sweep points per batch; 0: points ÷ executor workers (speed only)"}
assumptions:
  wing_span:
    value: 12 mm
    range: [7.8 mm, 17 mm]
    symbol: R
    source: "standard RoboBee wing membrane 12.0-12.4 mm (see fig-s12.yaml for the sources)"
  mean_chord:
    value: 4.41 mm
    range: [2.9 mm, 4.5 mm]
    symbol: "R'"
    source: "S_w/R = 53 mm^2 / 12 mm (see fig-s12.yaml)"
sweep:
  frequency: {start: 2 Hz, stop: 16 Hz, num: 15}
  stroke_amplitude: {start: 5 deg, stop: 120 deg, num: 24}
seed: 0
