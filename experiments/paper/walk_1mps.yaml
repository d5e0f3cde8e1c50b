# Fig. 10: walking at 1 m/s for 12 s with the front legs' mass doubled, using the map
# trained only in place, deployed at 10 kHz: on at 0 s, off at 4 s, on again at 8 s.
name: walk_1mps_map
seed: 1
duration_s: 12.0
controller: locomotion
plant:
  physics_dt_s: 0.0001
load:
  front_leg_mass_scale: 2.0
locomotion:
  command:
    vx_mps: 1.0
    start_s: 0.0
    ramp_s: 1.0
motor_map:
  mode: deploy
  deploy_period_s: 0.0001
  enabled: true
  toggle_times_s: [4.0, 8.0]
  load_file: ../../out/learn_in_place/map.bin
log:
  period_s: 0.01
  metrics_start_s: 2.0
  window_settle_s: 1.5
