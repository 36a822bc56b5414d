# Text S7.1 / Fig. S12 A: the robot stays upright in unpowered free fall.
id: freefall
title: Passive upright stability in free fall (Lyapunov function, closed form of eq. 57)
source: {section: Text S7.1, figure: Fig. S12A, equation: "eqs. 52-58"}
analysis: freefall
description: >
  Eq. 52 (nonlinear) and eq. 54 (linearised, constant descent speed) from a perturbed
  pitch and pitch rate, with the Lyapunov function of eq. 55 and its derivative eq. 56;
  the time-varying case ż = -g t (eq. 57) in closed form with confluent hypergeometric
  functions, checked against numerical integration; the printed eq. 58 tested element
  by element. The paper gives no numbers for I, c1, c2 or r: they are assumptions.
params:
  gravity: {value: 9.8 m/s^2, symbol: g, source: Table S2}
  duration: {value: 1.5 s, description: "constant-speed simulations; about a 10 m fall at terminal speed"}
  eq57_decay_times: {value: 3, description: "the eq. 57 check runs over this many decay times 2/a"}
  n_points: {value: 600}
  eq57_max_cycles: {value: 1000, description: "most cycles of eq. 57's chirp the check covers; its cost grows with the square of its length (speed only: at the spec's values the decay times end it first)"}
assumptions:
  inertia:
    value: 8e-9 kg*m^2
    range: [3e-9 kg*m^2, 8.1e-9 kg*m^2]
    symbol: I
    source: "175 mg robot built up from components (robobee-parameters sheet, section E: 8.1e-9 pitch); 3.1e-9 if the 81 mg RoboBee's 1.42e-9 (Fuller IROS 2015) is scaled by mass"
  drag_coefficient:
    value: 1.2e-4 kg/m
    range: [5e-5 kg/m, 2e-4 kg/m]
    symbol: c1
    source: "½ ρ_air C_D S with ρ_air = 1.2 kg/m^3, C_D = 1.3 (broadside plate, Re 100-200) and a side area of 100-150 mm^2 (estimate)"
  moment_arm:
    value: 5 mm
    range: [2 mm, 10 mm]
    symbol: r
    source: "centre of mass to centre of pressure; the chamber and beams lower the centre of mass about 3 mm below the RoboBee's (sheet section E), wings and airframe above it (estimate)"
  rotational_damping:
    value: 3e-10 kg*m^2
    range: [2e-11 kg*m^2, 1e-9 kg*m^2]
    symbol: c2
    source: "ρ_air C_D w L^4 / 4 for a 15 mm wide body-and-wing plate reaching 15 mm either side of the centre of mass (estimate)"
  descent_speed:
    value: 4.8 m/s
    range: [3 m/s, 6 m/s]
    symbol: ż
    source: "terminal speed √(2 m g / (ρ_air C_D S_top)) with m = 175 mg, C_D = 1.3, S_top = 94 mm^2 (Table S2)"
  initial_pitch:
    value: 10 deg
    range: [1 deg, 30 deg]
    symbol: θ0
    source: "a small perturbation, as in the text (not stated)"
  initial_pitch_rate:
    value: 1000 deg/s
    range: [0 deg/s, 2000 deg/s]
    symbol: θ̇0
    source: "a release or impact tumble rate (not stated); α2 = c2|θ̇0| of eq. 54 vanishes for a start at rest"
seed: 0
claims:
  - id: s7-lyapunov-decreasing
    claim: "The Lyapunov function V of eq. 55 never increases along the linearised motion (eq. 54)."
    where: "Text S7.1, eqs. 55-56"
    paper_value: true
    computed: lyapunov_nonincreasing
  - id: s7-lyapunov-strictly-negative
    claim: "The derivative of the Lyapunov function V is strictly negative along the motion."
    where: "Text S7.1, the sentence before eq. 55"
    paper_value: true
    computed: lyapunov_rate_strictly_negative
    note: "Eq. 56 makes V̇ = -α2 θ̇², which is zero wherever θ̇ = 0; along this run θ̇ passes through zero {pitch_rate_zeros:.0f} times (at every turning point of the oscillation). So V̇ ≤ 0, not < 0. The stability the text concludes still follows, by LaSalle's invariance principle (V̇ ≡ 0 forces θ̇ ≡ 0 and then θ = 0), not from a strictly negative derivative."
  - id: s7-eq56
    claim: "Along the solution of eq. 54, dV/dt = -α2 θ̇² (eq. 56)."
    where: "Text S7.1, eq. 56"
    paper_value: true
    computed: eq56_holds
    note: "Eq. 56 is an identity: dV/dt along eq. 54 is computed exactly (the chain rule through eq. 55's V, its partials by complex step) and compared with -α2 θ̇², relative to the size of dV/dt's two terms."
  - id: s7-nonlinear-energy
    claim: "For the nonlinear eq. 52 the energy ½Iθ̇² + α1(1 - cos θ) never increases (free fall is upright-stable)."
    where: "Text S7.1, eq. 52"
    paper_value: true
    computed: energy_nonincreasing
  - id: s7-eq57-closed-form
    claim: "Eq. 57 (ż = -g t) has a closed-form solution in confluent hypergeometric functions."
    where: "Text S7.1, eqs. 57-58"
    paper_value: true
    computed: eq57_closed_form_matches
    note: "The derived form (not the printed one) matches DOP853 over three decay times."
  - id: s7-eq58-as-printed
    claim: "Eq. 58 as printed solves eq. 57."
    where: "Text S7.1, eq. 58"
    paper_value: true
    computed: eq58_as_printed_solves
    note: "Corrected: θ = e^{-a t/2 - i√b t²/2}[C1 M(1/4 - i a²/(16√b), 1/2, i√b t²) + C2 t M(3/4 - i a²/(16√b), 3/2, i√b t²)]."
  - id: s7-eq58-exponent
    claim: "Eq. 58's prefactor e^{-0.5 t (a + i√(bt))} is right."
    where: "Text S7.1, eq. 58"
    paper_value: true
    computed: eq58_exponent_solves
    note: "The power of t: the phase is -i√b t²/2, not -i√b t^{3/2}/2 (√(bt) should be √b t)."
  - id: s7-eq58-argument
    claim: "Eq. 58's hypergeometric argument i√(bt) is right."
    where: "Text S7.1, eq. 58"
    paper_value: true
    computed: eq58_argument_solves
    note: "The power of t: the argument is i√b t², not i√(b t)."
  - id: s7-eq58-sign
    claim: "The first parameter of eq. 58's second function, 3/4 + i a²/(16√b), is right."
    where: "Text S7.1, eq. 58"
    paper_value: true
    computed: eq58_sign_solves
    note: "Sign: 3/4 - i a²/(16√b), the same imaginary part as the first function's 1/4 - i a²/(16√b)."
  - id: s7-eq58-second-parameter
    claim: "The second parameter of eq. 58's second function, 3/4, is right."
    where: "Text S7.1, eq. 58"
    paper_value: true
    computed: eq58_second_solves
    note: "Parameter: 3/2 (Kummer's second solution s^{1-β} M(κ-β+1, 2-β, s) with β = 1/2)."
  - id: s7-eq58-factor
    claim: "Eq. 58's second term needs no factor in front of its hypergeometric function."
    where: "Text S7.1, eq. 58"
    paper_value: true
    computed: eq58_factor_solves
    note: "Missing factor: the second solution carries t (from s^{1/2} with s = i√b t²)."
