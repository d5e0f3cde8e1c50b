# A load step while walking: trotting at 0.8 m/s, a 3 kg payload is attached at
# (0.10, 0.03, 0.06) m in the body frame at 10 s and removed at 25 s; 35 s in all. The
# controller is not told (it keeps its nominal model).
name: payload_step_walk
seed: 1
duration_s: 35.0
controller: locomotion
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
