# The L1-adaptive controller's parameters on the same four scenarios as the PI's sweep.
# scripts/results.py picks, among the points that never fall and whose worst steady |mean
# pitch| or |mean roll| in place and at 1 m/s is within 0.05 deg of the best such worst,
# the one with the smallest peak |pitch| + |roll| summed over the step's events.
name: gains_l1_adaptive
seeds: [1]
set: [motor_map.mode=off, l1_adaptive.enabled=true]
grid:
  l1_adaptive.predictor_pole_per_s: [5.0, 20.0]
  l1_adaptive.cutoff_angular_hz: [0.3, 1.0, 3.0]
  l1_adaptive.adapt_linear: [true, false]
points:
  - {name: in_place, scenario: ../../paper/test_in_place.yaml, set: [log.metrics_start_s=5]}
  - {name: walk_1mps, scenario: ../../paper/walk_1mps.yaml, set: [log.metrics_start_s=4]}
  - {name: slopes, scenario: ../../paper/slopes.yaml}
  - {name: step, scenario: ../../loads/payload_step_walk.yaml}
