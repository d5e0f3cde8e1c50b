# A load step beside MIT's controller (locomotion.backend: mit): its trot from 6.5 s, the
# front legs' mass x2.2 at 14 s and x1 again at 26 s; 40 s in all. Neither stack is told.
# The map, where one runs, keeps learning (never-ending) from the map it is given, on from
# 10 s.
name: mit_load_step_in_place
seed: 1
duration_s: 40.0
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
load_events:
  - t_s: 14.0
    load:
      front_leg_mass_scale: 2.2
  - t_s: 26.0
    load: {}
motor_map:
  mode: never_ending
  enabled: false
  toggle_times_s: [10.0]
log:
  period_s: 0.01
  metrics_start_s: 10.0
