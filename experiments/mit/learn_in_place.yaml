# The motor map learns beside MIT's controller (through MMC_Controller's hook) at 100 Hz,
# the robot trotting in place with its front legs' mass doubled: MIT's stack alone until
# 10 s, then 100 s of learning, as in the paper's Fig. 7-8.
name: mit_learn_in_place
seed: 1
duration_s: 110.0
controller: locomotion
locomotion:
  backend: mit
estimator:
  type: kalman
load:
  front_leg_mass_scale: 2.0
mit:
  stand_at_s: 3.5
  walk_at_s: 6.5
safety:
  arm_after_s: 6.5  # MIT's start-up lays the robot down first
motor_map:
  mode: learn
  deploy_period_s: 0.002
  enabled: false
  toggle_times_s: [10.0]
  save_file: map.bin
log:
  period_s: 0.01
  metrics_start_s: 90.0
