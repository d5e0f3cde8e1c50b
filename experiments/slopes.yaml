# Alternating +-14 deg slopes, walked at 0.7 m/s. Nominal robot.
name: slopes
seed: 1
duration_s: 20.0
controller: locomotion
terrain:
  type: slopes
  slope_deg: 14.0
  slope_length_m: 1.5
  slope_count: 8
  run_in_m: 1.0
locomotion:
  gait: trot
  command:
    vx_mps: 0.7
    start_s: 0.5
    ramp_s: 1.0
log:
  period_s: 0.01
  metrics_start_s: 2.0
