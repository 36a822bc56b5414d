# Text S6, eq. 51: the length scale s from the aquarium's known dimensions.
id: scale
title: Length per pixel from two labelled points a known distance apart
source: {section: Text S6, equation: "eq. 51"}
analysis: scale
fit: true
description: >
  The scaling constant s of eq. 51 is the known distance between two labelled
  points over their distance in pixels, averaged over the frames that label
  both. The paper used the aquarium (30 × 15 × 15 cm). Run it on your own
  labels with `beerepro fit scale --labels FILE --known-length "30 cm"
  --point-a NAME --point-b NAME`. The shipped labels are SYNTHETIC.
params:
  known_length: {value: 30 cm, source: "Text S6: the aquarium is 30 × 15 × 15 cm"}
  point_a: tank_top_left
  point_b: tank_top_right
inputs:
  labels:
    path: data/scale_aquarium_synthetic.csv
    synthetic: true
    generator: beerepro generate scale --seed 20170907
    description: "the aquarium front face's four corners in 5 frames, 0.125 mm/px, 1.5 px label noise"
seed: 20170907
claims:
  - id: s6-scale-roundtrip
    claim: "Self-consistency check: the scale recovered from the synthetic aquarium labels equals the generator's 0.125 mm per pixel."
    where: Text S6, eq. 51; generator beerepro.synthetic.pose
    paper_value: 0.125
    unit: mm
    computed: scale
    tolerance: {rel: 0.002}
    target: true
    shipped_only: true
    note: "Not a reproduction of the paper, which states no scale."
    note_shipped: "The shipped labels are synthetic: the value compared is the synthetic camera's own setting, so agreement is a round trip."
