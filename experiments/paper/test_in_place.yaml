# Fig. 9: the learned map, deployed as a static lookup at 10 kHz (physics at 0.1 ms),
# on the robot trotting in place with its front legs' mass doubled. MPC-WBIC alone for
# 5 s, then the map switched on and off.
name: test_in_place
seed: 1
duration_s: 30.0
controller: locomotion
plant:
  physics_dt_s: 0.0001
load:
  front_leg_mass_scale: 2.0
motor_map:
  mode: deploy
  deploy_period_s: 0.0001
  enabled: false
  toggle_times_s: [5.0, 12.0, 17.0, 24.0]
  load_file: ../../out/learn_in_place/map.bin
log:
  period_s: 0.01
  metrics_start_s: 0.0
  window_settle_s: 2.0
