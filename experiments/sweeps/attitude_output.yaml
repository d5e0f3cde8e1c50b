# What the attitude map outputs: 12 forces per map (the paper's leg_forces, mirrored into
# each map's half); one torque per axis that goes to the feet as vertical forces
# (body_torque), at three exploration amplitudes; or the pitch map's forces and the roll
# map's torque (roll_torque), at two. Every variant learns at 25 Hz with the
# exploration scaled to the error and the phase credit (the load grid's
# attitude_map_25hz). In place on six loads, 100 s of never-ending learning from a fresh
# map, 3 seeds.
name: attitude_output
scenario: ../loads/learn_grid.yaml
seeds: 3
set: [motor_map.axes=roll_pitch, motor_map.map.explore_ref_reward=1, motor_map.map.phase_bins=13,
      motor_map.learn_period_s=0.04, motor_map.map.iterations_per_epoch=5, motor_map.map.epochs=500]
grid:
  case:
    none: []
    front_x2: [load.front_leg_mass_scale=2]
    front_x3: [load.front_leg_mass_scale=3]
    fr_leg_x3: ["load.leg_mass_scale=[3,1,1,1]"]
    payload_3kg_rear_left: [load.payload_kg=3, "load.payload_pos_m=[-0.05,0.04,0.06]"]
    payload_4.5kg_front_right: [load.payload_kg=4.5, "load.payload_pos_m=[0.05,-0.05,0.06]"]
  output:
    leg_forces: []
    torque_2Nm: [motor_map.output=body_torque, motor_map.torque_alpha_nm=2]
    torque_5Nm: [motor_map.output=body_torque, motor_map.torque_alpha_nm=5]
    torque_10Nm: [motor_map.output=body_torque, motor_map.torque_alpha_nm=10]
    roll_torque_1Nm: [motor_map.output=roll_torque, motor_map.torque_alpha_nm=1]
    roll_torque_2Nm: [motor_map.output=roll_torque, motor_map.torque_alpha_nm=2]
table: [steady.mean_pitch_deg, steady.mean_roll_deg]
table_absolute: true
plots:
  - {metric: steady.mean_roll_deg, x: case, hue: output, absolute: true, file: roll.png,
     ylabel: "|mean roll|, deg", title: "roll over the last 20 s, mean and sd over seeds"}
