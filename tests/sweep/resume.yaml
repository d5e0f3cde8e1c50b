# Four points of about a second each, for the test that stops a sweep midway.
name: resume
scenario: ../../experiments/trot_in_place.yaml
set: [duration_s=8, plant.physics_dt_s=0.001, log.metrics_start_s=2]
grid:
  load.front_leg_mass_scale: [1, 2]
  attitude_pi.enabled: [false, true]
