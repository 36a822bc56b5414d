# Text S5: identify the model's unstated constants against every observation of the swimming and flying robot.
id: swim-identify
title: Identification of the 10-DOF model's unstated constants against Fig. S2, Movies S1, S5, S6
source: {section: "Text S5; Text S7.2", figure: "Fig. S2 A-B; Fig. S8; Movies S1, S5, S6", equation: "eqs. 9-48"}
analysis: swim-identify
description: >
  The model of experiments/swim.yaml leaves most constants unstated. Every assumption
  below with a range is an unknown; `beerepro identify swim` searches that box as a
  constrained optimisation: at every point the drive is solved for the 9 Hz ascent target
  (a 1-D root find), the 9 Hz pitch amplitude over its bound is the objective, and the
  other observations are constraints; CMA-ES (the cma package) runs from many starts,
  the first on the corners and faces of the unknowns the 9 Hz pitch is most sensitive to.
  It does so for the paper's model (no wing added mass) and for the shipped one
  (strip-theory wing added mass), reruns each start's best set at the reference
  settings, and writes what it found to experiments/data/swim_identified*.  This spec,
  as `run` runs it, reads those files, runs the identified sets again at every
  observation and checks the claims.
params:
  search: {value: false, description: "false: check the committed identified set; `beerepro identify swim` sets true"}
  fit_on: {value: all, description: "the observations the search fits: all of the new design (the previous design's 5 Hz plunge judged beside); swim-identify-fig-s2 and swim-identify-movies fit a subset and predict the rest"}
  models: {value: both, description: "the models searched and checked: both (the paper's as printed and the shipped one), or one of them"}
  body_added_inertia: {value: 0, description: "the body's rotational added inertia in water, a model variant (0: none, as in the paper's model and the shipped one); swim-identify-body-added-mass sets 1"}
  body_length: {value: 20 mm, description: "height of the body along z_b for the flat-plate estimate of that added inertia: the airframe with the gas chamber below it, about 2 cm (an estimate; issue 23's flat-plate estimate takes a 2 cm body)"}
  starts: {value: 50, description: "CMA-ES starts per model (beerepro identify swim --starts N)"}
  start_evaluations: {value: 32, description: "model evaluations allowed per start (4 generations of 8)"}
  popsize: {value: 8, description: "CMA-ES population per generation"}
  sigma0: {value: 0.15, description: "CMA-ES initial step, a fraction of every range"}
  corner_dimensions: {value: 5, description: "the first starts take the corners (32) and faces (10) of the 5 unknowns the 9 Hz pitch amplitude is most sensitive to in the pilot"}
  refine_starts: {value: 5, description: "when no start found a feasible set: the 5 best starts continue with CMA-ES from their best points, a smaller step, for the thin regions a first phase finds but cannot converge in (the planted-truth benchmark needs it)"}
  refine_sigma: {value: 0.05}
  refine_evaluations: {value: 48}
  pilot_samples: {value: 96, description: "Latin-hypercube runs at 9 Hz that rank the unknowns"}
  tolfun: {value: 1e-3, description: "a start has converged when its population's merits and its recent best merits each span less than this (cma's tolfun); it must not be below the screening error of the objective (tables/accuracy.csv), or noise keeps it from ever stopping"}
  tolx: {value: 1e-4, description: "or when its step is below this fraction of every range (cma's tolx)"}
  plateau_generations: {value: 0, description: "or when its best merit improved by less than plateau_tolerance over this many generations (0: off): the criterion a merit with noise in every evaluation can meet"}
  plateau_tolerance: {value: 0, description: "that improvement, in merit (the 9 Hz pitch amplitude over its bound)"}
  feasible_margin: {value: 0.9, description: "a start stops once it meets every observation with the 9 Hz pitch amplitude at most 0.9 of its bound"}
  drive_target_speed: {value: 1.25 cm/s, description: "the 9 Hz ascent speed the drive is solved for at every point: the pitch amplitude grows with the drive, so the low end of the Fig. S2 A band (1-3 cm/s) is where the pitch bound is easiest to meet; a quarter of the tolerance above the edge leaves room for the screening error. The front covers the whole band"}
  speed_tolerance: {value: 0.05 cm/s, description: "how close the drive solve brings the 9 Hz ascent speed to its target"}
  drive_cap: {value: 0 uN*m, description: "largest drive solved for (0: the actuator_amplitude range's high end); 28 uN*m holds the drive to the quoted actuator"}
  rated_torque: {value: 28 uN*m, source: "blocked force 75 mN / transmission ratio 2666 rad/m (robobee-parameters sheet B), as actuator_amplitude's value"}
  front_low: {value: 1 cm/s, description: "the 9 Hz front from the lower edge of the ascent band"}
  front_high: {value: 3 cm/s, description: "to its upper edge"}
  front_points: {value: 5}
  front_sets: {value: 6, description: "best sets (one per start) the front re-solves at each ascent speed"}
  lift_runs: {value: 9, description: "runs in air per reported set, the drive changed by up to lift_perturbation"}
  lift_perturbation: {value: 1e-9, description: "largest relative drive change: the lift in air is judged on the median over these runs (the hinge beats on its stop, so one run's ratio is not a periodic state)"}
  mechanism_points: {value: 5, description: "tables/mechanism.csv: the drive, torque_coefficient (C_T r at the set's moment arm), body_inertia_yy and pivot_height each moved over 5 levels of its range from the identified set, at the screening settings"}
  pinned_fraction: {value: 0.1, description: "an unknown is pinned when the feasible points span under a tenth of its range"}
  swim_frequency: {value: 9 Hz, source: "Fig. S2 B (flapping at 9 Hz); Movie S5 part 2 (new design at its resonant frequency)"}
  target_ascent_speed: {value: 2 cm/s, source: "Fig. S2 A legend: the robot swims toward the water surface at 2 cm/s"}
  ascent_tolerance: {value: 1 cm/s, description: "a single reported speed read as 'about 2 cm/s': 1-3 cm/s (swim-sweep uses 1-4)"}
  pitch_limit: {value: 5 deg, source: "Fig. S2 B legend: the pitch amplitude is smaller than 5°"}
  low_frequency: {value: 5 Hz, source: "Movie S5 legend: unstable and plunges downward at 5 Hz (previous design)"}
  high_frequency: {value: 11 Hz, source: "Movie S5 legend (stable, swims upward at 11 Hz); Movie S6 (upright during ascent at 11 Hz)"}
  flight_frequency: {value: 265 Hz, source: "Movie S1 legend (265 wingbeats per second); Fig. S8 (driving frequency 265 Hz)"}
  air_density: {value: 1.2 kg/m^3, source: "air at 20 °C"}
  flight_duration: {value: 0.0755 s, description: "20 periods at 265 Hz from rest, body clamped (as experiments/hover.yaml)"}
  flight_solver: {value: RK45, description: "solver of the run in air for both models and at every stage (the air run is not stiff)"}
  flight_rtol: {value: 1e-4, description: "its relative tolerance: screen_rtol is too coarse for the lift-to-weight ratio near the hinge resonance (it flipped that observation in a trial search), and the air run is cheap, so it keeps the reference tolerance at every stage"}
  frequency: {value: 9 Hz, symbol: f, source: "replaced by each observation's frequency below"}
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
  backend: {value: auto, description: "numba kernels when numba is installed (10x faster), else the numpy reference route"}
  solver: {value: RK45, description: "explicit RK45 (non-stiff once wing added mass is on); Radau/BDF/LSODA for the paper's stiff model"}
  rtol: {value: 1e-4, description: "solver relative tolerance (absolute: 1 nm, 0.1 µrad, 1e-4 rad/s); 1e-6 changes the 11 Hz summary by < 0.01 %"}
  paper_solver: {value: RK45, description: "solver of the paper's model (no wing added mass) at the reference settings: RK45 is stability-limited there but at equal final-state accuracy costs about what ROS34PW2 does (benchmarks/bench_dynamics.py, docs/dynamics.md), and it is an integrator independent of the screening's"}
  paper_rtol: {value: 1e-4, description: "relative tolerance of paper_solver (the reference settings: the identified set and every reference rerun)"}
  screen_rtol: {value: 1e-2, description: "relative tolerance of the screening and refinement runs of both models; the reference reruns measure its error on every observation (tables/accuracy.csv)"}
  screen_paper_solver: {value: ROS34PW2, description: "screening solver of the paper's model: at screen_rtol the stiff Rosenbrock-W method takes about half the right-hand sides of RK45, which is stability-limited there"}
  confirm_samples: {value: 12, description: "best starts per model whose best point is rerun at the reference settings; the identified set is the best of them"}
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
inputs:
  identified:
    path: data/swim_identified.csv
    description: "the identified set of each model, written by `beerepro identify swim` (manifest: swim_identified.json)"
  samples:
    path: data/swim_identified_samples.csv
    description: "every point of that search (stage search, start: which start) and the reference reruns (stage reference, of_sample: the point rerun)"
  starts:
    path: data/swim_identified_starts.csv
    description: "how each start stopped: on CMA-ES's own criteria (converged), on its budget, or feasible"
  front:
    path: data/swim_identified_front.csv
    description: "the 9 Hz front: the best sets with the drive solved for each ascent speed of the band"
  pilot:
    path: data/swim_identified_pilot.csv
    description: "the pilot's first-order sensitivity of the 9 Hz pitch amplitude to each unknown"
  bound_identified:
    path: data/swim_identified_pitch-bound.csv
    description: "the bound's best sets (swim-identify-pitch-bound, written by `beerepro identify swim --reading pitch-bound --commit`), whose range columns record the box it searched"
  bound_samples:
    path: data/swim_identified_pitch-bound_samples.csv
    description: "every point of the bound's search and its reference reruns"
  bound_starts:
    path: data/swim_identified_pitch-bound_starts.csv
    description: "how each start of the bound's search stopped: converged (a plateau or cma's own criteria) or on its budget"
  bound_front:
    path: data/swim_identified_pitch-bound_front.csv
    description: "the bound's front: its best sets with the drive solved across the Fig. S2 A band"
seed: 12
claims:
  - id: identify-feasible-paper
    observes: [fig-s2a-ascent-2cm-s, fig-s2b-pitch-under-5deg, movie-s5-low-frequency-plunges, movie-s6-high-frequency-upright, movie-s6-high-frequency-ascends, movie-s1-lift-carries-weight]
    claim: "Within the ranges of the assumptions, the paper's model as printed (no wing added mass, Text S5.3.2) has a parameter set meeting every swimming and flying observation at once."
    where: "Fig. S2 A-B; Movies S1, S5, S6"
    paper_value: true
    computed: feasible_paper
    note: "{starts_paper:.0f} starts ({starts_converged_paper:.0f} converged), {search_points_paper:.0f} points; {feasible_sets_paper:.0f} feasible sets confirmed at the reference settings; smallest 9 Hz pitch amplitude over its bound {min_objective_paper:.3g}."
  - id: identify-paper-fig-s2a-ascent-2cm-s
    observes: [fig-s2a-ascent-2cm-s]
    claim: "With its identified set, the paper's model as printed swims toward the surface at about 2 cm/s at 9 Hz."
    where: "Fig. S2 A legend"
    paper_value: true
    computed: best_meets_fig_s2a_ascent_2cm_s_paper
  - id: identify-paper-fig-s2b-pitch-under-5deg
    observes: [fig-s2b-pitch-under-5deg]
    claim: "With its identified set, the paper's model as printed pitches with an amplitude below 5° at 9 Hz."
    where: "Fig. S2 B legend"
    paper_value: true
    computed: best_meets_fig_s2b_pitch_under_5deg_paper
  - id: identify-paper-movie-s5-low-frequency-plunges
    observes: [movie-s5-low-frequency-plunges]
    claim: "With its identified set, the paper's model as printed is unstable (tips over) and plunges (ends lower than it started) at 5 Hz."
    where: "Movie S5 legend"
    paper_value: true
    computed: best_meets_movie_s5_low_frequency_plunges_paper
  - id: identify-paper-movie-s6-high-frequency-upright
    observes: [movie-s6-high-frequency-upright]
    claim: "With its identified set, the paper's model as printed stays upright (does not tip over: |pitch|, |roll| < 90°, Text S7.2) at 11 Hz."
    where: "Movies S5, S6 legends"
    paper_value: true
    computed: best_meets_movie_s6_high_frequency_upright_paper
  - id: identify-paper-movie-s6-high-frequency-ascends
    observes: [movie-s6-high-frequency-ascends]
    claim: "With its identified set, the paper's model as printed ascends at 11 Hz."
    where: "Movies S5, S6 legends"
    paper_value: true
    computed: best_meets_movie_s6_high_frequency_ascends_paper
  - id: identify-paper-movie-s1-lift-carries-weight
    observes: [movie-s1-lift-carries-weight]
    claim: "With its identified set, the paper's model as printed makes lift at least its weight in air at 265 Hz (median over tiny changes of the drive)."
    where: "Movie S1 legend; Fig. S8"
    paper_value: true
    computed: best_meets_movie_s1_lift_carries_weight_paper
  - id: identify-feasible-added-mass
    observes: [fig-s2a-ascent-2cm-s, fig-s2b-pitch-under-5deg, movie-s5-low-frequency-plunges, movie-s6-high-frequency-upright, movie-s6-high-frequency-ascends, movie-s1-lift-carries-weight]
    claim: "Within the ranges of the assumptions, the shipped model (strip-theory wing added mass) has a parameter set meeting every swimming and flying observation at once."
    where: "Fig. S2 A-B; Movies S1, S5, S6"
    paper_value: true
    computed: feasible_added_mass
    note: "{starts_added_mass:.0f} starts ({starts_converged_added_mass:.0f} converged), {search_points_added_mass:.0f} points; {feasible_sets_added_mass:.0f} feasible sets confirmed at the reference settings; smallest 9 Hz pitch amplitude over its bound {min_objective_added_mass:.3g}."
  - id: identify-added-mass-fig-s2a-ascent-2cm-s
    observes: [fig-s2a-ascent-2cm-s]
    claim: "With its identified set, the shipped model swims toward the surface at about 2 cm/s at 9 Hz."
    where: "Fig. S2 A legend"
    paper_value: true
    computed: best_meets_fig_s2a_ascent_2cm_s_added_mass
  - id: identify-added-mass-fig-s2b-pitch-under-5deg
    observes: [fig-s2b-pitch-under-5deg]
    claim: "With its identified set, the shipped model pitches with an amplitude below 5° at 9 Hz."
    where: "Fig. S2 B legend"
    paper_value: true
    computed: best_meets_fig_s2b_pitch_under_5deg_added_mass
  - id: identify-added-mass-movie-s5-low-frequency-plunges
    observes: [movie-s5-low-frequency-plunges]
    claim: "With its identified set, the shipped model is unstable (tips over) and plunges (ends lower than it started) at 5 Hz."
    where: "Movie S5 legend"
    paper_value: true
    computed: best_meets_movie_s5_low_frequency_plunges_added_mass
  - id: identify-added-mass-movie-s6-high-frequency-upright
    observes: [movie-s6-high-frequency-upright]
    claim: "With its identified set, the shipped model stays upright (does not tip over: |pitch|, |roll| < 90°, Text S7.2) at 11 Hz."
    where: "Movies S5, S6 legends"
    paper_value: true
    computed: best_meets_movie_s6_high_frequency_upright_added_mass
  - id: identify-added-mass-movie-s6-high-frequency-ascends
    observes: [movie-s6-high-frequency-ascends]
    claim: "With its identified set, the shipped model ascends at 11 Hz."
    where: "Movies S5, S6 legends"
    paper_value: true
    computed: best_meets_movie_s6_high_frequency_ascends_added_mass
  - id: identify-added-mass-movie-s1-lift-carries-weight
    observes: [movie-s1-lift-carries-weight]
    claim: "With its identified set, the shipped model makes lift at least its weight in air at 265 Hz (median over tiny changes of the drive)."
    where: "Movie S1 legend; Fig. S8"
    paper_value: true
    computed: best_meets_movie_s1_lift_carries_weight_added_mass
