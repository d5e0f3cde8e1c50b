# Trot in place under the MPC-WBIC stack, nominal robot.
name: trot_in_place
seed: 1
duration_s: 30.0
controller: locomotion
locomotion:
  gait: trot
log:
  period_s: 0.01
  metrics_start_s: 5.0
