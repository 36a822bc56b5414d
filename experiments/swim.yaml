# Text S5: the 10-degree-of-freedom model, a swimming run from rest under water.
id: swim
title: 10-DOF swimming run from rest (rigid-body Lagrangian dynamics + quasi-steady blade elements)
source: {section: Text S5, figure: "Fig. S11 A-D; Movie S6; Fig. S2", equation: "eqs. 9-48"}
analysis: swim
description: >
  The full model of Text S5: body and two wings (10 generalised coordinates, eq. 9),
  D(q) q'' + C q' + g = tau with D from Jacobians derived from the joint axes (the
  printed eqs. 12 and 22-26 contain misprints, recorded below), buoyancy at a centre
  of buoyancy above the centre of mass, body drag and damping torque, N blade-element
  strips per wing, hinge flexures, transmission and a sinusoidal actuator torque.
  The robot starts at rest, upright, wings at neutral; the summary follows Text S7.2.
  Every constant the paper does not state is an assumption below. See docs/dynamics.md.
params:
  frequency: {value: 11 Hz, symbol: f, source: "Movie S6 (experiment and simulation at 11 Hz); override with --set frequency=9Hz"}
  duration: {value: 2 s, description: "simulated time from rest; not stated"}
  fluid_density: {value: 1000 kg/m^3, symbol: ρ, source: "water (Text S5.3.1: ~900x air); 1.2 kg/m^3 for air"}
  gravity: {value: 9.8 m/s^2, symbol: g, source: Table S2}
  robot_mass: {value: 175 mg, symbol: m, source: "Movie S1 legend (175 mg robot); Table S2 gives 170 mg"}
  wing_mass: {value: 1 mg, source: "Table S1 (wing and wing hinge, 1 mg each)"}
  drag_coefficient_min: {value: 0.4, symbol: C_D0, source: "Text S5.3.2, eq. 35"}
  drag_coefficient_max: {value: 3.4, symbol: C_Dmax, source: "Text S5.3.2, eq. 35"}
  lift_coefficient: {value: 1.8, symbol: C_L0, source: "Text S5.3.2, eq. 34"}
  body_area_z: {value: 94 mm^2, symbol: S_z, source: "Table S2 (top plate area A_t)"}
  wetted_area: {value: 180 mm^2, symbol: S_w, source: "Table S2 (wetted area A_w)"}
  body_drag_coefficient: {value: 1.0, symbol: C_d, source: "Table S2 (robot drag coefficient C_D = 1)"}
  steady_periods: {value: 5, description: "K: summaries use the last K flapping periods"}
  initial_roll: {value: 0 deg, symbol: φ0}
  initial_pitch: {value: 0 deg, symbol: θ0}
  initial_yaw: {value: 0 deg, symbol: ψ0}
  actuator_asymmetry: {value: 0, description: "0 = the symmetric drive of eqs. 45-46 (A_l = -A_r in this frame convention)"}
  backend: {value: auto, description: "the kernels (compiled by numba when installed; RK45 runs as one compiled loop); numpy: the reference route (numpy D and Coriolis term, same kernel loads)"}
  solver: {value: RK45, description: "explicit RK45 (non-stiff once wing added mass is on); Radau/BDF/LSODA for the paper's stiff model"}
  rtol: {value: 1e-4, description: "solver relative tolerance (absolute: 1 nm, 0.1 µrad, 1e-4 rad/s); 1e-6 changes the 11 Hz summary by < 0.01 %"}
  samples_per_period: {value: 40, description: "output samples per flapping period"}
  strips: {value: 20, symbol: N, description: "blade elements per wing; 40 changes the 11 Hz summary by < 1 %"}
assumptions:
  actuator_amplitude:
    value: 28 uN*m
    range: [15 uN*m, 80 uN*m]
    symbol: A
    source: "blocked force 75 mN / transmission ratio 2666 rad/m (RoboBee actuator and transmission as quoted in public RoboBee models; robobee-parameters sheet B); the drive voltage under water is not reported"
  transmission_stiffness:
    value: 70 uN*m/rad
    range: [50 uN*m/rad, 90 uN*m/rad]
    symbol: K_t
    source: "flexure 28.2 + actuator k_a/T^2 = 42.2 µN·m/rad (Steinmeyer et al. ICRA 2019 values, via public RoboBee models)"
  transmission_damping:
    value: 5 nN*m*s/rad
    range: [3 nN*m*s/rad, 10 nN*m*s/rad]
    symbol: D_t
    source: "structural part only (fluid drag is modelled explicitly); estimate"
  hinge_stiffness:
    value: 4 uN*m/rad
    range: [2 uN*m/rad, 11 uN*m/rad]
    symbol: K_h
    source: "3-11 µN·m/rad for the standard wing hinge (public RoboBee models); ~4 µN·m/rad for the 0.65-scaled wing (scaling ∝ s^5, robobee-parameters sheet F)"
    calibrated_to: [movie-s1-lift-carries-weight]  # the wing's 0.65 scale balances the weight in hover
  hinge_damping:
    value: 1 nN*m*s/rad
    range: [0.5 nN*m*s/rad, 5 nN*m*s/rad]
    symbol: D_h
    source: "2 nN·m·s/rad tuned for the standard wing (public RoboBee models), halved for the scaled wing; estimate"
  hinge_stop:
    value: 70 deg
    range: [60 deg, 90 deg]
    source: "NOT in the paper's model (eqs. 43-44 are a linear spring). A flexure hinge meets a limit; no measured limit of the hybrid's hinge is published. RoboBee models quote passive pitch amplitudes of ±40-70° in air (robobee-parameters sheet C) and the MFI design asked for 90° of wing rotation (Wood et al., 'Microrobotics using composite materials: the micromechanical flying insect thorax'); 70° is an estimate inside that band. --set hinge_stop_stiffness=0 gives the paper's model exactly"
  hinge_stop_stiffness:
    value: 4000 uN*m/rad
    range: [1000 uN*m/rad, 10000 uN*m/rad]
    source: "an estimate: a stiff one-sided spring, far stiffer than K_h, so that the hinge passes its stop only by a small margin (tests/physics/dynamics/test_dynamics_hinge_stop.py states it); 0 switches the stop off"
  wing_length:
    value: 7.8 mm
    range: [7.8 mm, 12.4 mm]
    symbol: R
    source: "standard RoboBee wing 12.0 mm scaled by 0.65 so that the quasi-steady hover lift at 265 Hz balances 175 mg (robobee-parameters sheet F: an inference, calibrated, not quoted)"
    calibrated_to: [movie-s1-lift-carries-weight]  # the wing's 0.65 scale balances the weight in hover
  mean_chord:
    value: 2.82 mm
    range: [2.8 mm, 4.4 mm]
    source: "area / length of the scaled wing (22 mm^2 / 7.8 mm); standard wing 53 mm^2 / 12 mm = 4.41 mm"
    calibrated_to: [movie-s1-lift-carries-weight]  # the wing's 0.65 scale balances the weight in hover
  root_offset:
    value: 2.4 mm
    range: [2.3 mm, 5.6 mm]
    source: "stroke axis to membrane root 3.73 mm (RoboBee CAD) x 0.65"
    calibrated_to: [movie-s1-lift-carries-weight]  # the wing's 0.65 scale balances the weight in hover
  wing_cm_span: {value: 4.0 mm, range: [3 mm, 6 mm], source: "estimate: wing + hinge COM near mid-span of the scaled wing, consistent with the stroke inertia"}
  wing_cm_chord: {value: 0.5 mm, range: [0.3 mm, 1 mm], source: "estimate: about 1/5 of the mean chord behind the leading edge"}
  wing_inertia_stroke:
    value: 21.6 mg*mm^2
    range: [15 mg*mm^2, 51.1 mg*mm^2]
    source: "51.1 mg·mm^2 for the standard wing (Jafferis 2016 via public RoboBee models) x 0.65^2; puts the stroke resonance in air at ~265 Hz"
    calibrated_to: [movie-s1-lift-carries-weight]  # the wing's 0.65 scale balances the weight in hover
  wing_inertia_pitch:
    value: 0.52 mg*mm^2
    range: [0.4 mg*mm^2, 3.6 mg*mm^2]
    source: "1.23 mg·mm^2 for the standard wing x 0.65^2 (robobee-parameters sheet F)"
    calibrated_to: [movie-s1-lift-carries-weight]  # the wing's 0.65 scale balances the weight in hover
  actuator_inertia:
    value: 3.5 mg*mm^2
    range: [2 mg*mm^2, 6 mg*mm^2]
    source: "actuator mass 25 mg (Table S1) / T^2 with T = 2666 rad/m"
  body_inertia_xx: {value: 8.1e-9 kg*m^2, range: [3.1e-9 kg*m^2, 8.1e-9 kg*m^2], source: "built up from Table S1 components with assumed geometry (robobee-parameters sheet E); 3.1e-9 if scaled by mass from the 81 mg RoboBee"}
  body_inertia_yy: {value: 8.0e-9 kg*m^2, range: [2.9e-9 kg*m^2, 8.0e-9 kg*m^2], source: "as body_inertia_xx"}
  body_inertia_zz: {value: 5.4e-9 kg*m^2, range: [1.0e-9 kg*m^2, 5.4e-9 kg*m^2], source: "as body_inertia_xx; the outriggers dominate yaw"}
  displaced_volume:
    value: 43.75 mm^3
    range: [35 mm^3, 50 mm^3]
    symbol: V_disp
    source: "Text S5.3.1: buoyancy is nearly 25 % of the weight, 0.25 x 175 mg / 1000 kg/m^3 (eq. 62's F_bb = 0.2 mN would be 12 %)"
  buoyancy_height:
    value: 2 mm
    range: [0 mm, 4 mm]
    source: "l = 2 mm of eq. 62 (COM to centre of pressure); Text S7.2: the COM is below the centre of pressure"
  pressure_height:
    value: 2 mm
    range: [0 mm, 4 mm]
    source: "the same l; eq. 28 puts the drag at the COM (0 mm), Text S7.1 relies on it acting above"
  body_area_x: {value: 120 mm^2, range: [100 mm^2, 150 mm^2], source: "side area, estimate (robobee-parameters sheet C)"}
  body_area_y: {value: 120 mm^2, range: [100 mm^2, 150 mm^2], source: "side area, estimate"}
  torque_coefficient:
    value: 1.0
    range: [0.5, 2.0]
    symbol: C_T
    source: "eq. 29 (Text S5) names C_T the body torque coefficient and states no value. Value: chosen so that 1/2 C_T ρ r S_w^2 = 4.9e-8 kg·m^2 matches A_2 = 5e-8 of eq. 62 (with r = 3 mm). Range: a factor of two either side, of the order of a bluff body's drag coefficient, which the robobee-parameters sheet (D) advises for a rotational-drag coefficient (C_d 1.0-2.0 for a flat plate broadside at Re 100-200; its C_T of 0.05-0.2 is tangential skin friction, another coefficient)"
  moment_arm: {value: 3 mm, range: [2 mm, 6 mm], symbol: r, source: "estimate, with C_T above"}
  added_mass_length: {value: 5 mm, range: [5 mm, 8 mm], symbol: l, source: "Text S5.3.1 sets l to the robot width: 5 mm for the airframe (estimate) to 8 mm for the gas chamber (an 8 x 8 x 5 mm box, robobee-parameters sheet E)"}
  pivot_offset: {value: 1 mm, range: [0 mm, 3 mm], source: "lateral stroke-axis offset, estimate (public RoboBee models: 3 mm)"}
  pivot_height: {value: 10 mm, range: [7 mm, 12 mm], source: "COM to wing stroke axes: 9 mm for the RoboBee, the hybrid's chamber lowers the COM ~3 mm (robobee-parameters sheet C)"}
  cop_gamma: {value: 5.0, range: [1, 10], symbol: γ, source: "eq. 41's fitting parameter; 5 in public RoboBee models citing Chen IROS 2016"}
  wing_added_mass:
    value: 1.0
    alternatives: [0.0, 1.0]
    source: "NOT in the paper's model (Text S5.3.2 leaves wing added mass out). Strip-theory flat-plate added mass (π ρ c²/4 per unit span); under water it is ~70x the wing's own stroke inertia. 0 gives the paper's model exactly (stiff: use --set solver=LSODA)"
inputs: {}
seed: 6
claims:
  - id: s5-eq12-misprint
    claim: "Eq. 12 as printed (first term dD_kj/dq_j) gives a Christoffel matrix with Ddot - 2C skew-symmetric, as a correct one must."
    where: "Text S5.2.1, eq. 12"
    paper_value: true
    computed: eq12_printed_skew
    note: "The printed first term differentiates by q_j; with dD_kj/dq_i (the standard Christoffel symbol) Ddot - 2C is skew to rounding (eq12_corrected_skew = 1) and energy is conserved (tests)."
  - id: s5-eq22-misprint
    claim: "Eq. 22 as printed is the velocity Jacobian of the right wing's centre of mass."
    where: "Text S5.2.3, eq. 22"
    paper_value: true
    computed: eq22_printed_matches
    note: "Columns such as R_ψR_θ S_e1 d_rb and R_b S_e3 d_rw apply a body-frame skew matrix to a world-frame vector; the correct columns are (R_ψR_θ e1) × d_rb and (R_b e3) × d_rw. They agree only when the rotations are zero (values: eq22_printed_error)."
  - id: s5-eq23-ok
    claim: "Eq. 23 as printed is the angular-velocity Jacobian of the right wing."
    where: "Text S5.2.3, eq. 23"
    paper_value: true
    computed: eq23_printed_matches
  - id: s5-eq25-misprint
    claim: "Eq. 25 as printed (R_cf read as the R_f of eqs. 17, 19, 24) is the velocity Jacobian of the left wing's centre of mass."
    where: "Text S5.2.4, eq. 25"
    paper_value: true
    computed: eq25_printed_matches
    note: "Eqs. 25-26 name the left-wing flip R_cf where eqs. 17, 19, 24 call it R_f, and eq. 25 mixes frames as eq. 22 does; with R_f = R_z(180°) it is wrong even upright, since R_f (e3 × d) ≠ (R_f e3) × d."
  - id: s5-eq26-ok
    claim: "Eq. 26 as printed (R_cf read as R_f) is the angular-velocity Jacobian of the left wing."
    where: "Text S5.2.4, eq. 26"
    paper_value: true
    computed: eq26_printed_matches
  - id: movie-s6-upright-11hz
    claim: "At 11 Hz under water the simulated robot stays passively upright (max |pitch| and |roll| below 90°) during the run."
    where: "Movie S6 legend"
    paper_value: true
    computed: upright
  - id: movie-s6-stable-ascent-11hz
    claim: "At 11 Hz the simulated robot is passively upright stable during ascent: both Text S7.2 conditions hold (upright and rising)."
    where: "Movie S6 legend; Text S7.2"
    paper_value: true
    computed: stable
    note: "With a drive of {actuator_amplitude|uN*m:.0f} µN·m the wings lift {mean_wing_vertical_force|mN:.2f} mN against {net_weight|mN:.2f} mN of weight net of buoyancy, and the robot's mean ascent speed is {mean_ascent_speed|cm/s:.1f} cm/s; swim-sweep calibrates the drive to Fig. S2's 2 cm/s and checks this claim under it."
