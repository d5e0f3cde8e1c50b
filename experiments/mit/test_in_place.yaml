# The map learned beside MIT's controller, deployed as a static lookup at MIT's 500 Hz
# tick, in place with the front legs' mass doubled: MIT's stack alone until 15 s, then
# the map switched on, off and on again, as in the paper's Fig. 9.
name: mit_test_in_place
seed: 1
duration_s: 35.0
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
  mode: deploy
  deploy_period_s: 0.002
  enabled: false
  toggle_times_s: [15.0, 22.0, 27.0]
  load_file: ../../out/mit_learn_in_place/map.bin
log:
  period_s: 0.01
  metrics_start_s: 10.0
  window_settle_s: 2.0
