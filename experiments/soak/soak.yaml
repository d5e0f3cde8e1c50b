# The soak run: 30 minutes of simulated trotting in a wide circle (0.5 m/s, turning at
# 0.1 rad/s) with never-ending learning of the pitch map from a fresh one, and the load
# changing every 5 minutes. scripts/soak.sh runs it and reports the process's resident
# memory and the map's output range.
name: soak
seed: 1
duration_s: 1800.0
controller: locomotion
locomotion:
  command:
    vx_mps: 0.5
    yaw_rate: 0.1
    start_s: 0.5
    ramp_s: 2.0
motor_map:
  mode: never_ending
  enabled: false
  toggle_times_s: [2.0]
  save_file: map.bin
load_events:
  - t_s: 300.0
    load: {front_leg_mass_scale: 2.0}
  - t_s: 600.0
    load: {payload_kg: 2.0, payload_pos_m: [0.10, 0.0, 0.06]}
  - t_s: 900.0
    load: {}
  - t_s: 1200.0
    load: {rear_leg_mass_scale: 1.5}
  - t_s: 1500.0
    load: {front_leg_mass_scale: 1.5, payload_kg: 1.0, payload_pos_m: [-0.05, 0.0, 0.05]}
log:
  period_s: 0.05
  metrics_start_s: 2.0
