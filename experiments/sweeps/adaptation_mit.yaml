# The adaptation study beside MIT's controller (locomotion.backend: mit, through
# MMC_Controller's hook): the load step in place, front legs x1 -> x2.2 at 14 s -> x1 at
# 26 s. Each map keeps learning from the map it learned beside MIT's controller on the
# unloaded robot (100 s in place, never-ending with the paper's rule, from 10 s) or from an
# empty map: the
# paper's rule, and the recommended never-ending setting (the profile never_ending, whose
# MPC weights MIT's controller does not read). MIT's stack alone runs once.
# Needs the cheetah-mmc of a build with MMC_CHEETAH_SOFTWARE=ON:
#   CHEETAH_MMC_CLI=build-mit/bin/cheetah-mmc python3 scripts/sweep.py run experiments/sweeps/adaptation_mit.yaml
# scripts/results.py writes its table (docs/RESULTS.md, "Adaptation"; docs/MIT_BACKEND.md).
name: adaptation_mit
scenario: ../mit/load_step_in_place.yaml
seeds: 10
layout: "seed_{seed}/{point}"
defs:
  learning: &learning [load.front_leg_mass_scale=1, motor_map.mode=never_ending]
  rec: &rec [profile=never_ending]
points:
  - {name: learn, scenario: ../mit/learn_in_place.yaml, set: [*learning]}
  - {name: learn_rec, scenario: ../mit/learn_in_place.yaml, set: [*learning, *rec]}
  - {name: mpc, seeds: [1], set: [motor_map.mode=off]}
  - {name: map_prev, set: ["motor_map.load_file={point:learn}/map.bin"]}
  - {name: map_empty, set: []}
  - {name: rec_prev, set: [*rec, "motor_map.load_file={point:learn_rec}/map.bin"]}
  - {name: rec_empty, set: [*rec]}
table: [load_events.0.settle_s, load_events.0.peak_abs_pitch_deg, load_events.0.peak_abs_roll_deg,
        load_events.0.rms_attitude_10s_deg, load_events.1.settle_s, load_events.1.peak_abs_pitch_deg,
        load_events.1.peak_abs_roll_deg, load_events.1.rms_attitude_10s_deg, steady.rms_attitude_deg]

# The table of docs/RESULTS.md ("Adaptation") and docs/MIT_BACKEND.md (scripts/sweeplib/tables.py).
tables:
  - name: adaptation_mit
    title: "Beside MIT's controller: in place, front legs x2.2 at 14 s, x1 at 26 s"
    level: 3
    caption: "`experiments/sweeps/adaptation_mit.yaml`, `locomotion.backend: mit` (MIT's stack, its Kalman
      estimator, the map through MMC_Controller's hook); the map on from 10 s, learned beside MIT's
      controller for 100 s on the unloaded robot. The same columns as above."
    rows:
      - {label: "MIT's stack alone", point: mpc}
      - {label: "pitch map, the paper's rule, from the previous load's map", point: map_prev}
      - {label: "pitch map, the paper's rule, from an empty map", point: map_empty}
      - {label: "pitch map, recommended never-ending setting, from the previous load's map", point: rec_prev}
      - {label: "pitch map, recommended never-ending setting, from an empty map", point: rec_empty}
    columns:
      - {head: method, value: label}
      - {head: "attach: settle", value: settle, event: 0, key: 0.settle}
      - {head: "attach: peak", value: worst, key: 0.peak,
         metric: [load_events.0.peak_abs_pitch_deg, load_events.0.peak_abs_roll_deg]}
      - {head: "attach: RMS 10 s", value: stats, metric: load_events.0.rms_attitude_10s_deg, key: 0.rms}
      - {head: "removal: settle", value: settle, event: 1, key: 1.settle}
      - {head: "removal: peak", value: worst, key: 1.peak,
         metric: [load_events.1.peak_abs_pitch_deg, load_events.1.peak_abs_roll_deg]}
      - {head: "removal: RMS 10 s", value: stats, metric: load_events.1.rms_attitude_10s_deg, key: 1.rms}
      - {head: "roll sd, 10-40 s", value: stats, metric: steady.std_roll_deg, key: std_roll}
      - {head: falls, value: falls}
