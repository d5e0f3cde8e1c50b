# The attitude PI's gains: every point of the grid on the paper's scenarios (front legs x2:
# in place, 1 m/s, +-14 deg slopes) and on the payload step, MPC-WBIC with the PI and no
# map; deterministic, so one seed. scripts/results.py picks the point whose slower settle
# after the step's two events is the shortest, among those that never fall and leave a
# steady |mean pitch| and |mean roll| within 0.1 deg on the paper's scenarios.
name: gains_attitude_pi
seeds: [1]
set: [motor_map.mode=off, attitude_pi.enabled=true]
grid:
  attitude_pi.kp: [0.0, 0.5]
  attitude_pi.ki_per_s: [0.25, 0.5, 1.0, 2.0, 4.0]
points:
  - {name: in_place, scenario: ../../paper/test_in_place.yaml, set: [log.metrics_start_s=5]}
  - {name: walk_1mps, scenario: ../../paper/walk_1mps.yaml, set: [log.metrics_start_s=4]}
  - {name: slopes, scenario: ../../paper/slopes.yaml}
  - {name: step, scenario: ../../loads/payload_step_walk.yaml}
