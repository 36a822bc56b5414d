# Text S4, eqs. 2–8: impulse–momentum balance of take-off, solved for the displaced water's momentum p_w.
id: water-momentum
title: Impulse budget of take-off and the momentum of the displaced water
source: {section: Text S4, equation: "eqs. 2–8", table: Table S2}
analysis: water-momentum
fit: true
description: >
  Integrates every force of eq. 2 over [0, t_exit] — the explosion P·A_t (eq. 3), the
  viscous term of eq. 4 (its 1/√t singularity removed by t = σ²), pressure drag
  (eq. 5), surface tension (eq. 6) and gravity (eq. 7) — and solves for p_w. The
  velocity history u(t) that eqs. 4–5 need is not in the paper: the default follows
  the explosion impulse (u ∝ ∫P dt, reaching v_exit at t_exit); linear and constant
  profiles bracket it, and a tracked trajectory can be given. The shipped run does the
  robot with micro-openings (pressure) and the reinforced sealed robot
  (reference_pressure). On your own trace:
  `beerepro fit water-momentum --pressure FILE.csv --exit-time 1.1ms --exit-speed 3 [--trajectory FILE.csv]`.
params:
  exit_time: {value: 1.1 ms, symbol: t_exit, source: "Text S4 (robot with micro-openings, from high-speed video)"}
  exit_speed: {value: 3 m/s, symbol: v_exit, source: "Text S4 (robot with micro-openings)"}
  stated_water_momentum: {value: 2 mN*s, symbol: p_w, source: "Text S4 (with micro-openings)"}
  reference_exit_time: {value: 2.3 ms, symbol: t_exit, source: "Text S4 (robot without micro-openings)"}
  reference_exit_speed: {value: 1 m/s, symbol: v_exit, source: "Text S4 (robot without micro-openings)"}
  reference_stated_water_momentum: {value: 7 mN*s, symbol: p_w, source: "Text S4 (without micro-openings)"}
  ignition_time: {value: 0 ms, source: "t = 0 at ignition"}
  top_area: {value: 94 mm^2, symbol: A_t, source: Table S2}
  wetted_area: {value: 180 mm^2, symbol: A_w, source: Table S2}
  viscosity: {value: 1.002 mPa*s, symbol: μ, source: Table S2}
  kinematic_viscosity: {value: 1.004 mm^2/s, symbol: ν, source: Table S2}
  drag_coefficient: {value: 1, symbol: C_D, source: Table S2}
  surface_tension: {value: 24.3 mN/m, symbol: γ, source: Table S2}
  beam_length: {value: 20 mm, symbol: L, source: Table S2}
  gravity: {value: 9.8 m/s^2, symbol: g, source: Table S2}
assumptions:
  robot_mass:
    value: 170 mg
    range: [170 mg, 195 mg]
    source: "Table S2 (m = 170 mg); the hovering robot is 175 mg (Movie S1); tables/mass_sensitivity.csv shows 170–195 mg"
  reference_robot_mass:
    value: 170 mg
    range: [170 mg, 195 mg]
    source: "Table S2; the reinforced sealed chamber carries a further 20 mg FR4 plate (Text S4), 190–195 mg in all"
  water_density: {value: 998 kg/m^3, range: [997 kg/m^3, 1000 kg/m^3], source: "water at 20–25 °C; not in Table S2"}
  velocity_profile:
    value: auto
    alternatives: [auto, impulse, linear, constant, trajectory]
    source: "not stated; impulse: u ∝ explosion impulse so far (eq. 8 with a fixed water share); all profiles are in tables/profile_sensitivity.csv"
  trajectory_smoothing: {value: 5, range: [2, 21], source: "samples in the local straight-line fit that gives dz/dt from tracked positions (pixel noise)"}
inputs:
  pressure:
    path: data/pressure_fig_s7_openings.csv
    synthetic: true
    generator: beerepro generate pressure-openings --seed 75
    description: calibrated synthetic trace, robot with micro-openings (Fig. S7B)
  reference_pressure:
    path: data/pressure_fig_s7_sealed.csv
    synthetic: true
    generator: beerepro generate pressure-sealed --seed 74
    description: calibrated synthetic trace, reinforced sealed robot (Fig. S7A)
seed: 0
claims:
  - id: s4-pw-openings-2
    claim: With micro-openings the displaced water takes p_w ≈ 2 mN·s (t_exit 1.1 ms, v_exit 3 m/s).
    where: Text S4, last paragraph
    paper_value: 2
    unit: mN*s
    computed: water_momentum
    target: true
    verdict: not-checkable
  - id: s4-pw-sealed-7
    claim: Without micro-openings the displaced water takes p_w ≈ 7 mN·s (t_exit 2.3 ms, v_exit 1 m/s).
    where: Text S4, last paragraph
    paper_value: 7
    unit: mN*s
    computed: reference_water_momentum
    target: true
    verdict: not-checkable
  - id: s4-10pct-openings
    claim: With micro-openings the robot's take-off momentum is within 10 % of the net impulse (most of it goes to the water).
    where: Text S4, last paragraph
    paper_value: [0, 10]
    unit: "%"
    computed: stated_momentum_fraction
    tolerance: {rounding: false}
    note: "Read as m v_exit / (m v_exit + p_w) <= 10 %. From {robot_mass|mg:g} mg, {exit_speed|m/s:g} m/s and the paper's {stated_water_momentum|mN*s:g} mN·s it is {stated_momentum_fraction|percent:.0f} %; it would need m below {mass_for_10pct|mg:.0f} mg."
  - id: s4-10pct-sealed
    claim: Without micro-openings the robot's take-off momentum is within 10 % of the net impulse.
    where: Text S4, last paragraph
    paper_value: [0, 10]
    unit: "%"
    computed: reference_stated_momentum_fraction
    tolerance: {rounding: false}
  - id: s4-fexpl-several-n-openings
    claim: With micro-openings the explosion force is several newtons during the first millisecond.
    where: Text S4, after eq. 7
    paper_value: [2, 10]
    unit: N
    computed: mean_explosion_force_first_ms
    tolerance: {rounding: false}
    note: "'Several' read as 2–10 N, for the mean of P·A_t over the first ms."
    note_shipped: "The shipped trace is calibrated to the impulse up to exit, most of which arrives in the first ms."
  - id: s4-fexpl-several-n-sealed
    claim: Without micro-openings the explosion force is several newtons during the first millisecond.
    where: Text S4, after eq. 7
    paper_value: [2, 10]
    unit: N
    computed: reference_mean_explosion_force_first_ms
    tolerance: {rounding: false}
  - id: s4-eq8-openings
    claim: "Because the explosion dominates, v_exit ≈ (∫F_expl dt − p_w)/m_r (eq. 8): with micro-openings that gives the 3 m/s."
    where: Text S4, eq. 8
    paper_value: 3
    unit: m/s
    computed: eq8_exit_speed
    tolerance: {rel: 0.1}
    note: "Eq. 8 with the p_w of eq. 2: the drag impulse it neglects is {drag_impulse|mN*s:+.2f} mN·s (against the motion), beside the robot's own momentum of {robot_momentum|mN*s:.2f} mN·s."
  - id: s4-eq8-sealed
    claim: "Eq. 8 gives the sealed robot's 1 m/s."
    where: Text S4, eq. 8
    paper_value: 1
    unit: m/s
    computed: reference_eq8_exit_speed
    tolerance: {rel: 0.1}
