# Text S4 / Fig. S6 D/E: initial take-off speeds of chambers and robots, with and without micro-openings.
id: takeoff-speed
title: Take-off speeds from tracked trials, group statistics and reductions
source: {section: Text S4, figure: "Fig. S6 D/E"}
analysis: takeoff-speed
fit: true
description: >
  Each trial's tracked points (t = 0 at ignition, x along the water surface, z up) give
  the horizontal and vertical speed at the moment the body clears the water, from a
  ballistic fit (gravity, plus air drag as a known deceleration) over the early flight
  window, with standard errors. Groups give mean ± std; the reduction from each
  X-sealed group to X-openings comes with a bootstrap interval. Run it on your own
  tracking with `beerepro fit takeoff-speed --data FILE.csv`.
params:
  gravity: {value: 9.8 m/s^2, symbol: g, source: Table S2}
  bootstrap_samples: 20000
  confidence: 0.95
assumptions:
  clearance_height:
    value: 3 mm
    range: [2 mm, 6 mm]
    source: "depth of the chamber below the surface before take-off: Fig. S7 exits at 1.1 ms while reaching 3 m/s, so at most ~3 mm of travel; the full chamber height is 5.75 mm (Text S2)"
  fit_window:
    value: 5 ms
    range: [2 ms, 8 ms]
    source: "about 47 frames at 9500 frames/s (Movie S4): long enough for a sub-percent speed error at 1 px noise, short enough that drag barely changes the speed"
  air_density: {value: 1.2 kg/m^3, range: [1.16 kg/m^3, 1.23 kg/m^3], source: "air at 15–30 °C, 1 atm"}
  drag_coefficient: {value: 1.0, range: [0.5, 2.0], source: "C_D of Table S2 (given there for the robot in water)"}
  frontal_area: {value: 94 mm^2, range: [50 mm^2, 180 mm^2], source: "top-plate area A_t, Table S2"}
  body_mass: {value: 170 mg, range: [170 mg, 195 mg], source: "the Fig. S6 device, Text S4 and Table S2; the robot is 175 mg (Movie S1)"}
inputs:
  data:
    path: data/takeoff_fig_s6_synthetic.csv
    synthetic: true
    generator: beerepro generate takeoff-speed --seed 9500
    description: 16 synthetic tracked trials (4 groups) generated to the paper's summary numbers
seed: 20170906
claims:
  - id: s4-example-sealed-2.0
    claim: The example sealed chamber (Fig. S6A) takes off vertically at 2.0 m/s.
    where: Text S4, para 2
    paper_value: 2.0
    unit: m/s
    computed: example_vz_chamber_sealed
    target: true
  - id: s4-example-openings-1.4
    claim: The example chamber with micro-openings (Fig. S6B) takes off vertically at 1.4 m/s.
    where: Text S4, para 2
    paper_value: 1.4
    unit: m/s
    computed: example_vz_chamber_openings
    target: true
  - id: s4-chamber-vx-sixth
    claim: The chambers' horizontal take-off speed is about six times smaller than their vertical speed.
    where: Text S4, para 5; Fig. S6 D/E
    paper_value: 6
    unit: "1"
    computed: vz_over_vx_chamber
    tolerance: {rel: 0.1}
    target: true
    note: "Read as the pooled mean vz over the pooled mean |vx| of the ten chamber trials."
  - id: s4-chamber-vz-57pct
    claim: With micro-openings the chamber's mean vertical take-off speed is 57 % lower.
    where: Text S4, para 5
    paper_value: 57
    unit: "%"
    computed: vz_reduction_chamber
    target: true
  - id: s4-robot-vx-83pct
    claim: The robot with chamber openings has an 83 % lower mean horizontal speed than the sealed one.
    where: Text S4, para 7
    paper_value: 83
    unit: "%"
    computed: vx_reduction_robot
    target: true
    note: "The sealed robot is a single trial (the only one flown), so this compares a mean with one value."
  - id: s4-robot-vz-37pct
    claim: The robot with chamber openings has a 37 % lower mean vertical speed than the sealed one.
    where: Text S4, para 7
    paper_value: 37
    unit: "%"
    computed: vz_reduction_robot
    target: true
