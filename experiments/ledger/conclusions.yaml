# The supplement's conclusions, each in our words with its place in the text, the claims it rests on and
# the rule that decides it (beerepro/engine/claims/conclusions.py says how). `beerepro report` decides each
# on the paper's numbers, on the recomputed values and, where a corrected reading is named, on that;
# REPORT.md and report.html open with the table, and `report --strict` guards the decisions
# (experiments/conclusions-baseline.csv).
conclusions:
  - id: takeoff-buys-a-minute
    conclusion: "One electrolytic take-off costs the energy of about 10 mg of battery, worth 40-60 s of hovering."
    where: "Text S1, para 4"
    holds: [text-s1/s1-battery-10mg, text-s1/s1-flight-40-60s]
    corrected: {text-s1/s1-battery-10mg: text-s1/s1-battery-corrected, text-s1/s1-flight-40-60s: text-s1/s1-flight-corrected}
  - id: small-plates-resist-less
    conclusion: "Plates of smaller finger width and gap resist less: the 0.1 mm plates beat the 0.2 mm design."
    where: "Text S1, paras 2-4"
    compare: [plate-resistance/s1-r59, "<", plate-resistance/s1-r98]
  - id: openings-keep-water-out
    conclusion: "The 34 µm openings hold the water out of the 5.75 mm chamber by capillary pressure."
    where: "Text S2, para 3"
    holds: [fig-s4/s2-34um-ok]
  - id: openings-slow-the-takeoff
    conclusion: "Micro-openings release detonation energy and lower the take-off speed."
    where: "Text S4, para 2; Fig. S6 A/B"
    compare: [takeoff-speed/s4-example-sealed-2.0, ">", takeoff-speed/s4-example-openings-1.4]
  - id: water-takes-the-impulse
    conclusion: "With micro-openings most of the net impulse goes to the water; the robot keeps within 10 % of it."
    where: "Text S4, after eq. 7"
    holds: [water-momentum/s4-10pct-openings]
  - id: wings-carry-the-robot
    conclusion: "Flapping at 265 Hz in air, the wings lift the robot's weight: it hovers."
    where: "Movie S1 legend"
    holds: [hover/movie-s1-lift-carries-weight]
  - id: swims-upright-at-11-hz
    conclusion: "At 11 Hz the robot ascends passively upright, without feedback."
    where: "Movie S6 legend; Text S7.2, para 1"
    holds: [swim/movie-s6-upright-11hz, swim/movie-s6-stable-ascent-11hz]
  - id: upright-in-free-fall
    conclusion: "With its centre of mass below its centre of pressure the robot is passively upright in free fall."
    where: "Text S7.1"
    holds: [freefall/s7-lyapunov-decreasing, freefall/s7-nonlinear-energy]
  - id: pitch-falls-with-frequency
    conclusion: "Body pitch amplitude and pitch offset decrease as the flapping frequency increases."
    where: "Text S7.2, para 8; Fig. S12 F"
    holds: [fig-s12/s7-amplitude-monotonic, fig-s12/s7-bias-monotonic]
  - id: factor-of-three
    conclusion: "Halving the flapping frequency from 10 Hz to 5 Hz changes the pitch amplitude threefold."
    where: "Text S7.2, para 8; Fig. S12 D/E"
    holds: [fig-s12/s7-factor-three]
