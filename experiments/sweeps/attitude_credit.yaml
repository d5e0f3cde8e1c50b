# How the attitude map credits its actions, in place on six loads, 100 s of never-ending
# learning from a fresh map, 3 seeds: the paper's DeltaR, the exploration scaled to the
# error (R_x = 1), the phase credit (DeltaR less its gait-phase bin's running mean, 26 bins
# of the 0.26 s trot), and both.
name: attitude_credit
scenario: ../loads/learn_grid.yaml
seeds: 3
set: [motor_map.axes=roll_pitch]
grid:
  case:
    none: []
    front_x2: [load.front_leg_mass_scale=2]
    front_x3: [load.front_leg_mass_scale=3]
    fr_leg_x3: ["load.leg_mass_scale=[3,1,1,1]"]
    payload_3kg_rear_left: [load.payload_kg=3, "load.payload_pos_m=[-0.05,0.04,0.06]"]
    payload_4.5kg_front_right: [load.payload_kg=4.5, "load.payload_pos_m=[0.05,-0.05,0.06]"]
  credit:
    paper: []
    scaled: [motor_map.map.explore_ref_reward=1]
    phase: [motor_map.map.phase_bins=26]
    phase_scaled: [motor_map.map.phase_bins=26, motor_map.map.explore_ref_reward=1]
table: [steady.mean_pitch_deg, steady.mean_roll_deg]
table_absolute: true
plots:
  - {metric: steady.mean_pitch_deg, x: case, hue: credit, absolute: true, file: pitch.png,
     ylabel: "|mean pitch|, deg", title: "pitch over the last 20 s, mean and sd over seeds"}
  - {metric: steady.mean_roll_deg, x: case, hue: credit, absolute: true, file: roll.png,
     ylabel: "|mean roll|, deg", title: "roll over the last 20 s, mean and sd over seeds"}
