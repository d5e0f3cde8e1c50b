# Why the pitch map rocks the trot in roll, and what stops it (docs/ROCKING.md). In place,
# front legs x2, tuned profile. `raw` applies each map's forces as the paper does; the
# default projects them for the stance feet onto the map's own axis and smooths the
# deployed output over a gait cycle. The deployed variants zero one force component, keep
# one pair of diagonal legs, or replace the map by a constant fore-aft couple of vertical
# forces (15 N: the front feet push more, the hind less), with and without the projection.
# Each gait learns its own map. scripts/results.py writes the table.
name: rocking
seeds: 3
layout: "{point}/seed_{seed}"
set: [profile=tuned]
defs:
  raw: &raw [motor_map.stance_projection=none, motor_map.output_filter_cycles=0]
  test: &test [log.metrics_start_s=5, motor_map.enabled=true, "motor_map.toggle_times_s=[]",
               plant.physics_dt_s=0.0005, motor_map.deploy_period_s=0.0005]
  rawmap: &rawmap [*test, *raw, "motor_map.load_file={point:learn_raw}/map.bin"]
  couple: &couple [*test, motor_map.mode=off, constant_force.enabled=true,
                   "constant_force.f_B_n=[0,0,-15, 0,0,-15, 0,0,15, 0,0,15]"]
  att: &att [motor_map.axes=roll_pitch]
grid:
  locomotion.gait: [trot, pace, bound]
points:
  - {name: mpc, scenario: ../paper/test_in_place.yaml, seeds: [1], set: [*test, motor_map.mode=off]}
  - {name: learn_raw, scenario: ../paper/learn_in_place.yaml, set: [*raw]}
  - {name: learn, scenario: ../paper/learn_in_place.yaml}
  - {name: map_raw, scenario: ../paper/test_in_place.yaml, set: [*rawmap]}
  - {name: map, scenario: ../paper/test_in_place.yaml,
     set: [*test, "motor_map.load_file={point:learn}/map.bin"]}
  - {name: map_projected_only, scenario: ../paper/test_in_place.yaml,
     set: [*test, motor_map.output_filter_cycles=0, "motor_map.load_file={point:learn}/map.bin"]}
  # the raw map with parts of its output removed (trot only)
  - {name: raw_no_fz, scenario: ../paper/test_in_place.yaml, grid: {locomotion.gait: [trot]},
     set: [*rawmap, "motor_map.output_scale=[1, 1, 0]"]}
  - {name: raw_fx_only, scenario: ../paper/test_in_place.yaml, grid: {locomotion.gait: [trot]},
     set: [*rawmap, "motor_map.output_scale=[1, 0, 0]"]}
  - {name: raw_one_pair, scenario: ../paper/test_in_place.yaml, grid: {locomotion.gait: [trot]},
     set: [*rawmap, "motor_map.output_legs=[1, 0, 0, 1]"]}
  - {name: raw_filtered, scenario: ../paper/test_in_place.yaml, grid: {locomotion.gait: [trot]},
     set: [*rawmap, motor_map.output_filter_cycles=1]}
  # a constant couple instead of a map
  - {name: couple, scenario: ../paper/test_in_place.yaml, seeds: [1], set: [*couple]}
  - {name: couple_projected, scenario: ../paper/test_in_place.yaml, seeds: [1],
     set: [*couple, constant_force.keep=pitch]}
  # the attitude map (roll and pitch), raw and projected (trot only)
  - {name: learn_att_raw, scenario: ../paper/learn_in_place.yaml, grid: {locomotion.gait: [trot]}, set: [*att, *raw]}
  - {name: learn_att, scenario: ../paper/learn_in_place.yaml, grid: {locomotion.gait: [trot]}, set: [*att]}
  - {name: att_raw, scenario: ../paper/test_in_place.yaml, grid: {locomotion.gait: [trot]},
     set: [*test, *att, *raw, "motor_map.load_file={point:learn_att_raw}/map.bin"]}
  - {name: att, scenario: ../paper/test_in_place.yaml, grid: {locomotion.gait: [trot]},
     set: [*test, *att, "motor_map.load_file={point:learn_att}/map.bin"]}
table: [steady.mean_pitch_deg, steady.rms_attitude_deg, steady.ripple_roll_deg, steady.peak_abs_roll_deg,
        motor_map.mean_moment_B_nm]

# The table of docs/ROCKING.md (scripts/sweeplib/tables.py).
tables:
  - name: rocking
    caption: "In place, front legs x2, tuned profile, the map always on (3 seeds where it learns): the whole
      attitude, deg, and the mean roll moment of the map's (or the couple's) stance forces about the COM, N
      m."
    across: {axis: locomotion.gait, section: "**{label}**", labels: {trot: trot, pace: pace, bound: bound}}
    rows:
      - {label: "MPC-WBIC alone", point: mpc}
      - {label: "the map, forces as the paper applies them", point: map_raw}
      - {label: "  the same, its f_z zeroed", point: raw_no_fz}
      - {label: "  the same, f_x only", point: raw_fx_only}
      - {label: "  the same, on one diagonal pair (FR, HL) only", point: raw_one_pair}
      - {label: "  the same, smoothed over a gait cycle", point: raw_filtered}
      - {label: "a constant 15 N fore-aft couple of vertical forces", point: couple}
      - {label: "  the same, projected for the stance feet onto pitch", point: couple_projected}
      - {label: "the map learned and applied with the stance projection", point: map_projected_only}
      - {label: "  and smoothed over a gait cycle (recommended)", point: map}
      - {label: "the attitude map, forces as the paper applies them", point: att_raw}
      - {label: "the attitude map, projected and smoothed", point: att}
    columns:
      - {head: run, value: label}
      - {head: seeds, value: runs}
      - {group: attitude}
      - {head: falls, value: fell}
      - {head: ripple, value: abs, metric: steady.ripple_roll_deg, spread: false, hidden: true, key: ripple_roll_deg}
      - {head: RMS, value: abs, metric: steady.rms_attitude_deg, spread: false, hidden: true, key: rms_attitude_deg}
