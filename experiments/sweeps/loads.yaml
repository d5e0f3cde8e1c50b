# The lean under loads of every kind, in place, with and without a map: MPC-WBIC alone
# against the pitch map and the attitude map, each learning (never-ending) for 100 s from
# a fresh map. Plots the pitch cut per load, and the |mean| pitch and roll, over the seeds.
name: loads
scenario: ../loads/learn_grid.yaml
seeds: 3
grid:
  case:
    front_x2: [load.front_leg_mass_scale=2]
    fr_leg_x3: ["load.leg_mass_scale=[3,1,1,1]"]
    payload_2kg_front: [load.payload_kg=2, "load.payload_pos_m=[0.10,0,0.06]"]
    payload_3kg_rear_left: [load.payload_kg=3, "load.payload_pos_m=[-0.05,0.04,0.06]"]
points:
  - {name: mpc, seeds: [1], set: [motor_map.mode=off]}
  - {name: pitch_map, set: [motor_map.axes=pitch]}
  - {name: attitude_map, set: [motor_map.axes=roll_pitch]}
table: [steady.mean_pitch_deg, steady.mean_roll_deg, steady.rms_pitch_deg]
plots:
  - {metric: steady.mean_pitch_deg, x: case, hue: point, cut_from: mpc, file: pitch_cut.png,
     ylabel: "pitch cut from MPC-WBIC alone, %", title: "|mean pitch| cut per load, mean and sd over seeds"}
  - {metric: steady.mean_pitch_deg, x: case, hue: point, absolute: true, file: pitch.png,
     ylabel: "|mean pitch|, deg", title: "pitch over the last 20 s, mean and sd over seeds"}
  - {metric: steady.mean_roll_deg, x: case, hue: point, absolute: true, file: roll.png,
     ylabel: "|mean roll|, deg", title: "roll over the last 20 s, mean and sd over seeds"}
