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
