# MIT's Cheetah-Software controller on our plant (locomotion.backend: mit), nominal robot:
# passive while MIT's start-up folds the legs, recovery stand from 3.5 s, its trot from
# 6.5 s, measured from 10 s. MIT's own state estimator runs (estimator.type: kalman).
name: mit_trot_in_place
seed: 1
duration_s: 30.0
controller: locomotion
locomotion:
  backend: mit
estimator:
  type: kalman
mit:
  stand_at_s: 3.5
  walk_at_s: 6.5
safety:
  arm_after_s: 6.5  # MIT's start-up lays the robot down first
log:
  period_s: 0.01
  metrics_start_s: 10.0
