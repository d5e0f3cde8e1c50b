# Four short points: the unloaded and the front-heavy robot trotting in place, under
# MPC-WBIC alone and with the attitude PI. Seconds on one machine; the CI runs it on both
# engines and compares their tables.
name: quick
scenario: ../trot_in_place.yaml
set: [duration_s=3, plant.physics_dt_s=0.002, log.metrics_start_s=1.5]
grid:
  load.front_leg_mass_scale: [1, 2]
  attitude_pi.enabled: [false, true]
seeds: 1
table: [steady.mean_pitch_deg, steady.mean_roll_deg, steady.mean_height_m]
plots:
  - {metric: steady.mean_pitch_deg, x: load.front_leg_mass_scale, hue: attitude_pi.enabled,
     file: pitch.png, ylabel: "mean pitch, deg"}
