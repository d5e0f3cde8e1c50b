# Fig. 7-8: the motor map learns at 100 Hz while the robot trots in place with its
# front legs' mass doubled: MPC-WBIC alone for 2 s, then 1000 full epochs of 10
# iterations = 100 s of learning.
name: learn_in_place
seed: 1
duration_s: 102.0
controller: locomotion
load:
  front_leg_mass_scale: 2.0
motor_map:
  mode: learn
  enabled: false
  toggle_times_s: [2.0]
  save_file: map.bin
log:
  period_s: 0.01
  metrics_start_s: 82.0
