# Text S6 (eqs. 49-51), Fig. S11 E/F, Fig. S2 B: body orientation from labelled video points.
id: pose
title: Roll, pitch and yaw from labelled video points (eq. 49), and the pitch amplitude
source: {section: Text S6, figure: "Fig. S11 E/F; Fig. S2 B", equation: "eqs. 49-51"}
analysis: pose
fit: true
description: >
  Each frame's labelled reference points, taken relative to the labelled
  centroid and scaled to metres (eq. 51), are matched by the projection of a
  geometric model of the robot rotated by R = R_ψ R_θ R_φ (eqs. 49-50), under
  the bounds -π ≤ φ, θ, ψ ≤ π, from a closed-form start, its mirror and spread
  starts. Every frame gets Gauss-Newton standard errors and a status (ok,
  ambiguous, degenerate); the pitch amplitude follows the paper (the two
  frames of extreme pitch) and, for a steady sequence, a periodic fit. Run it
  on your own frames with
  `beerepro fit pose --labels LABELS.csv --geometry GEOMETRY.csv --scale "0.05 mm"`.
  The shipped labels are SYNTHETIC (the paper's frames are not published).
params:
  scale: {value: 0.125 mm, symbol: s, description: "length per pixel (eq. 51)", source: "the synthetic camera (Text S6 takes s from the aquarium; `beerepro run scale` recovers 0.1249 ± 0.0001 mm from the shipped aquarium labels)"}
  view: {value: paper, description: "paper: image axes = rows 1-2 of R, as eq. 49 prints; side: u = x, v = -z"}
  loss: {value: squares, description: "squares: sum of squared distances (default); paper: eq. 49's unsquared sum"}
  centroid: {value: fitted, description: "fitted: the labelled centroid is a noisy observation and its image position is fitted (2 more parameters); labelled: eq. 51 literally, x_c exact"}
  pixel_noise: {value: 0, description: "0: estimate the label noise from the residuals"}
  flapping_frequency: {value: 9 Hz, source: "Fig. S2 B (swimming at 9 Hz)"}
  spread_starts: 8
  ambiguity_chi2: {value: 9, description: "Δχ² below which a different minimum makes a frame ambiguous (3 σ)"}
  min_periodic_frames: 12
  frame_image: {value: none, description: "PNG of a frame to draw over, e.g. frames/f{frame:05d}.png relative to the labels file; none: draw on blank axes"}
assumptions:
  frame_rate:
    value: 60 Hz
    range: [30 Hz, 240 Hz]
    source: "not stated for the swimming videos; 60 frames/s assumed for the synthetic sequence (Movie S4 part 1 was 30 fps)"
inputs:
  labels:
    path: data/pose_labels_synthetic.csv
    synthetic: true
    generator: beerepro generate pose --seed 20170906
    description: "180 frames (3 s at 60 fps) of 11 labelled points + centroid, 1.5 px noise, pitch 1° + 3° sin(2π 9 Hz t)"
  geometry:
    path: data/pose_geometry.csv
    synthetic: true
    generator: beerepro generate pose-geometry
    description: "robot model: 20 mm beams (Table S2), 94 mm² × 5.75 mm chamber (Table S2, Text S2), assumed placements"
seed: 20170906
claims:
  - id: s6-synthetic-pitch-amplitude
    claim: "Self-consistency check: the pitch amplitude recovered from the synthetic labels (periodic fit) equals the generator's 3° within three of its standard errors (about 0.05° each)."
    where: Text S6; generator beerepro.synthetic.pose
    paper_value: 3
    unit: deg
    computed: pitch_amplitude_periodic
    tolerance: {abs: 0.15}
    target: true
    shipped_only: true
    note: "Not a reproduction of the paper."
    note_shipped: "The shipped labels are synthetic: the paper value is the generator's own input, so agreement is a round trip."
  - id: fig-s2b-pitch-below-5deg
    claim: "When flapping at 9 Hz the robot's pitch amplitude is smaller than 5°."
    where: Fig. S2 B legend
    paper_value: [0, 5]
    unit: deg
    computed: pitch_amplitude
    verdict: not-checkable
    note: "Needs the paper's swimming frames, which are not published."
    note_shipped: "The computed value is from SYNTHETIC labels whose pitch amplitude was chosen to honour the statement."
