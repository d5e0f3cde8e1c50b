# A load step in place: the robot trots unloaded, its front legs' mass becomes x2.2 at
# 8 s and x1 again at 20 s; 34 s in all. The controller is not told (it keeps its nominal
# model). The map, where one runs, keeps learning (never-ending) from the map it is given.
name: load_step_in_place
seed: 1
duration_s: 34.0
controller: locomotion
load_events:
  - t_s: 8.0
    load:
      front_leg_mass_scale: 2.2
  - t_s: 20.0
    load: {}
motor_map:
  mode: never_ending
log:
  period_s: 0.01
  metrics_start_s: 4.0
