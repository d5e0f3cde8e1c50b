# How long the attitude map holds each action before it is credited: its learning period,
# 10 ms (the paper's 100 Hz) to 80 ms, with the exploration scaled to the error and the
# phase credit (one bin per place an update falls in the 0.26 s trot), and 40 ms without
# the phase credit. In place on six loads, 100 s of never-ending learning from a fresh
# map with its schedule over the same 100 s, 3 seeds.
name: attitude_hold
scenario: ../loads/learn_grid.yaml
seeds: 3
set: [motor_map.axes=roll_pitch, motor_map.map.explore_ref_reward=1]
grid:
  case:
    none: []
    front_x2: [load.front_leg_mass_scale=2]
    front_x3: [load.front_leg_mass_scale=3]
    fr_leg_x3: ["load.leg_mass_scale=[3,1,1,1]"]
    payload_3kg_rear_left: [load.payload_kg=3, "load.payload_pos_m=[-0.05,0.04,0.06]"]
    payload_4.5kg_front_right: [load.payload_kg=4.5, "load.payload_pos_m=[0.05,-0.05,0.06]"]
  hold:
    10ms: [motor_map.map.phase_bins=26]
    20ms: [motor_map.learn_period_s=0.02, motor_map.map.iterations_per_epoch=5,
           motor_map.map.phase_bins=13]
    40ms: [motor_map.learn_period_s=0.04, motor_map.map.iterations_per_epoch=5,
           motor_map.map.epochs=500, motor_map.map.phase_bins=13]
    80ms: [motor_map.learn_period_s=0.08, motor_map.map.iterations_per_epoch=5,
           motor_map.map.epochs=250, motor_map.map.phase_bins=13]
    40ms_no_phase_credit: [motor_map.learn_period_s=0.04, motor_map.map.iterations_per_epoch=5,
                           motor_map.map.epochs=500]
table: [steady.mean_pitch_deg, steady.mean_roll_deg]
table_absolute: true
plots:
  - {metric: steady.mean_pitch_deg, x: case, hue: hold, absolute: true, file: pitch.png,
     ylabel: "|mean pitch|, deg", title: "pitch over the last 20 s, mean and sd over seeds"}
  - {metric: steady.mean_roll_deg, x: case, hue: hold, absolute: true, file: roll.png,
     ylabel: "|mean roll|, deg", title: "roll over the last 20 s, mean and sd over seeds"}
