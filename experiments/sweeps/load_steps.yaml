# The payload step while walking at 0.8 m/s (3 kg attached at 10 s, removed at 25 s):
# how long each method takes to bring roll and pitch back within 0.5 deg for 2 s. The map
# starts from the one it learned on the unloaded robot and keeps learning.
name: load_steps
scenario: ../loads/payload_step_walk.yaml
seeds: 3
points:
  - {name: mpc, seeds: [1], set: [motor_map.mode=off]}
  - {name: attitude_pi, seeds: [1], set: [motor_map.mode=off, attitude_pi.enabled=true]}
  - {name: l1_pi, seeds: [1], set: [motor_map.mode=off, l1_adaptive.enabled=true, attitude_pi.enabled=true]}
  - {name: learn_unloaded, scenario: ../loads/learn_grid.yaml,
     set: [motor_map.axes=roll_pitch, locomotion.command.vx_mps=1.0]}
  - {name: attitude_map, set: [motor_map.mode=never_ending, motor_map.axes=roll_pitch,
                               "motor_map.load_file={point:learn_unloaded}/map.bin"]}
table: [load_events.0.peak_abs_roll_deg, load_events.0.settle_s, load_events.1.peak_abs_roll_deg,
        load_events.1.settle_s]
plots:
  - {metrics: [load_events.0.settle_s, load_events.1.settle_s], x: point, file: settle.png,
     points: [mpc, attitude_pi, l1_pi, attitude_map],
     ylabel: "settle time, s", title: "settle after attaching (0) and removing (1); no bar: never"}
