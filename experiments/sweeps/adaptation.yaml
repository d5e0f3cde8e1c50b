# The adaptation study: how each method follows a load that changes while the robot runs.
# Each event attaches a load at t_on and removes it at t_off; the controller is not told.
#   inplace   trotting in place, the front legs' mass x2.2 from 8 s, x1 from 20 s
#   lateral   in place, 4.5 kg at (0.05, -0.05, 0.06) m from 8 s to 20 s
#   rear      in place, the rear legs' mass x2 from 8 s to 20 s
#   walk      at 0.8 m/s, 3 kg at (0.10, 0.03, 0.06) m from 10 s to 25 s (the payload step)
#   none      in place, no load for 60 s: a never-ending map must leave the robot alone
# Every method of the every-method table runs on the same events, but the oracle (it cannot
# follow load events) and the 25 Hz roll-torque map. Each map keeps learning (never-ending,
# the paper's rule in the tuned profile) from the previous load's map (the one it learned
# on the unloaded robot, 100 s in place or at 0.8 m/s: `learn`, `learn_att`) or from an
# empty map; `scaled_*` beside it with exploration scaled to the error, and the ablation of
# that setting's three choices. A method without a map is deterministic and runs for seed 1.
# Part of scripts/reproduce.sh; scripts/results.py reads its table (docs/RESULTS.md,
# "Adaptation").
name: adaptation
scenario: ../loads/load_step_in_place.yaml
seeds: 10
layout: "{event}/seed_{seed}/{point}"
set: [profile=tuned]
defs:
  off: &off [motor_map.mode=off]
  ne: &ne [motor_map.mode=never_ending]
  att: &att [motor_map.axes=roll_pitch]
  prev: &prev ["motor_map.load_file={point:learn@event=inplace}/map.bin"]
  prev_att: &prev_att ["motor_map.load_file={point:learn_att@event=inplace}/map.bin"]
  walk_prev: &walk_prev ["motor_map.load_file={point:learn@event=walk}/map.bin"]
  raw: &raw [motor_map.stance_projection=none, motor_map.output_filter_cycles=0]
  pi: &pi [attitude_pi.enabled=true]
  l1: &l1 [l1_adaptive.enabled=true]
  integral: &integral [mit_integral.enabled=true]
  # plasticity that rises with the error: exploration scaled to it (at full gain), and a
  # wider floor of the neighbourhood
  scaled: &scaled [motor_map.map.explore_ref_reward=1, motor_map.map.floor_gain=1.0, motor_map.map.floor_radius=8]
  # its three choices one at a time
  explore: &explore [motor_map.map.explore_ref_reward=1]
  explore_gain: &explore_gain [motor_map.map.explore_ref_reward=1, motor_map.map.floor_gain=1.0]
  radius: &radius [motor_map.map.floor_radius=8]
  # a map learning on the unloaded robot (learn_grid.yaml): never-ending from an empty map
  # for 100 s, with no load event
  learning: &learning [duration_s=102, "load_events=[]", log.metrics_start_s=82]
grid:
  event:
    inplace: []
    lateral: ["load_events=[{t_s: 8, load: {payload_kg: 4.5, payload_pos_m: [0.05, -0.05, 0.06]}}, {t_s: 20, load: {}}]"]
    rear: ["load_events=[{t_s: 8, load: {rear_leg_mass_scale: 2}}, {t_s: 20, load: {}}]"]
    walk:
      set: [duration_s=35, locomotion.command.vx_mps=0.8, locomotion.command.start_s=0.5,
            locomotion.command.ramp_s=1.0,
            "load_events=[{t_s: 10, load: {payload_kg: 3, payload_pos_m: [0.10, 0.03, 0.06]}}, {t_s: 25, load: {}}]"]
      points:
        map_prev: [*walk_prev]
        map_pi_prev: [*walk_prev]
        scaled_prev: [*walk_prev]
        att_scaled_prev: ["motor_map.load_file={point:learn_att@event=walk}/map.bin"]
        explore_prev: [*walk_prev]
        explore_gain_prev: [*walk_prev]
        radius_prev: [*walk_prev]
        att_prev: ["motor_map.load_file={point:learn_att@event=walk}/map.bin"]
    none: [duration_s=64, "load_events=[]"]
points:
  - {name: learn, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]}, set: [*learning]}
  - {name: learn_att, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]}, set: [*learning, *att]}
  - {name: mpc, seeds: [1], set: [*off]}
  - {name: integral, seeds: [1], set: [*off, *integral]}
  - {name: pi, seeds: [1], set: [*off, *pi]}
  - {name: l1, seeds: [1], set: [*off, *l1]}
  - {name: l1_pi, seeds: [1], set: [*off, *l1, *pi]}
  - {name: map_prev, set: [*ne, *prev]}
  - {name: map_empty, set: [*ne]}
  - {name: raw_empty, set: [*ne, *raw]}
  - {name: att_prev, set: [*ne, *att, *prev_att]}
  - {name: att_empty, set: [*ne, *att]}
  - {name: map_pi_prev, set: [*ne, *prev, *pi]}
  - {name: scaled_prev, set: [*ne, *prev, *scaled]}
  - {name: scaled_empty, set: [*ne, *scaled]}
  - {name: att_scaled_prev, set: [*ne, *att, *prev_att, *scaled]}
  - {name: att_scaled_empty, set: [*ne, *att, *scaled]}
  # the ablation of `scaled`, from the previous load's map
  - {name: explore_prev, set: [*ne, *prev, *explore]}
  - {name: explore_gain_prev, set: [*ne, *prev, *explore_gain]}
  - {name: radius_prev, set: [*ne, *prev, *radius]}
table: [load_events.0.settle_s, load_events.0.peak_abs_pitch_deg, load_events.0.peak_abs_roll_deg,
        load_events.0.rms_attitude_10s_deg, load_events.1.settle_s, load_events.1.peak_abs_pitch_deg,
        load_events.1.peak_abs_roll_deg, load_events.1.rms_attitude_10s_deg, steady.rms_attitude_deg]
