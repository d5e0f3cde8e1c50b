name: payload_step_walk
seed: 1
duration_s: 35.0
controller: locomotion
initial:
  p_WB_m: [0.0, 0.0, 0.29]
  leg_q_rad: [0.0, -0.8, 1.6]
locomotion:
  command:
    vx_mps: 0.8
    start_s: 0.5
    ramp_s: 1.0
load_events:
  - t_s: 10.0
    load:
      payload_kg: 3.0
      payload_pos_m: [0.10, 0.03, 0.06]
  - t_s: 25.0
    load: {}
log:
  period_s: 0.01
  metrics_start_s: 4.0
