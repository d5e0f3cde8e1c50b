# Fig. 11: alternating +-14 deg slopes at 0.5 m/s with the front legs' mass doubled, the
# in-place map learning on (never-ending learning) for 40 s.
name: slopes_map
seed: 1
duration_s: 40.0
controller: locomotion
load:
  front_leg_mass_scale: 2.0
terrain:
  type: slopes
  slope_deg: 14.0
  slope_length_m: 1.5
  slope_count: 14
  run_in_m: 1.0
locomotion:
  command:
    vx_mps: 0.5
    start_s: 0.5
    ramp_s: 1.0
motor_map:
  mode: never_ending
  load_file: ../../out/learn_in_place/map.bin
log:
  period_s: 0.01
  metrics_start_s: 2.0
