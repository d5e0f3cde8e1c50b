# Beside MIT's controller, on both plants, front legs' mass x2: the attitude map with the
# least net force and the guard (the plants sweep's recommended map beside MIT's), learned
# in place for 100 s, walking at 1 m/s for 100 s, or in place and then 100 s more walking
# from the map it left (as the others, or with one of two named alternatives), each
# deployed unfiltered in place and at 1 m/s: which serves both.
# The points that the plants sweep also has (learned in place, learned walking) are the
# same runs, the same seeds.
# Needs the cheetah-mmc of a build with MMC_CHEETAH_SOFTWARE=ON:
#   CHEETAH_MMC_CLI=build-mit/bin/cheetah-mmc python3 scripts/sweep.py run experiments/sweeps/mit_walk_learning.yaml
# Its table is declared below; scripts/results.py renders it into docs/MIT_BACKEND.md.
name: mit_walk_learning
seeds: 10
defs:
  on: &on [motor_map.enabled=true, "motor_map.toggle_times_s=[]"]
  off: &off [motor_map.mode=off]
  mit_walk: &mit_walk [log.metrics_start_s=12]
  # the recommended attitude map beside MIT's: the least net force, the map held off for 2 s
  # when the attitude passes 10 deg; learned in the never-ending setting, deployed unfiltered
  map: &map [motor_map.stance_net_force=least, motor_map.axes=roll_pitch, motor_map.guard_deg=10,
             motor_map.guard_hold_s=2]
  learning: &learning [profile=never_ending, *map]
  deployed: &deployed [profile=never_ending_mit, *map, *on]
  # walking at 1 m/s from 7 s, reached at 9 s
  walking: &walking [locomotion.command.vx_mps=1, locomotion.command.start_s=7, locomotion.command.ramp_s=2]
  # two named alternatives for the walking learning from the in-place map: the exploration
  # at full amplitude whatever the error, and the phase credit over the trot's cycle in 26
  # bins (docs/METHOD.md)
  full: &full [motor_map.map.explore_ref_reward=0]
  phased: &phased [motor_map.map.phase_bins=26]
grid:
  plant.engine: [mujoco, mit]
points:
  - {name: mit_inplace_mpc, scenario: ../mit/test_in_place.yaml, seeds: [1, 2, 3], set: [*off]}
  - {name: mit_walk_mpc, scenario: ../mit/walk_1mps.yaml, seeds: [1, 2, 3], set: [*mit_walk, *off]}
  - {name: mit_learn_nelg_att, scenario: ../mit/learn_in_place.yaml, set: [*learning]}
  - {name: mit_learn_walk_nelg_att, scenario: ../mit/learn_in_place.yaml, set: [*learning, *walking]}
  - {name: mit_learn_walk2_nelg_att, scenario: ../mit/learn_in_place.yaml,
     set: [*learning, *walking, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  - {name: mit_learn_walk2f_nelg_att, scenario: ../mit/learn_in_place.yaml,
     set: [*learning, *walking, *full, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  - {name: mit_learn_walk2p_nelg_att, scenario: ../mit/learn_in_place.yaml,
     set: [*learning, *walking, *phased, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  - {name: mit_inplace_nemlg_att, scenario: ../mit/test_in_place.yaml,
     set: [*deployed, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  - {name: mit_walk_nemlg_att, scenario: ../mit/walk_1mps.yaml,
     set: [*deployed, *mit_walk, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  - {name: mit_inplace_nemlgw_att, scenario: ../mit/test_in_place.yaml,
     set: [*deployed, "motor_map.load_file={point:mit_learn_walk_nelg_att}/map.bin"]}
  - {name: mit_walk_nemlgw_att, scenario: ../mit/walk_1mps.yaml,
     set: [*deployed, *mit_walk, "motor_map.load_file={point:mit_learn_walk_nelg_att}/map.bin"]}
  - {name: mit_inplace_nemlgw2_att, scenario: ../mit/test_in_place.yaml,
     set: [*deployed, "motor_map.load_file={point:mit_learn_walk2_nelg_att}/map.bin"]}
  - {name: mit_walk_nemlgw2_att, scenario: ../mit/walk_1mps.yaml,
     set: [*deployed, *mit_walk, "motor_map.load_file={point:mit_learn_walk2_nelg_att}/map.bin"]}
  - {name: mit_inplace_nemlgw2f_att, scenario: ../mit/test_in_place.yaml,
     set: [*deployed, "motor_map.load_file={point:mit_learn_walk2f_nelg_att}/map.bin"]}
  - {name: mit_walk_nemlgw2f_att, scenario: ../mit/walk_1mps.yaml,
     set: [*deployed, *mit_walk, "motor_map.load_file={point:mit_learn_walk2f_nelg_att}/map.bin"]}
  - {name: mit_inplace_nemlgw2p_att, scenario: ../mit/test_in_place.yaml,
     set: [*deployed, *phased, "motor_map.load_file={point:mit_learn_walk2p_nelg_att}/map.bin"]}
  - {name: mit_walk_nemlgw2p_att, scenario: ../mit/walk_1mps.yaml,
     set: [*deployed, *phased, *mit_walk, "motor_map.load_file={point:mit_learn_walk2p_nelg_att}/map.bin"]}
tables:
  - name: mit_walk_learning.maps
    caption: "Beside MIT's controller, front legs x2, the attitude map with the least net force and the
      guard deployed unfiltered: learned in place for 100 s, walking at 1 m/s for 100 s, or in place and
      then 100 s more walking at 1 m/s (exploration unscaled: motor_map.map.explore_ref_reward=0 while
      walking; phase credit: motor_map.map.phase_bins=26 while walking and deployed). In place the last
      25 s (from 10 s), at 1 m/s the last 16 s; 10 seeds for a map, 3 without (mean ± sd over seeds). The
      learning columns are the last learning run, its last 20 s."
    across: {axis: plant.engine, head: plant, labels: {mujoco: MuJoCo, mit: "MIT's simulator"}}
    rows:
      - {label: "in place: MIT's alone", point: mit_inplace_mpc}
      - {label: "in place: learned in place", point: mit_inplace_nemlg_att, base: mit_inplace_mpc,
         learn: mit_learn_nelg_att, key: inplace.place}
      - {label: "in place: learned at 1 m/s", point: mit_inplace_nemlgw_att, base: mit_inplace_mpc,
         learn: mit_learn_walk_nelg_att, key: inplace.walk}
      - {label: "in place: learned in place, then at 1 m/s", point: mit_inplace_nemlgw2_att,
         base: mit_inplace_mpc, learn: mit_learn_walk2_nelg_att, key: inplace.walk2}
      - {label: "in place: learned in place, then at 1 m/s, exploration unscaled", point: mit_inplace_nemlgw2f_att,
         base: mit_inplace_mpc, learn: mit_learn_walk2f_nelg_att, key: inplace.walk2f}
      - {label: "in place: learned in place, then at 1 m/s, phase credit", point: mit_inplace_nemlgw2p_att,
         base: mit_inplace_mpc, learn: mit_learn_walk2p_nelg_att, key: inplace.walk2p}
      - {label: "1 m/s: MIT's alone", point: mit_walk_mpc}
      - {label: "1 m/s: learned in place", point: mit_walk_nemlg_att, base: mit_walk_mpc,
         learn: mit_learn_nelg_att, key: walk.place}
      - {label: "1 m/s: learned at 1 m/s", point: mit_walk_nemlgw_att, base: mit_walk_mpc,
         learn: mit_learn_walk_nelg_att, key: walk.walk}
      - {label: "1 m/s: learned in place, then at 1 m/s", point: mit_walk_nemlgw2_att, base: mit_walk_mpc,
         learn: mit_learn_walk2_nelg_att, key: walk.walk2}
      - {label: "1 m/s: learned in place, then at 1 m/s, exploration unscaled", point: mit_walk_nemlgw2f_att,
         base: mit_walk_mpc, learn: mit_learn_walk2f_nelg_att, key: walk.walk2f}
      - {label: "1 m/s: learned in place, then at 1 m/s, phase credit", point: mit_walk_nemlgw2p_att,
         base: mit_walk_mpc, learn: mit_learn_walk2p_nelg_att, key: walk.walk2p}
    columns:
      - {head: plant, value: across}
      - {head: "MIT's + attitude map", value: label}
      - {head: "abs(mean pitch) [deg]", value: abs, metric: steady.mean_pitch_deg, key: pitch}
      - {head: cut, value: cut, metric: steady.mean_pitch_deg, base: base, key: cut}
      - {head: "RMS attitude error [deg]", value: stats, metric: steady.rms_attitude_deg, key: rms}
      - {head: "roll sd [deg]", value: stats, metric: steady.std_roll_deg, key: roll_sd}
      - {head: "roll ripple [deg]", value: stats, metric: steady.ripple_roll_deg}
      - {head: "peak abs(roll) [deg]", value: stats, metric: steady.peak_abs_roll_deg, key: peak_roll}
      - {head: "guard trips per run", value: stats, metric: motor_map.guard.trips, digits: 1, key: trips}
      - {head: falls, value: falls, map: learn, key: falls}
      - {head: "learning: roll sd [deg]", value: stats, metric: steady.std_roll_deg, of: learn, key: learn_roll_sd}
      - {head: "learning: falls", value: falls, of: learn, key: learn_falls}
