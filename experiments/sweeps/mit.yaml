# MIT's Cheetah-Software controller (locomotion.backend: mit, through MMC_Controller) and
# ours side by side on the same plant: physics at 0.5 ms, each stack with its own state
# estimator (estimator.type: kalman), ours in the tuned profile, both maps this project's
# defaults (the stance projection and the stride filter). The unloaded trot at four
# speeds; the front legs' mass doubled, in place and at 1 m/s, without a map, with the
# pitch map and with the attitude map (roll and pitch), each learned in place for 100 s.
# Our map acts every physics step, MIT's every 2 ms controller tick (the hook runs there).
# A map beside MIT's controller is on from its trot's first step (6.5 s), and in the
# *_late points from 2.5 s later.
# Needs the cheetah-mmc of a build with MMC_CHEETAH_SOFTWARE=ON:
#   CHEETAH_MMC_CLI=build-mit/bin/cheetah-mmc python3 scripts/sweep.py run experiments/sweeps/mit.yaml
# scripts/results.py writes the tables of docs/MIT_BACKEND.md.
name: mit
seeds: 10
layout: "seed_{seed}/{point}"
defs:
  ours: &ours [profile=tuned, estimator.type=kalman, plant.physics_dt_s=0.0005, motor_map.deploy_period_s=0.0005]
  on: &on [motor_map.enabled=true, "motor_map.toggle_times_s=[]"]
  off: &off [motor_map.mode=off]
  att: &att [motor_map.axes=roll_pitch]
  nominal: &nominal [load.front_leg_mass_scale=1]
  ours_walk: &ours_walk [*ours, log.metrics_start_s=4]
  mit_walk: &mit_walk [log.metrics_start_s=12]
  # switched on 2.5 s into MIT's trot (it starts at 6.5 s), as an operator would
  late: &late [motor_map.enabled=false, "motor_map.toggle_times_s=[9.0]"]
points:
  # learning in place, front legs x2
  - {name: ours_learn, scenario: ../paper/learn_in_place.yaml, set: [*ours]}
  - {name: ours_learn_att, scenario: ../paper/learn_in_place.yaml, set: [*ours, *att]}
  - {name: mit_learn, scenario: ../mit/learn_in_place.yaml}
  - {name: mit_learn_att, scenario: ../mit/learn_in_place.yaml, set: [*att]}
  # in place, front legs x2
  - {name: ours_inplace_mpc, scenario: ../paper/test_in_place.yaml, seeds: [1], set: [*ours, log.metrics_start_s=5, *off]}
  - {name: ours_inplace_map, scenario: ../paper/test_in_place.yaml,
     set: [*ours, log.metrics_start_s=5, *on, "motor_map.load_file={point:ours_learn}/map.bin"]}
  - {name: ours_inplace_att, scenario: ../paper/test_in_place.yaml,
     set: [*ours, log.metrics_start_s=5, *on, *att, "motor_map.load_file={point:ours_learn_att}/map.bin"]}
  - {name: mit_inplace_mpc, scenario: ../mit/test_in_place.yaml, seeds: [1], set: [*off]}
  - {name: mit_inplace_map, scenario: ../mit/test_in_place.yaml,
     set: [*on, "motor_map.load_file={point:mit_learn}/map.bin"]}
  - {name: mit_inplace_att, scenario: ../mit/test_in_place.yaml,
     set: [*on, *att, "motor_map.load_file={point:mit_learn_att}/map.bin"]}
  # 1 m/s, front legs x2, the maps learned in place
  - {name: ours_walk_mpc, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off]}
  - {name: ours_walk_map, scenario: ../paper/walk_1mps.yaml,
     set: [*ours_walk, *on, "motor_map.load_file={point:ours_learn}/map.bin"]}
  - {name: ours_walk_att, scenario: ../paper/walk_1mps.yaml,
     set: [*ours_walk, *on, *att, "motor_map.load_file={point:ours_learn_att}/map.bin"]}
  - {name: mit_walk_mpc, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off]}
  - {name: mit_walk_map, scenario: ../mit/walk_1mps.yaml,
     set: [*mit_walk, *on, "motor_map.load_file={point:mit_learn}/map.bin"]}
  - {name: mit_walk_att, scenario: ../mit/walk_1mps.yaml,
     set: [*mit_walk, *on, *att, "motor_map.load_file={point:mit_learn_att}/map.bin"]}
  # the same maps beside MIT's controller, switched on 2.5 s into its trot rather than with it
  - {name: mit_inplace_map_late, scenario: ../mit/test_in_place.yaml,
     set: [*late, "motor_map.load_file={point:mit_learn}/map.bin"]}
  - {name: mit_inplace_att_late, scenario: ../mit/test_in_place.yaml,
     set: [*late, *att, "motor_map.load_file={point:mit_learn_att}/map.bin"]}
  - {name: mit_walk_map_late, scenario: ../mit/walk_1mps.yaml,
     set: [*mit_walk, *late, "motor_map.load_file={point:mit_learn}/map.bin"]}
  - {name: mit_walk_att_late, scenario: ../mit/walk_1mps.yaml,
     set: [*mit_walk, *late, *att, "motor_map.load_file={point:mit_learn_att}/map.bin"]}
  # the unloaded trot at 0, 0.5, 1 and 1.5 m/s
  - {name: ours_speed_0, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off, *nominal, locomotion.command.vx_mps=0]}
  - {name: ours_speed_0.5, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off, *nominal, locomotion.command.vx_mps=0.5]}
  - {name: ours_speed_1, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off, *nominal, locomotion.command.vx_mps=1]}
  - {name: ours_speed_1.5, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off, *nominal, locomotion.command.vx_mps=1.5]}
  - {name: mit_speed_0, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off, *nominal, locomotion.command.vx_mps=0]}
  - {name: mit_speed_0.5, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off, *nominal, locomotion.command.vx_mps=0.5]}
  - {name: mit_speed_1, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off, *nominal, locomotion.command.vx_mps=1]}
  - {name: mit_speed_1.5, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off, *nominal, locomotion.command.vx_mps=1.5]}

# The tables of docs/MIT_BACKEND.md (scripts/sweeplib/tables.py); mit.points lends its
# figures to the prose.
tables:
  - name: mit.side
    caption: "Front legs' mass x2, 10 seeds for a map (mean ± sd over seeds), one run without; in place the
      last 25 s, at 1 m/s the last 8 s (ours) and 16 s (MIT's):"
    rows:
      - {label: "in place: abs(mean pitch)", paper: "4.5 -> -0.1", at: inplace, point: "ours_{at}_mpc", value: abs, metric: steady.mean_pitch_deg}
      - {label: "in place: RMS attitude error", paper: "-", at: inplace, point: "ours_{at}_mpc", value: stats, metric: steady.rms_attitude_deg}
      - {label: "in place: roll ripple", paper: "-", at: inplace, point: "ours_{at}_mpc", value: stats, metric: steady.ripple_roll_deg}
      - {label: "in place: peak abs(roll)", paper: "-", at: inplace, point: "ours_{at}_mpc", value: stats, metric: steady.peak_abs_roll_deg}
      - {label: "in place: mean vx [m/s]", paper: "-", at: inplace, point: "ours_{at}_mpc", value: stats, metric: steady.mean_vx_mps}
      - {label: "in place: falls", paper: "-", at: inplace, point: "ours_{at}_mpc", value: fell}
      - {label: "1 m/s: abs(mean pitch)", paper: "5 -> 0.7 ± 0.5", at: walk, point: "ours_{at}_mpc", value: abs, metric: steady.mean_pitch_deg}
      - {label: "1 m/s: RMS attitude error", paper: "-", at: walk, point: "ours_{at}_mpc", value: stats, metric: steady.rms_attitude_deg}
      - {label: "1 m/s: roll ripple", paper: "-", at: walk, point: "ours_{at}_mpc", value: stats, metric: steady.ripple_roll_deg}
      - {label: "1 m/s: peak abs(roll)", paper: "-", at: walk, point: "ours_{at}_mpc", value: stats, metric: steady.peak_abs_roll_deg}
      - {label: "1 m/s: mean vx [m/s]", paper: "-", at: walk, point: "ours_{at}_mpc", value: stats, metric: steady.mean_vx_mps}
      - {label: "1 m/s: falls", paper: "-", at: walk, point: "ours_{at}_mpc", value: fell}
    columns:
      - {head: front legs x2 (deg), value: label}
      - {head: "paper (MIT's stack)", value: text, of: paper}
      - {head: "ours alone", point: "ours_{at}_mpc"}
      - {head: "ours + pitch map", point: "ours_{at}_map"}
      - {head: "ours + attitude map", point: "ours_{at}_att"}
      - {head: "MIT's alone", point: "mit_{at}_mpc"}
      - {head: "MIT's + pitch map", point: "mit_{at}_map"}
      - {head: "MIT's + attitude map", point: "mit_{at}_att"}
  - name: mit.points
    rows:
      - {label: ours_inplace_mpc, point: ours_inplace_mpc, key: ours.inplace.mpc}
      - {label: ours_inplace_map, point: ours_inplace_map, key: ours.inplace.map, base: ours_inplace_mpc}
      - {label: ours_inplace_att, point: ours_inplace_att, key: ours.inplace.att, base: ours_inplace_mpc}
      - {label: ours_walk_mpc, point: ours_walk_mpc, key: ours.walk.mpc}
      - {label: ours_walk_map, point: ours_walk_map, key: ours.walk.map, base: ours_walk_mpc}
      - {label: ours_walk_att, point: ours_walk_att, key: ours.walk.att, base: ours_walk_mpc}
      - {label: mit_inplace_mpc, point: mit_inplace_mpc, key: mit.inplace.mpc}
      - {label: mit_inplace_map, point: mit_inplace_map, key: mit.inplace.map, base: mit_inplace_mpc}
      - {label: mit_inplace_att, point: mit_inplace_att, key: mit.inplace.att, base: mit_inplace_mpc}
      - {label: mit_walk_mpc, point: mit_walk_mpc, key: mit.walk.mpc}
      - {label: mit_walk_map, point: mit_walk_map, key: mit.walk.map, base: mit_walk_mpc}
      - {label: mit_walk_att, point: mit_walk_att, key: mit.walk.att, base: mit_walk_mpc}
    columns:
      - {head: point, value: label}
      - {head: abs(mean pitch), value: abs, metric: steady.mean_pitch_deg, key: pitch}
      - {head: cut, value: cut, metric: steady.mean_pitch_deg, base: base, key: cut}
      - {head: cut of RMS, value: cut, metric: steady.rms_attitude_deg, base: base, key: rms_cut}
      - {head: falls, value: fell, key: falls}
  - name: mit.late
    caption: "The maps beside MIT's controller switched on at 9 s, 2.5 s into its trot, rather than with its
      first step (the table above); measured from 10 s (in place) and 12 s (1 m/s):"
    rows:
      - {label: "in place, pitch map", point: mit_inplace_map_late, key: inplace.map}
      - {label: "in place, attitude map", point: mit_inplace_att_late, key: inplace.att}
      - {label: "1 m/s, pitch map", point: mit_walk_map_late, key: walk.map}
      - {label: "1 m/s, attitude map", point: mit_walk_att_late, key: walk.att}
    columns:
      - {head: "MIT's stack, front legs x2", value: label}
      - {head: abs(mean pitch), value: abs, metric: steady.mean_pitch_deg}
      - {head: RMS attitude error, value: stats, metric: steady.rms_attitude_deg}
      - {head: roll ripple, value: stats, metric: steady.ripple_roll_deg}
      - {head: peak abs(roll), value: stats, metric: steady.peak_abs_roll_deg}
      - {head: falls, value: fell, key: falls}
  - name: mit.speeds
    caption: "Unloaded, each stack alone: mean pitch [deg] (mean vx [m/s]), the last 8 s (ours) and 16 s
      (MIT's) of the run:"
    rows:
      - {label: "ours", s: ours, point: ours_speed_0, key: ours}
      - {label: "MIT's", s: mit, point: mit_speed_0, key: mit}
    columns:
      - {head: stack, value: label}
      - {head: 0 m/s, point: "{s}_speed_0", value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, spread: false, metric: steady.mean_pitch_deg},
                 vx: {value: stats, spread: false, metric: steady.mean_vx_mps}}}
      - {head: pitch, point: "{s}_speed_0", value: stats, spread: false, metric: steady.mean_pitch_deg, hidden: true,
         key: speed_0.pitch}
      - {head: 0.5 m/s, point: "{s}_speed_0.5", value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, spread: false, metric: steady.mean_pitch_deg},
                 vx: {value: stats, spread: false, metric: steady.mean_vx_mps}}}
      - {head: pitch, point: "{s}_speed_0.5", value: stats, spread: false, metric: steady.mean_pitch_deg, hidden: true,
         key: speed_0.5.pitch}
      - {head: 1 m/s, point: "{s}_speed_1", value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, spread: false, metric: steady.mean_pitch_deg},
                 vx: {value: stats, spread: false, metric: steady.mean_vx_mps}}}
      - {head: pitch, point: "{s}_speed_1", value: stats, spread: false, metric: steady.mean_pitch_deg, hidden: true,
         key: speed_1.pitch}
      - {head: 1.5 m/s, point: "{s}_speed_1.5", value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, spread: false, metric: steady.mean_pitch_deg},
                 vx: {value: stats, spread: false, metric: steady.mean_vx_mps}}}
      - {head: pitch, point: "{s}_speed_1.5", value: stats, spread: false, metric: steady.mean_pitch_deg, hidden: true,
         key: speed_1.5.pitch}
  - name: mit.learning
    caption: "While each map learns in place (the last 20 s of its 100 s), mean ± sd over 10 seeds:"
    rows:
      - {label: "ours, pitch map", point: ours_learn, key: ours.learn}
      - {label: "ours, attitude map", point: ours_learn_att, key: ours.learn_att}
      - {label: "MIT's, pitch map", point: mit_learn, key: mit.learn}
      - {label: "MIT's, attitude map", point: mit_learn_att, key: mit.learn_att}
    columns:
      - {head: "stack, map", value: label}
      - {head: abs(mean pitch), value: abs, metric: steady.mean_pitch_deg}
      - {head: roll sd, value: stats, metric: steady.std_roll_deg}
      - {head: peak abs(roll), value: stats, metric: steady.peak_abs_roll_deg}
      - {head: RMS attitude error, value: stats, metric: steady.rms_attitude_deg}
      - {head: falls, value: fell, key: falls}
      - {head: roll sd, value: stats, spread: false, metric: steady.std_roll_deg, hidden: true, key: std_roll_deg}
