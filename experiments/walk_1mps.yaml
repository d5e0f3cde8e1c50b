# Walk forward at 1 m/s: the command ramps up over 1 s; 12 s in all. Nominal robot.
name: walk_1mps
seed: 1
duration_s: 12.0
controller: locomotion
locomotion:
  gait: trot
  command:
    vx_mps: 1.0
    start_s: 0.5
    ramp_s: 1.0
log:
  period_s: 0.01
  metrics_start_s: 4.0
