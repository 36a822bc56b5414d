# Table S1: do the components add up to the robot?
id: table-s1
title: Mass budget of the robot's components
source: {section: Table S1, table: Table S2}
analysis: table-s1
fit: true
params:
  hover_robot_mass: {value: 175 mg, source: Movie S1 legend}
  model_robot_mass: {value: 170 mg, source: Table S2}
inputs:
  data:
    path: data/table_s1_components.csv
    description: Table S1 transcribed (quantity per robot and unit mass; adhesive 8–15 mg)
seed: 0
claims:
  - id: ts1-sum-175mg
    claim: The components of Table S1 make up the 175 mg hovering robot.
    where: Table S1; Movie S1 legend
    paper_value: 175
    unit: mg
    computed: total_mass_mid
    tolerance: {abs: 3.5}
    note: "The components sum to {total_mass_low|mg:.1f}–{total_mass_high|mg:.1f} mg. The tolerance is half the 8–15 mg adhesive range that Table S1 states."
  - id: ts1-sum-170mg
    claim: The components of Table S1 make up the 170 mg mass of Table S2.
    where: Table S1; Table S2
    paper_value: 170
    unit: mg
    computed: total_mass_mid
    tolerance: {abs: 3.5}
