name: walk_1mps
seed: 1
duration_s: 12.0
controller: locomotion
initial:
  p_WB_m: [0.0, 0.0, 0.29]
  leg_q_rad: [0.0, -0.8, 1.6]
locomotion:
  gait: trot
  command:
    vx_mps: 1.0
    start_s: 0.5
    ramp_s: 1.0
log:
  period_s: 0.01
  metrics_start_s: 4.0
