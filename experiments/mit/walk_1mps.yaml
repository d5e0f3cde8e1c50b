# Walking at 1 m/s beside MIT's controller with the front legs' mass doubled, the map
# trained only in place and deployed at MIT's 500 Hz tick: on from 10 s, off at 16 s, on
# again at 22 s, as in the paper's Fig. 10.
name: mit_walk_1mps_map
seed: 1
duration_s: 28.0
controller: locomotion
locomotion:
  backend: mit
  command:
    vx_mps: 1.0
    start_s: 7.0
    ramp_s: 2.0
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
  toggle_times_s: [10.0, 16.0, 22.0]
  load_file: ../../out/mit_learn_in_place/map.bin
log:
  period_s: 0.01
  metrics_start_s: 10.0
  window_settle_s: 1.5
