# The paper profile (the method as written): its learning, in place and walking at 0.5, 1
# and 1.5 m/s, each with the map and without it, at 10 kHz. Part of scripts/reproduce.sh.
name: reproduce_paper
seeds: 10
layout: "seed_{seed}/{point}"
set: [profile=paper]
defs:
  inplace: &inplace [log.metrics_start_s=5]
  walk: &walk [log.metrics_start_s=4]
  always_on: &always_on [motor_map.enabled=true, "motor_map.toggle_times_s=[]"]
  map: &map ["motor_map.load_file={point:paper_learn}/map.bin"]
points:
  - {name: paper_learn, scenario: ../../paper/learn_in_place.yaml}
  - {name: paper_inplace_mpc, scenario: ../../paper/test_in_place.yaml, seeds: [1],
     set: [*inplace, motor_map.mode=off]}
  - {name: paper_inplace_map, scenario: ../../paper/test_in_place.yaml, set: [*inplace, *map, *always_on]}
  - {name: paper_inplace_onoff, scenario: ../../paper/test_in_place.yaml, set: [*map]}
  - {name: paper_walk0.5_mpc, scenario: ../../paper/walk_1mps.yaml, seeds: [1],
     set: [*walk, locomotion.command.vx_mps=0.5, motor_map.mode=off]}
  - {name: paper_walk0.5_map, scenario: ../../paper/walk_1mps.yaml,
     set: [*walk, locomotion.command.vx_mps=0.5, *map, *always_on]}
  - {name: paper_walk1.0_mpc, scenario: ../../paper/walk_1mps.yaml, seeds: [1],
     set: [*walk, locomotion.command.vx_mps=1.0, motor_map.mode=off]}
  - {name: paper_walk1.0_map, scenario: ../../paper/walk_1mps.yaml,
     set: [*walk, locomotion.command.vx_mps=1.0, *map, *always_on]}
  - {name: paper_walk1.5_mpc, scenario: ../../paper/walk_1mps.yaml, seeds: [1],
     set: [*walk, locomotion.command.vx_mps=1.5, motor_map.mode=off]}
  - {name: paper_walk1.5_map, scenario: ../../paper/walk_1mps.yaml,
     set: [*walk, locomotion.command.vx_mps=1.5, *map, *always_on]}
  - {name: paper_walk_onoff, scenario: ../../paper/walk_1mps.yaml, set: [*map]}
