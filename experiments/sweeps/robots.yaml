# Third-party quadrupeds loaded from their MJCFs as published (models/aliengo,
# models/hyqreal, models/go1, models/a1), under the same scenarios as the Mini Cheetah,
# the numbers scaled to each robot from the Mini Cheetah's (robot_scaling.h); the tuned
# profile. The unloaded trot in place (30 s) and walking (20 s) at 0.5 and 1 m/s; the
# front legs' mass doubled: the pitch map learned in place for 100 s, then deployed in
# place and at 0.5 m/s. In place each map is deployed twice: with its output unfiltered
# (the robots' setting) and with the stride filter of the Mini Cheetah's tuned profile
# (output_filter_cycles: 1), which acts only when a map is deployed; and every map again
# with its output weights kept within the clamp (motor_map.map.output_limit, the *_clip
# points).
# Needs MMC_SHARED_DIR (docs/ROBOTS.md):
#   MMC_SHARED_DIR=... python3 scripts/sweep.py run experiments/sweeps/robots.yaml
# scripts/results.py writes the tables of docs/ROBOTS.md.
name: robots
seeds: 5
layout: "{robot}/seed_{seed}/{point}"
set: [profile=tuned]
defs:
  raw: &raw [motor_map.output_filter_cycles=0]
  # the map's output weights kept within the Mini Cheetah's 60 N clamp, scaled by weight
  clip: &clip [motor_map.output_filter_cycles=0, motor_map.map.output_limit=60]
  filt: &filt [motor_map.output_filter_cycles=1]
  off: &off [motor_map.mode=off, load.front_leg_mass_scale=1]
  trot: &trot [duration_s=30, log.metrics_start_s=5]
  walk: &walk [duration_s=20, log.metrics_start_s=6, locomotion.command.start_s=0.5, plant.physics_dt_s=0.0005]
  on: &on [motor_map.enabled=true, "motor_map.toggle_times_s=[]", log.metrics_start_s=5]
  mpc: &mpc [motor_map.mode=off, log.metrics_start_s=5]
  map: &map ["motor_map.load_file={point:learn}/map.bin"]
  map_clip: &map_clip ["motor_map.load_file={point:learn_clip}/map.bin"]
grid:
  robot:
    aliengo: [robot=../../models/aliengo/robot.yaml]
    hyqreal: [robot=../../models/hyqreal/robot.yaml]
    go1: [robot=../../models/go1/robot.yaml]
    a1: [robot=../../models/a1/robot.yaml]
points:
  # unloaded, no map
  - {name: trot, scenario: ../paper/test_in_place.yaml, seeds: [1], set: [*off, *trot]}
  - {name: walk_0.5, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*off, *walk, locomotion.command.vx_mps=0.5]}
  - {name: walk_1, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*off, *walk, locomotion.command.vx_mps=1.0]}
  # front legs x2: learning in place
  - {name: learn, scenario: ../paper/learn_in_place.yaml, set: [*raw]}
  - {name: learn_clip, scenario: ../paper/learn_in_place.yaml, set: [*clip]}
  # front legs x2, in place: no map, the maps deployed
  - {name: inplace_mpc, scenario: ../paper/test_in_place.yaml, seeds: [1], set: [*mpc]}
  - {name: inplace_map, scenario: ../paper/test_in_place.yaml, set: [*raw, *on, *map]}
  - {name: inplace_filt, scenario: ../paper/test_in_place.yaml, set: [*filt, *on, *map]}
  - {name: inplace_clip, scenario: ../paper/test_in_place.yaml, set: [*clip, *on, *map_clip]}
  # front legs x2 at 0.5 m/s, the map learned in place
  - {name: walk_mpc, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*mpc, locomotion.command.vx_mps=0.5]}
  - {name: walk_map, scenario: ../paper/walk_1mps.yaml, set: [*raw, *on, locomotion.command.vx_mps=0.5, *map]}
  - {name: walk_clip, scenario: ../paper/walk_1mps.yaml, set: [*clip, *on, locomotion.command.vx_mps=0.5, *map_clip]}

# The tables of docs/ROBOTS.md and the README (scripts/sweeplib/tables.py).
tables:
  - name: robots.unloaded
    caption: "Unloaded, no map, one run each: in place the last 25 s of 30, walking the last 14 s of 20;
      abs(mean pitch) [deg] (mean vx [m/s]), RMS attitude error [deg], falls:"
    rows:
      - {label: "Unitree Aliengo (24.6 kg)", point: trot, where: {robot: aliengo}}
      - {label: "IIT HyQReal (107.6 kg)", point: trot, where: {robot: hyqreal}}
      - {label: "Unitree Go1 (12.7 kg)", point: trot, where: {robot: go1}}
      - {label: "Unitree A1 (12.5 kg)", point: trot, where: {robot: a1}}
    columns:
      - {head: robot, value: label}
      - {head: in place, value: template, text: "{pitch} ({vx})", parts: {pitch: {value: abs, spread: false, metric: steady.mean_pitch_deg},
                                                   vx: {value: stats, spread: false, metric: steady.mean_vx_mps}}}
      - {head: 0.5 m/s, point: walk_0.5, value: template, text: "{pitch} ({vx})", parts: {pitch: {value: abs, spread: false, metric: steady.mean_pitch_deg},
                                                   vx: {value: stats, spread: false, metric: steady.mean_vx_mps}}}
      - {head: 1 m/s, point: walk_1, value: template, text: "{pitch} ({vx})", parts: {pitch: {value: abs, spread: false, metric: steady.mean_pitch_deg},
                                                   vx: {value: stats, spread: false, metric: steady.mean_vx_mps}}}
      - {head: "RMS attitude (in place, 0.5, 1)", value: template, text: "{trot}, {half}, {one}",
         parts: {trot: {value: stats, metric: steady.rms_attitude_deg},
                 half: {value: stats, metric: steady.rms_attitude_deg, point: walk_0.5},
                 one: {value: stats, metric: steady.rms_attitude_deg, point: walk_1}}}
      - {head: falls, value: fell, point: [trot, walk_0.5, walk_1]}
  - name: robots.maps
    caption: "Front legs' mass x2, the pitch map learned in place for 100 s, {seeds} seeds (mean ± sd over
      seeds; one run without a map), the last 25 s in place and the last 7 s at 0.5 m/s; the cut is of the
      mean over seeds of abs(mean pitch), and of the RMS attitude error:"
    figures:
      seeds: {value: seeds, point: inplace_map, where: {robot: aliengo}}
    rows:
      - {label: "Unitree Aliengo (24.6 kg), in place", map: "none", point: inplace_mpc, where: {robot: aliengo}}
      - {label: "Unitree Aliengo (24.6 kg), in place", map: "pitch map", point: inplace_map, base: inplace_mpc, where: {robot: aliengo}}
      - {label: "Unitree Aliengo (24.6 kg), in place", map: "pitch map, stride filter", point: inplace_filt, base: inplace_mpc, where: {robot: aliengo}}
      - {label: "Unitree Aliengo (24.6 kg), in place", map: "pitch map, weights within the clamp", point: inplace_clip, base: inplace_mpc, where: {robot: aliengo}}
      - {label: "Unitree Aliengo (24.6 kg), 0.5 m/s", map: "none", point: walk_mpc, where: {robot: aliengo}}
      - {label: "Unitree Aliengo (24.6 kg), 0.5 m/s", map: "pitch map", point: walk_map, base: walk_mpc, where: {robot: aliengo}}
      - {label: "Unitree Aliengo (24.6 kg), 0.5 m/s", map: "pitch map, weights within the clamp", point: walk_clip, base: walk_mpc, where: {robot: aliengo}}
      - {label: "IIT HyQReal (107.6 kg), in place", map: "none", point: inplace_mpc, where: {robot: hyqreal}}
      - {label: "IIT HyQReal (107.6 kg), in place", map: "pitch map", point: inplace_map, base: inplace_mpc, where: {robot: hyqreal}}
      - {label: "IIT HyQReal (107.6 kg), in place", map: "pitch map, stride filter", point: inplace_filt, base: inplace_mpc, where: {robot: hyqreal}}
      - {label: "IIT HyQReal (107.6 kg), in place", map: "pitch map, weights within the clamp", point: inplace_clip, base: inplace_mpc, where: {robot: hyqreal}}
      - {label: "IIT HyQReal (107.6 kg), 0.5 m/s", map: "none", point: walk_mpc, where: {robot: hyqreal}}
      - {label: "IIT HyQReal (107.6 kg), 0.5 m/s", map: "pitch map", point: walk_map, base: walk_mpc, where: {robot: hyqreal}}
      - {label: "IIT HyQReal (107.6 kg), 0.5 m/s", map: "pitch map, weights within the clamp", point: walk_clip, base: walk_mpc, where: {robot: hyqreal}}
      - {label: "Unitree Go1 (12.7 kg), in place", map: "none", point: inplace_mpc, where: {robot: go1}}
      - {label: "Unitree Go1 (12.7 kg), in place", map: "pitch map", point: inplace_map, base: inplace_mpc, where: {robot: go1}}
      - {label: "Unitree Go1 (12.7 kg), in place", map: "pitch map, stride filter", point: inplace_filt, base: inplace_mpc, where: {robot: go1}}
      - {label: "Unitree Go1 (12.7 kg), in place", map: "pitch map, weights within the clamp", point: inplace_clip, base: inplace_mpc, where: {robot: go1}}
      - {label: "Unitree Go1 (12.7 kg), 0.5 m/s", map: "none", point: walk_mpc, where: {robot: go1}}
      - {label: "Unitree Go1 (12.7 kg), 0.5 m/s", map: "pitch map", point: walk_map, base: walk_mpc, where: {robot: go1}}
      - {label: "Unitree Go1 (12.7 kg), 0.5 m/s", map: "pitch map, weights within the clamp", point: walk_clip, base: walk_mpc, where: {robot: go1}}
      - {label: "Unitree A1 (12.5 kg), in place", map: "none", point: inplace_mpc, where: {robot: a1}}
      - {label: "Unitree A1 (12.5 kg), in place", map: "pitch map", point: inplace_map, base: inplace_mpc, where: {robot: a1}}
      - {label: "Unitree A1 (12.5 kg), in place", map: "pitch map, stride filter", point: inplace_filt, base: inplace_mpc, where: {robot: a1}}
      - {label: "Unitree A1 (12.5 kg), in place", map: "pitch map, weights within the clamp", point: inplace_clip, base: inplace_mpc, where: {robot: a1}}
      - {label: "Unitree A1 (12.5 kg), 0.5 m/s", map: "none", point: walk_mpc, where: {robot: a1}}
      - {label: "Unitree A1 (12.5 kg), 0.5 m/s", map: "pitch map", point: walk_map, base: walk_mpc, where: {robot: a1}}
      - {label: "Unitree A1 (12.5 kg), 0.5 m/s", map: "pitch map, weights within the clamp", point: walk_clip, base: walk_mpc, where: {robot: a1}}
    columns:
      - {head: "robot, setting", value: label}
      - {head: map, value: text, of: map}
      - {group: attitude}
      - {head: cut of pitch, value: cut, metric: steady.mean_pitch_deg, base: base}
      - {head: cut of RMS, value: cut, metric: steady.rms_attitude_deg, base: base}
      - {head: falls, value: fell}
  - name: robots.learning
    caption: "While the map learns (the last 20 s of its 100 s), per seed: abs(mean pitch) [deg]:"
    rows:
      - {label: "Unitree Aliengo (24.6 kg)", point: learn, where: {robot: aliengo}}
      - {label: "Unitree Aliengo (24.6 kg), weights within the clamp", point: learn_clip, where: {robot: aliengo}}
      - {label: "IIT HyQReal (107.6 kg)", point: learn, where: {robot: hyqreal}}
      - {label: "IIT HyQReal (107.6 kg), weights within the clamp", point: learn_clip, where: {robot: hyqreal}}
      - {label: "Unitree Go1 (12.7 kg)", point: learn, where: {robot: go1}}
      - {label: "Unitree Go1 (12.7 kg), weights within the clamp", point: learn_clip, where: {robot: go1}}
      - {label: "Unitree A1 (12.5 kg)", point: learn, where: {robot: a1}}
      - {label: "Unitree A1 (12.5 kg), weights within the clamp", point: learn_clip, where: {robot: a1}}
    columns:
      - {head: robot, value: label}
      - {head: seed 1, value: abs, spread: false, metric: steady.mean_pitch_deg, seed: 1}
      - {head: seed 2, value: abs, spread: false, metric: steady.mean_pitch_deg, seed: 2}
      - {head: seed 3, value: abs, spread: false, metric: steady.mean_pitch_deg, seed: 3}
      - {head: seed 4, value: abs, spread: false, metric: steady.mean_pitch_deg, seed: 4}
      - {head: seed 5, value: abs, spread: false, metric: steady.mean_pitch_deg, seed: 5}
      - {head: roll sd (mean ± sd), value: stats, metric: steady.std_roll_deg}
      - {head: falls, value: fell}
  - name: robots.readme
    rows:
      - {label: "in place: abs(mean pitch)", paper: "4.5 -> -0.1", point: inplace_map, base: inplace_mpc}
      - {label: "in place, weights within the clamp: abs(mean pitch)", paper: "4.5 -> -0.1", point: inplace_clip, base: inplace_mpc}
      - {label: "0.5 m/s: abs(mean pitch)", paper: "-", point: walk_map, base: walk_mpc}
      - {label: "0.5 m/s, weights within the clamp: abs(mean pitch)", paper: "-", point: walk_clip, base: walk_mpc}
    columns:
      - {head: front legs x2 (deg), value: label}
      - {head: paper (Mini Cheetah), value: text, of: paper}
      - {head: "Unitree Aliengo: no map -> map", where: {robot: aliengo}, value: template, text: "{alone} -> {map} (cut {cut})",
         parts: {alone: {value: abs, spread: false, metric: steady.mean_pitch_deg, of: base},
                 map: {value: abs, metric: steady.mean_pitch_deg}, cut: {value: cut, metric: steady.mean_pitch_deg, base: base}}}
      - {head: "IIT HyQReal: no map -> map", where: {robot: hyqreal}, value: template, text: "{alone} -> {map} (cut {cut})",
         parts: {alone: {value: abs, spread: false, metric: steady.mean_pitch_deg, of: base},
                 map: {value: abs, metric: steady.mean_pitch_deg}, cut: {value: cut, metric: steady.mean_pitch_deg, base: base}}}
      - {head: "Unitree Go1: no map -> map", where: {robot: go1}, value: template, text: "{alone} -> {map} (cut {cut})",
         parts: {alone: {value: abs, spread: false, metric: steady.mean_pitch_deg, of: base},
                 map: {value: abs, metric: steady.mean_pitch_deg}, cut: {value: cut, metric: steady.mean_pitch_deg, base: base}}}
      - {head: "Unitree A1: no map -> map", where: {robot: a1}, value: template, text: "{alone} -> {map} (cut {cut})",
         parts: {alone: {value: abs, spread: false, metric: steady.mean_pitch_deg, of: base},
                 map: {value: abs, metric: steady.mean_pitch_deg}, cut: {value: cut, metric: steady.mean_pitch_deg, base: base}}}
