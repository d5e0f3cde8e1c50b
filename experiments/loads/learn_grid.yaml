# One point of the load grid (grid.yaml sets the load, the speed and the method): the
# robot trots for 2 s under MPC-WBIC alone, then the motor map learns from a fresh map in
# never-ending mode for 100 s (the paper's 1000 epochs, then its plasticity floor).
# The last 20 s are measured. The controller keeps its nominal model throughout.
name: learn_grid
seed: 1
duration_s: 102.0
controller: locomotion
locomotion:
  command:
    start_s: 0.5
    ramp_s: 1.0
motor_map:
  mode: never_ending
  enabled: false
  toggle_times_s: [2.0]
  save_file: map.bin
log:
  period_s: 0.01
  metrics_start_s: 82.0
