name: learn_in_place
seed: 1
duration_s: 102.0
controller: locomotion
load:
  front_leg_mass_scale: 2.0
initial:
  p_WB_m: [0.0, 0.0, 0.29]
  leg_q_rad: [0.0, -0.8, 1.6]
motor_map:
  mode: learn
  enabled: false
  toggle_times_s: [2.0]
  save_file: map.bin
log:
  period_s: 0.01
  metrics_start_s: 82.0
