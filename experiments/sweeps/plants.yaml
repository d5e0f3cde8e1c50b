# Two controllers on two plants: ours (MPC-WBIC, the tuned profile) and MIT's
# Cheetah-Software controller (locomotion.backend: mit), each on MuJoCo and on MIT's own
# simulator dynamics (plant.engine: mit), each with its own state estimator, physics at
# 0.5 ms. The front legs' mass doubled, in place and at 1 m/s: without a map, and with the
# pitch map and the attitude map learned in place for 100 s beside that controller on that
# plant (the paper's 4.5 -> -0.1 deg and 5 -> 0.7 +- 0.5 deg), and beside MIT's the pitch
# map in the recommended never-ending setting, deployed as it is and unfiltered (the
# profile never_ending_mit), and the attitude map so; the same two maps with the least net
# force their moment allows (motor_map.stance_net_force: least), and two ways out of a
# deployed map's stuck lean (it keeps learning, or it learned with its reference moved),
# also switched on after the stand-to-trot transition; the attitude map with a guard
# (motor_map.guard_deg), learned in place, with excursions, and walking at 1 m/s.
# The unloaded trot at four speeds. Needs the
# cheetah-mmc of a build with MMC_CHEETAH_SOFTWARE=ON:
#   CHEETAH_MMC_CLI=build-mit/bin/cheetah-mmc python3 scripts/sweep.py run experiments/sweeps/plants.yaml
# Its tables are declared below; scripts/results.py renders them into docs/MIT_BACKEND.md.
name: plants
seeds: 10
defs:
  ours: &ours [profile=tuned, estimator.type=kalman, plant.physics_dt_s=0.0005, motor_map.deploy_period_s=0.0005]
  on: &on [motor_map.enabled=true, "motor_map.toggle_times_s=[]"]
  off: &off [motor_map.mode=off]
  att: &att [motor_map.axes=roll_pitch]
  nominal: &nominal [load.front_leg_mass_scale=1]
  ours_walk: &ours_walk [*ours, log.metrics_start_s=4]
  mit_walk: &mit_walk [log.metrics_start_s=12]
  ne: &ne [profile=never_ending]
  ne_mit: &ne_mit [profile=never_ending_mit]
  least: &least [motor_map.stance_net_force=least]
  # the reference moved within +-3 deg every second until 90 s while the map learns
  excursions: &excursions [motor_map.excursion_deg=3, motor_map.excursion_hold_s=1, motor_map.excursion_until_s=90]
  # a deployed map switched on at 9 s, after MIT's stand-to-trot transition (at 6.5 s),
  # measured from 15 s
  late: &late [motor_map.enabled=false, "motor_map.toggle_times_s=[9.0]", log.metrics_start_s=15]
  still: &still [motor_map.mode=never_ending]
  # the map held off for 2 s when the attitude passes 10 deg, a learning map then fresh again
  guard: &guard [motor_map.guard_deg=10, motor_map.guard_hold_s=2]
grid:
  plant.engine: [mujoco, mit]
points:
  # learning in place, front legs x2
  - {name: ours_learn, scenario: ../paper/learn_in_place.yaml, set: [*ours]}
  - {name: ours_learn_att, scenario: ../paper/learn_in_place.yaml, set: [*ours, *att]}
  - {name: mit_learn, scenario: ../mit/learn_in_place.yaml}
  - {name: mit_learn_att, scenario: ../mit/learn_in_place.yaml, set: [*att]}
  # in place, front legs x2
  - {name: ours_inplace_mpc, scenario: ../paper/test_in_place.yaml, seeds: [1, 2, 3], set: [*ours, log.metrics_start_s=5, *off]}
  - {name: ours_inplace_map, scenario: ../paper/test_in_place.yaml,
     set: [*ours, log.metrics_start_s=5, *on, "motor_map.load_file={point:ours_learn}/map.bin"]}
  - {name: ours_inplace_att, scenario: ../paper/test_in_place.yaml,
     set: [*ours, log.metrics_start_s=5, *on, *att, "motor_map.load_file={point:ours_learn_att}/map.bin"]}
  - {name: mit_inplace_mpc, scenario: ../mit/test_in_place.yaml, seeds: [1, 2, 3], set: [*off]}
  - {name: mit_inplace_map, scenario: ../mit/test_in_place.yaml,
     set: [*on, "motor_map.load_file={point:mit_learn}/map.bin"]}
  - {name: mit_inplace_att, scenario: ../mit/test_in_place.yaml,
     set: [*on, *att, "motor_map.load_file={point:mit_learn_att}/map.bin"]}
  # 1 m/s, front legs x2, the maps learned in place
  - {name: ours_walk_mpc, scenario: ../paper/walk_1mps.yaml, seeds: [1, 2, 3], set: [*ours_walk, *off]}
  - {name: ours_walk_map, scenario: ../paper/walk_1mps.yaml,
     set: [*ours_walk, *on, "motor_map.load_file={point:ours_learn}/map.bin"]}
  - {name: ours_walk_att, scenario: ../paper/walk_1mps.yaml,
     set: [*ours_walk, *on, *att, "motor_map.load_file={point:ours_learn_att}/map.bin"]}
  - {name: mit_walk_mpc, scenario: ../mit/walk_1mps.yaml, seeds: [1, 2, 3], set: [*mit_walk, *off]}
  - {name: mit_walk_map, scenario: ../mit/walk_1mps.yaml,
     set: [*mit_walk, *on, "motor_map.load_file={point:mit_learn}/map.bin"]}
  - {name: mit_walk_att, scenario: ../mit/walk_1mps.yaml,
     set: [*mit_walk, *on, *att, "motor_map.load_file={point:mit_learn_att}/map.bin"]}
  # the pitch map beside MIT's controller in the recommended never-ending setting (the
  # profile never_ending: exploration scaled to the error, antithetic, the stance
  # projection without lateral forces), learned in place and deployed as the others
  - {name: mit_learn_ne, scenario: ../mit/learn_in_place.yaml, set: [*ne]}
  - {name: mit_inplace_ne, scenario: ../mit/test_in_place.yaml,
     set: [*ne, *on, "motor_map.load_file={point:mit_learn_ne}/map.bin"]}
  - {name: mit_walk_ne, scenario: ../mit/walk_1mps.yaml,
     set: [*ne, *mit_walk, *on, "motor_map.load_file={point:mit_learn_ne}/map.bin"]}
  # the same maps deployed unfiltered (the profile never_ending_mit), and the attitude
  # map learned in the never-ending setting and deployed so
  - {name: mit_inplace_nem, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *on, "motor_map.load_file={point:mit_learn_ne}/map.bin"]}
  - {name: mit_walk_nem, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *mit_walk, *on, "motor_map.load_file={point:mit_learn_ne}/map.bin"]}
  - {name: mit_learn_ne_att, scenario: ../mit/learn_in_place.yaml, set: [*ne, *att]}
  - {name: mit_inplace_nem_att, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *on, *att, "motor_map.load_file={point:mit_learn_ne_att}/map.bin"]}
  - {name: mit_walk_nem_att, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *mit_walk, *on, *att, "motor_map.load_file={point:mit_learn_ne_att}/map.bin"]}
  # the same two maps learned and deployed with the least net force their moment allows
  # (motor_map.stance_net_force: least)
  - {name: mit_learn_nel, scenario: ../mit/learn_in_place.yaml, set: [*ne, *least]}
  - {name: mit_inplace_neml, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *on, "motor_map.load_file={point:mit_learn_nel}/map.bin"]}
  - {name: mit_walk_neml, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *least, *mit_walk, *on, "motor_map.load_file={point:mit_learn_nel}/map.bin"]}
  - {name: mit_learn_nel_att, scenario: ../mit/learn_in_place.yaml, set: [*ne, *least, *att]}
  - {name: mit_inplace_neml_att, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *on, *att, "motor_map.load_file={point:mit_learn_nel_att}/map.bin"]}
  - {name: mit_walk_neml_att, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *least, *mit_walk, *on, *att, "motor_map.load_file={point:mit_learn_nel_att}/map.bin"]}
  # two ways out of a deployed map's stuck lean: it keeps learning (never-ending), or it
  # learned with its reference moved, so that cells away from zero error learned to push
  - {name: mit_inplace_neml_ne, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *on, motor_map.mode=never_ending, "motor_map.load_file={point:mit_learn_nel}/map.bin"]}
  - {name: mit_learn_nelx, scenario: ../mit/learn_in_place.yaml, set: [*ne, *least, *excursions]}
  - {name: mit_inplace_nemlx, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *on, "motor_map.load_file={point:mit_learn_nelx}/map.bin"]}
  # the same two ways out with the map switched on after the stand-to-trot transition, in
  # place and at 1 m/s
  - {name: mit_inplace_neml_ne_late, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *late, *still, "motor_map.load_file={point:mit_learn_nel}/map.bin"]}
  - {name: mit_walk_neml_ne_late, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *least, *mit_walk, *late, *still, "motor_map.load_file={point:mit_learn_nel}/map.bin"]}
  - {name: mit_inplace_nemlx_late, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *late, "motor_map.load_file={point:mit_learn_nelx}/map.bin"]}
  - {name: mit_walk_nemlx_late, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *least, *mit_walk, *late, "motor_map.load_file={point:mit_learn_nelx}/map.bin"]}
  # the attitude map with the least net force and the guard, learned and deployed
  - {name: mit_learn_nelg_att, scenario: ../mit/learn_in_place.yaml, set: [*ne, *least, *att, *guard]}
  - {name: mit_inplace_nemlg_att, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *on, *att, *guard, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  - {name: mit_walk_nemlg_att, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *least, *mit_walk, *on, *att, *guard, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  # the same deployed still learning, and learned with excursions
  - {name: mit_inplace_nemlg_att_ne, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *on, *att, *guard, *still, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  - {name: mit_walk_nemlg_att_ne, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *least, *mit_walk, *on, *att, *guard, *still, "motor_map.load_file={point:mit_learn_nelg_att}/map.bin"]}
  - {name: mit_learn_nelgx_att, scenario: ../mit/learn_in_place.yaml, set: [*ne, *least, *att, *guard, *excursions]}
  - {name: mit_inplace_nemlgx_att, scenario: ../mit/test_in_place.yaml,
     set: [*ne_mit, *least, *on, *att, *guard, "motor_map.load_file={point:mit_learn_nelgx_att}/map.bin"]}
  - {name: mit_walk_nemlgx_att, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *least, *mit_walk, *on, *att, *guard, "motor_map.load_file={point:mit_learn_nelgx_att}/map.bin"]}
  # the same map learned walking at 1 m/s (from 7 s, reached at 9 s), deployed at 1 m/s
  - {name: mit_learn_walk_nelg_att, scenario: ../mit/learn_in_place.yaml,
     set: [*ne, *least, *att, *guard, locomotion.command.vx_mps=1, locomotion.command.start_s=7,
           locomotion.command.ramp_s=2]}
  - {name: mit_walk_nemlgw_att, scenario: ../mit/walk_1mps.yaml,
     set: [*ne_mit, *least, *mit_walk, *on, *att, *guard, "motor_map.load_file={point:mit_learn_walk_nelg_att}/map.bin"]}
  # the unloaded trot at 0, 0.5, 1 and 1.5 m/s
  - {name: ours_speed_0, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off, *nominal, locomotion.command.vx_mps=0]}
  - {name: ours_speed_0.5, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off, *nominal, locomotion.command.vx_mps=0.5]}
  - {name: ours_speed_1, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off, *nominal, locomotion.command.vx_mps=1]}
  - {name: ours_speed_1.5, scenario: ../paper/walk_1mps.yaml, seeds: [1], set: [*ours_walk, *off, *nominal, locomotion.command.vx_mps=1.5]}
  - {name: mit_speed_0, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off, *nominal, locomotion.command.vx_mps=0]}
  - {name: mit_speed_0.5, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off, *nominal, locomotion.command.vx_mps=0.5]}
  - {name: mit_speed_1, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off, *nominal, locomotion.command.vx_mps=1]}
  - {name: mit_speed_1.5, scenario: ../mit/walk_1mps.yaml, seeds: [1], set: [*mit_walk, *off, *nominal, locomotion.command.vx_mps=1.5]}
tables:
  - name: plants.inplace
    caption: "In place, front legs x2: the last 25 s of the test run (MIT's stack from 10 s), each map learned
      beside that controller on that plant; 10 seeds for a map, 3 without (mean ± sd over seeds). The
      learning columns are the map's learning run, its last 20 s. Paper: MIT's controller on MIT's simulator.
      Switched on late: at 9 s of MIT's controller clock, which starts 3.06 s into the run, and measured
      from 15 s. Guard: the map held off for 2 s when the attitude passes 10 deg, a learning map then
      fresh again (table \"What the guard did\")."
    across: &plants {axis: plant.engine, head: plant, labels: {mujoco: MuJoCo, mit: "MIT's simulator"}}
    rows:
      - {label: "ours alone", point: ours_inplace_mpc}
      - {label: "ours + pitch map", point: ours_inplace_map, base: ours_inplace_mpc, learn: ours_learn}
      - {label: "ours + attitude map", point: ours_inplace_att, base: ours_inplace_mpc, learn: ours_learn_att}
      - {label: "MIT's alone", point: mit_inplace_mpc, paper: "4.5"}
      - {label: "MIT's + pitch map", point: mit_inplace_map, base: mit_inplace_mpc, learn: mit_learn, paper: "-0.1"}
      - {label: "MIT's + attitude map", point: mit_inplace_att, base: mit_inplace_mpc, learn: mit_learn_att}
      - {label: "MIT's + pitch map, never-ending setting", point: mit_inplace_ne, base: mit_inplace_mpc,
         learn: mit_learn_ne}
      - {label: "MIT's + pitch map, never-ending setting, deployed unfiltered", point: mit_inplace_nem,
         base: mit_inplace_mpc, learn: mit_learn_ne}
      - {label: "MIT's + attitude map, never-ending setting, deployed unfiltered", point: mit_inplace_nem_att,
         base: mit_inplace_mpc, learn: mit_learn_ne_att}
      - {label: "MIT's + pitch map, never-ending setting, least net force, deployed unfiltered",
         point: mit_inplace_neml, base: mit_inplace_mpc, learn: mit_learn_nel}
      - {label: "MIT's + pitch map, never-ending setting, least net force, deployed still learning",
         point: mit_inplace_neml_ne, base: mit_inplace_mpc, learn: mit_learn_nel}
      - {label: "MIT's + pitch map, never-ending setting, least net force, learned with excursions",
         point: mit_inplace_nemlx, base: mit_inplace_mpc, learn: mit_learn_nelx}
      - {label: "MIT's + attitude map, never-ending setting, least net force, deployed unfiltered",
         point: mit_inplace_neml_att, base: mit_inplace_mpc, learn: mit_learn_nel_att}
      - {label: "MIT's + pitch map, never-ending setting, least net force, deployed still learning, switched on late",
         point: mit_inplace_neml_ne_late, base: mit_inplace_mpc, learn: mit_learn_nel}
      - {label: "MIT's + pitch map, never-ending setting, least net force, learned with excursions, switched on late",
         point: mit_inplace_nemlx_late, base: mit_inplace_mpc, learn: mit_learn_nelx}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, deployed unfiltered",
         point: mit_inplace_nemlg_att, base: mit_inplace_mpc, learn: mit_learn_nelg_att}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, deployed still learning",
         point: mit_inplace_nemlg_att_ne, base: mit_inplace_mpc, learn: mit_learn_nelg_att}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, learned with excursions",
         point: mit_inplace_nemlgx_att, base: mit_inplace_mpc, learn: mit_learn_nelgx_att}
    columns:
      - {head: plant, value: across}
      - {head: "controller, map", value: label}
      - {head: "abs(mean pitch) [deg]", value: abs, metric: steady.mean_pitch_deg, key: pitch}
      - {head: paper, value: text, of: paper}
      - {head: cut, value: cut, metric: steady.mean_pitch_deg, base: base, key: cut}
      - {head: "RMS attitude error [deg]", value: stats, metric: steady.rms_attitude_deg, key: rms}
      - {head: "roll sd [deg]", value: stats, metric: steady.std_roll_deg, key: roll_sd}
      - {head: "roll ripple [deg]", value: stats, metric: steady.ripple_roll_deg}
      - {head: "peak abs(roll) [deg]", value: stats, metric: steady.peak_abs_roll_deg, key: peak_roll}
      - {head: falls, value: falls, map: learn, key: falls}
      - {head: "learning: roll sd [deg]", value: stats, metric: steady.std_roll_deg, of: learn, key: learn_roll_sd}
      - {head: "learning: falls", value: falls, of: learn, key: learn_falls}
  - name: plants.force
    caption: "In place, front legs x2, the pitch map beside MIT's controller in the never-ending setting,
      deployed unfiltered: what it pushes the robot with, the mean over the last 25 s of the net force of
      its stance feet and of its pitch moment about the COM (B; + forward, + up: the force on the ground),
      and the attitude it leaves."
    across: *plants
    rows:
      - {label: "stance net force free", point: mit_inplace_nem}
      - {label: "least net force", point: mit_inplace_neml}
      - {label: "least net force, deployed still learning", point: mit_inplace_neml_ne}
      - {label: "least net force, learned with excursions", point: mit_inplace_nemlx}
    columns:
      - {head: plant, value: across}
      - {head: map, value: label}
      - {head: "net force f_x [N]", value: stats, metric: "motor_map.mean_stance_force_B_n[0]", digits: 1, key: fx}
      - {head: "net force f_z [N]", value: stats, metric: "motor_map.mean_stance_force_B_n[2]", digits: 1, key: fz}
      - {head: "pitch moment [N m]", value: stats, metric: "motor_map.mean_moment_B_nm[1]", digits: 1, key: my}
      - {head: "abs(mean pitch) [deg]", value: abs, metric: steady.mean_pitch_deg, key: pitch}
      - {head: "roll sd [deg]", value: stats, metric: steady.std_roll_deg, key: roll_sd}
      - {head: "RMS attitude error [deg]", value: stats, metric: steady.rms_attitude_deg, key: rms}
      - {head: falls, value: falls, key: falls}
  - name: plants.guard
    caption: "What the guard did: how often it held the map off per run (mean ± sd over the 10 seeds, and
      the most in one run), and the runs that fell."
    across: *plants
    rows:
      - {label: "learning in place", point: mit_learn_nelg_att}
      - {label: "deployed unfiltered, in place", point: mit_inplace_nemlg_att}
      - {label: "deployed unfiltered, 1 m/s", point: mit_walk_nemlg_att}
      - {label: "deployed still learning, in place", point: mit_inplace_nemlg_att_ne}
      - {label: "deployed still learning, 1 m/s", point: mit_walk_nemlg_att_ne}
      - {label: "learning with excursions in place", point: mit_learn_nelgx_att}
      - {label: "learned with excursions, in place", point: mit_inplace_nemlgx_att}
      - {label: "learned with excursions, 1 m/s", point: mit_walk_nemlgx_att}
      - {label: "learning at 1 m/s", point: mit_learn_walk_nelg_att}
      - {label: "learned at 1 m/s, 1 m/s", point: mit_walk_nemlgw_att}
    columns:
      - {head: plant, value: across}
      - {head: "MIT's + attitude map, least net force, guard", value: label}
      - {head: "trips per run", value: stats, metric: motor_map.guard.trips, digits: 1, key: trips}
      - {head: "most in a run", value: worst, metric: motor_map.guard.trips, digits: 0}
      - {head: falls, value: falls, key: falls}
  - name: plants.walk
    caption: "At 1 m/s, front legs x2: the last 8 s (ours) and 16 s (MIT's; 13 s switched on late, as in
      place), the maps learned in place but one, learned walking at 1 m/s for 100 s; the paper's 5 -> 0.7 ± 0.5 deg is MIT's controller on MIT's
      simulator."
    across: *plants
    rows:
      - {label: "ours alone", point: ours_walk_mpc}
      - {label: "ours + pitch map", point: ours_walk_map, base: ours_walk_mpc, learn: ours_learn}
      - {label: "ours + attitude map", point: ours_walk_att, base: ours_walk_mpc, learn: ours_learn_att}
      - {label: "MIT's alone", point: mit_walk_mpc, paper: "5"}
      - {label: "MIT's + pitch map", point: mit_walk_map, base: mit_walk_mpc, learn: mit_learn, paper: "0.7 ± 0.5"}
      - {label: "MIT's + attitude map", point: mit_walk_att, base: mit_walk_mpc, learn: mit_learn_att}
      - {label: "MIT's + pitch map, never-ending setting", point: mit_walk_ne, base: mit_walk_mpc, learn: mit_learn_ne}
      - {label: "MIT's + pitch map, never-ending setting, deployed unfiltered", point: mit_walk_nem,
         base: mit_walk_mpc, learn: mit_learn_ne}
      - {label: "MIT's + attitude map, never-ending setting, deployed unfiltered", point: mit_walk_nem_att,
         base: mit_walk_mpc, learn: mit_learn_ne_att}
      - {label: "MIT's + pitch map, never-ending setting, least net force, deployed unfiltered",
         point: mit_walk_neml, base: mit_walk_mpc, learn: mit_learn_nel}
      - {label: "MIT's + attitude map, never-ending setting, least net force, deployed unfiltered",
         point: mit_walk_neml_att, base: mit_walk_mpc, learn: mit_learn_nel_att}
      - {label: "MIT's + pitch map, never-ending setting, least net force, deployed still learning, switched on late",
         point: mit_walk_neml_ne_late, base: mit_walk_mpc, learn: mit_learn_nel}
      - {label: "MIT's + pitch map, never-ending setting, least net force, learned with excursions, switched on late",
         point: mit_walk_nemlx_late, base: mit_walk_mpc, learn: mit_learn_nelx}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, deployed unfiltered",
         point: mit_walk_nemlg_att, base: mit_walk_mpc, learn: mit_learn_nelg_att}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, deployed still learning",
         point: mit_walk_nemlg_att_ne, base: mit_walk_mpc, learn: mit_learn_nelg_att}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, learned with excursions",
         point: mit_walk_nemlgx_att, base: mit_walk_mpc, learn: mit_learn_nelgx_att}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, learned at 1 m/s",
         point: mit_walk_nemlgw_att, base: mit_walk_mpc, learn: mit_learn_walk_nelg_att}
    columns:
      - {head: plant, value: across}
      - {head: "controller, map", value: label}
      - {head: "abs(mean pitch) [deg]", value: abs, metric: steady.mean_pitch_deg, key: pitch}
      - {head: paper, value: text, of: paper}
      - {head: cut, value: cut, metric: steady.mean_pitch_deg, base: base, key: cut}
      - {head: "RMS attitude error [deg]", value: stats, metric: steady.rms_attitude_deg, key: rms}
      - {head: "roll ripple [deg]", value: stats, metric: steady.ripple_roll_deg}
      - {head: "peak abs(roll) [deg]", value: stats, metric: steady.peak_abs_roll_deg}
      - {head: "mean vx [m/s]", value: stats, metric: steady.mean_vx_mps, key: vx}
      - {head: falls, value: falls, map: learn, key: falls}
  - name: plants.speeds
    caption: "Unloaded, each controller alone, one run: the last 8 s (ours) and 16 s (MIT's)."
    across: *plants
    rows:
      - {label: "ours, 0 m/s", point: ours_speed_0}
      - {label: "ours, 0.5 m/s", point: ours_speed_0.5}
      - {label: "ours, 1 m/s", point: ours_speed_1}
      - {label: "ours, 1.5 m/s", point: ours_speed_1.5}
      - {label: "MIT's, 0 m/s", point: mit_speed_0}
      - {label: "MIT's, 0.5 m/s", point: mit_speed_0.5}
      - {label: "MIT's, 1 m/s", point: mit_speed_1}
      - {label: "MIT's, 1.5 m/s", point: mit_speed_1.5}
    columns:
      - {head: plant, value: across}
      - {head: "controller, command", value: label}
      - {head: "mean vx [m/s]", value: stats, metric: steady.mean_vx_mps, digits: 3, key: vx}
      - {head: "mean pitch [deg]", value: stats, metric: steady.mean_pitch_deg, key: pitch}
      - {head: "RMS attitude error [deg]", value: stats, metric: steady.rms_attitude_deg}
      - {head: "peak abs(roll) [deg]", value: stats, metric: steady.peak_abs_roll_deg}
      - {head: falls, value: falls, key: falls}
  - name: plants.readme
    across: *plants
    rows:
      - {label: "ours alone", point: ours_inplace_mpc, walk: ours_walk_mpc}
      - {label: "ours + pitch map", point: ours_inplace_map, walk: ours_walk_map}
      - {label: "MIT's alone", point: mit_inplace_mpc, walk: mit_walk_mpc, paper: "4.5 / 5"}
      - {label: "MIT's + pitch map", point: mit_inplace_map, walk: mit_walk_map, paper: "-0.1 / 0.7 ± 0.5"}
      - {label: "MIT's + pitch map, never-ending setting", point: mit_inplace_ne, walk: mit_walk_ne}
      - {label: "MIT's + pitch map, never-ending setting, deployed unfiltered", point: mit_inplace_nem,
         walk: mit_walk_nem}
      - {label: "MIT's + pitch map, never-ending setting, least net force, deployed unfiltered",
         point: mit_inplace_neml, walk: mit_walk_neml}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, deployed unfiltered",
         point: mit_inplace_nemlg_att, walk: mit_walk_nemlg_att}
      - {label: "MIT's + attitude map, never-ending setting, least net force, guard, learned with excursions",
         point: mit_inplace_nemlgx_att, walk: mit_walk_nemlgx_att}
    columns:
      - {head: plant, value: across}
      - {head: "controller, front legs x2", value: label}
      - {head: "in place: abs(mean pitch) [deg]", value: abs, metric: steady.mean_pitch_deg}
      - {head: "1 m/s: abs(mean pitch)", value: abs, metric: steady.mean_pitch_deg, of: walk}
      - {head: "paper", value: text, of: paper}
      - {head: "in place: RMS attitude error", value: stats, metric: steady.rms_attitude_deg}
      - {head: "1 m/s: RMS attitude error", value: stats, metric: steady.rms_attitude_deg, of: walk}
      - {head: "in place: peak abs(roll)", value: stats, metric: steady.peak_abs_roll_deg}
      - {head: "1 m/s: peak abs(roll)", value: stats, metric: steady.peak_abs_roll_deg, of: walk}
      - {head: "falls in place", value: falls}
      - {head: "falls at 1 m/s", value: falls, of: walk}
