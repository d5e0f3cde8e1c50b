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
# empty map; `rec_*` beside it in the recommended never-ending setting (the profile
# never_ending), learning its previous load's map in the same setting (`learn_rec`), and
# the ablation of that setting: each of its seven choices undone alone (`rec_no_*`); then
# an idea measured and not taken: a map whose cells away from zero error learned to push
# back (its reference moved while it learned), with the paper's rule and in the
# recommended setting. A method without a map is deterministic
# and runs for seed 1.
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
  # the recommended never-ending setting (experiments/profiles/never_ending.yaml)
  rec: &rec [profile=never_ending]
  # a map learning on the unloaded robot (learn_grid.yaml): never-ending from an empty map
  # for 100 s, with no load event
  learning: &learning [duration_s=102, "load_events=[]", log.metrics_start_s=82]
  # the map's reference moved within +-3 deg every second until 90 s while it learns, so
  # that its cells away from zero error win and learn to push back
  push: &push [motor_map.excursion_deg=3, motor_map.excursion_hold_s=1, motor_map.excursion_until_s=90]
grid:
  event:
    inplace: []
    lateral: ["load_events=[{t_s: 8, load: {payload_kg: 4.5, payload_pos_m: [0.05, -0.05, 0.06]}}, {t_s: 20, load: {}}]"]
    rear: ["load_events=[{t_s: 8, load: {rear_leg_mass_scale: 2}}, {t_s: 20, load: {}}]"]
    walk:
      set: [duration_s=35, locomotion.command.vx_mps=0.8, locomotion.command.start_s=0.5,
            locomotion.command.ramp_s=1.0,
            "load_events=[{t_s: 10, load: {payload_kg: 3, payload_pos_m: [0.10, 0.03, 0.06]}}, {t_s: 25, load: {}}]"]
      # each map from the one it learned walking
      points:
        map_prev: [*walk_prev]
        map_pi_prev: [*walk_prev]
        att_prev: ["motor_map.load_file={point:learn_att@event=walk}/map.bin"]
        att_rec_prev: ["motor_map.load_file={point:learn_att_rec@event=walk}/map.bin"]
        rec_prev: ["motor_map.load_file={point:learn_rec@event=walk}/map.bin"]
        rec_no_explore_prev: ["motor_map.load_file={point:learn_rec_no_explore@event=walk}/map.bin"]
        rec_no_gain_prev: ["motor_map.load_file={point:learn_rec_no_gain@event=walk}/map.bin"]
        rec_no_radius_prev: ["motor_map.load_file={point:learn_rec_no_radius@event=walk}/map.bin"]
        rec_no_eta_prev: ["motor_map.load_file={point:learn_rec_no_eta@event=walk}/map.bin"]
        rec_no_alpha_prev: ["motor_map.load_file={point:learn_rec_no_alpha@event=walk}/map.bin"]
        rec_no_sagittal_prev: ["motor_map.load_file={point:learn_rec_no_sagittal@event=walk}/map.bin"]
        rec_no_anti_prev: ["motor_map.load_file={point:learn_rec_no_anti@event=walk}/map.bin"]
        push_prev: ["motor_map.load_file={point:learn_push@event=walk}/map.bin"]
        rec_push_prev: ["motor_map.load_file={point:learn_rec_push@event=walk}/map.bin"]
    none: [duration_s=64, "load_events=[]"]
points:
  # the previous load's maps: 100 s on the unloaded robot, in place and walking
  - {name: learn, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]}, set: [*learning]}
  - {name: learn_att, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]}, set: [*learning, *att]}
  - {name: learn_att_rec, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *att, *rec]}
  - {name: learn_rec, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec]}
  - {name: learn_rec_no_explore, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec, motor_map.map.explore_ref_reward=0]}
  - {name: learn_rec_no_gain, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec, motor_map.map.floor_gain=0.5]}
  - {name: learn_rec_no_radius, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec, motor_map.map.floor_radius=3]}
  - {name: learn_rec_no_eta, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec, motor_map.map.floor_eta_out=0.2]}
  - {name: learn_rec_no_alpha, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec, "motor_map.map.alpha=[2, 0, 10]"]}
  - {name: learn_rec_no_sagittal, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec, motor_map.stance_projection=own_axis]}
  - {name: learn_rec_no_anti, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec, motor_map.map.antithetic=false]}
  - {name: learn_push, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *ne, *push]}
  - {name: learn_rec_push, scenario: ../loads/learn_grid.yaml, grid: {event: [inplace, walk]},
     set: [*learning, *rec, *push]}
  # every method of the every-method table that can follow a load event
  - {name: mpc, seeds: [1], set: [*off]}
  - {name: integral, seeds: [1], set: [*off, *integral]}
  - {name: pi, seeds: [1], set: [*off, *pi]}
  - {name: l1, seeds: [1], set: [*off, *l1]}
  - {name: l1_pi, seeds: [1], set: [*off, *l1, *pi]}
  # the maps with the paper's rule
  - {name: map_prev, set: [*ne, *prev]}
  - {name: map_empty, set: [*ne]}
  - {name: raw_empty, set: [*ne, *raw]}
  - {name: att_prev, set: [*ne, *att, *prev_att]}
  - {name: att_empty, set: [*ne, *att]}
  - {name: map_pi_prev, set: [*ne, *prev, *pi]}
  # the recommended setting, from an empty map and from the previous load's map
  - {name: rec_empty, set: [*rec]}
  - {name: att_rec_empty, set: [*rec, *att]}
  - {name: att_rec_prev, set: [*rec, *att, "motor_map.load_file={point:learn_att_rec@event=inplace}/map.bin"]}
  # rec_prev, its ablation (each choice undone alone) and the ideas not taken
  - {name: rec_prev, set: [*rec, "motor_map.load_file={point:learn_rec@event=inplace}/map.bin"]}
  - {name: rec_no_explore_prev, set: [*rec, motor_map.map.explore_ref_reward=0, "motor_map.load_file={point:learn_rec_no_explore@event=inplace}/map.bin"]}
  - {name: rec_no_gain_prev, set: [*rec, motor_map.map.floor_gain=0.5, "motor_map.load_file={point:learn_rec_no_gain@event=inplace}/map.bin"]}
  - {name: rec_no_radius_prev, set: [*rec, motor_map.map.floor_radius=3, "motor_map.load_file={point:learn_rec_no_radius@event=inplace}/map.bin"]}
  - {name: rec_no_eta_prev, set: [*rec, motor_map.map.floor_eta_out=0.2, "motor_map.load_file={point:learn_rec_no_eta@event=inplace}/map.bin"]}
  - {name: rec_no_alpha_prev, set: [*rec, "motor_map.map.alpha=[2, 0, 10]", "motor_map.load_file={point:learn_rec_no_alpha@event=inplace}/map.bin"]}
  - {name: rec_no_sagittal_prev, set: [*rec, motor_map.stance_projection=own_axis, "motor_map.load_file={point:learn_rec_no_sagittal@event=inplace}/map.bin"]}
  - {name: rec_no_anti_prev, set: [*rec, motor_map.map.antithetic=false, "motor_map.load_file={point:learn_rec_no_anti@event=inplace}/map.bin"]}
  - {name: push_prev, set: [*ne, *push, "motor_map.load_file={point:learn_push@event=inplace}/map.bin"]}
  - {name: rec_push_prev, set: [*rec, *push, "motor_map.load_file={point:learn_rec_push@event=inplace}/map.bin"]}
table: [load_events.0.settle_s, load_events.0.peak_abs_pitch_deg, load_events.0.peak_abs_roll_deg,
        load_events.0.rms_attitude_10s_deg, load_events.1.settle_s, load_events.1.peak_abs_pitch_deg,
        load_events.1.peak_abs_roll_deg, load_events.1.rms_attitude_10s_deg, steady.rms_attitude_deg]

# The tables of docs/RESULTS.md ("Adaptation") and the README (scripts/sweeplib/tables.py).
tables:
  - name: adaptation
    title: "Adaptation: load steps with the maps learning"
    caption: "`experiments/sweeps/adaptation.yaml`, the tuned profile. A load is attached and later removed;
      the controller is not told. Each map keeps learning (never-ending: the paper's rule, and beside it the
      recommended never-ending setting, `--set profile=never_ending` (docs/METHOD.md); the ablation rows
      undo its seven choices one at a time, and the rows marked not taken measure one more idea, with the
      paper's rule and in the recommended setting: a map whose cells away from zero error learned to push
      back, its reference moved within +-3 deg every second while it learned) from the previous load's map
      (learned 100 s on the unloaded robot, in the same setting) or from an empty map; 10 seeds for a map,
      one run for a deterministic method. Settle: until the stride-averaged pitch and roll stay within 0.5
      deg for 2 s, median / worst seed (never: not within the run). Peak |pitch| / |roll|: the worst
      seed's, deg. RMS: the RMS attitude error over the 10 s after the event, mean ± sd over seeds, deg."
    across:
      axis: event
      head: event
      section: "### {label}"
      labels:
        inplace: "in place, front legs x2.2 at 8 s, x1 at 20 s"
        lateral: "in place, 4.5 kg at (0.05, -0.05, 0.06) m, 8 s to 20 s"
        rear: "in place, rear legs x2, 8 s to 20 s"
        walk: "0.8 m/s, 3 kg at (0.10, 0.03, 0.06) m, 10 s to 25 s"
    rows: &methods
      - {label: "MPC-WBIC alone", point: mpc}
      - {label: "MIT's speed-gated integral", point: integral}
      - {label: "attitude PI", point: pi}
      - {label: "L1-adaptive", point: l1}
      - {label: "L1-adaptive + attitude PI", point: l1_pi}
      - {label: "pitch map as the paper applies it, from an empty map", point: raw_empty}
      - {label: "pitch map, from the previous load's map", point: map_prev}
      - {label: "pitch map, from an empty map", point: map_empty}
      - {label: "attitude map, from the previous load's map", point: att_prev}
      - {label: "attitude map, from an empty map", point: att_empty}
      - {label: "pitch map + attitude PI, from the previous load's map", point: map_pi_prev}
      - {label: "pitch map, recommended never-ending setting, from the previous load's map", point: rec_prev}
      - {label: "pitch map, recommended never-ending setting, from an empty map", point: rec_empty}
      - {label: "attitude map, recommended never-ending setting, from the previous load's map", point: att_rec_prev}
      - {label: "attitude map, recommended never-ending setting, from an empty map", point: att_rec_empty}
      - {label: "ablation: the recommended setting, its exploration not scaled to the error", point: rec_no_explore_prev}
      - {label: "ablation: the same, the gain floor at 0.5", point: rec_no_gain_prev}
      - {label: "ablation: the same, the neighbourhood floor at 3", point: rec_no_radius_prev}
      - {label: "ablation: the same, the output rate's floor at 0.2", point: rec_no_eta_prev}
      - {label: "ablation: the same, exploring (2, 0, 10) N", point: rec_no_alpha_prev}
      - {label: "ablation: the same, the stance projection with lateral forces (own_axis)", point: rec_no_sagittal_prev}
      - {label: "ablation: the same, exploration not antithetic", point: rec_no_anti_prev}
      - {label: "not taken: pitch map whose cells learned to push back, the paper's rule", point: push_prev}
      - {label: "not taken: the same in the recommended setting", point: rec_push_prev}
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
      - {head: falls, value: falls, key: falls}
  - name: adaptation.none
    title: "No load, 60 s"
    level: 3
    caption: "In place on the unloaded robot for 64 s, measured from 4 s: a never-ending map must leave it as
      it is."
    where: {event: none}
    rows: *methods
    columns:
      - {head: method, value: label}
      - {head: RMS attitude error, value: stats, metric: steady.rms_attitude_deg, key: rms}
      - {head: roll ripple, value: stats, metric: steady.ripple_roll_deg, key: ripple_roll}
      - {head: peak abs(roll), value: stats, metric: steady.peak_abs_roll_deg, key: peak_roll}
      - {head: abs(mean pitch), value: abs, metric: steady.mean_pitch_deg}
      - {head: falls, value: falls}
  - name: adaptation.readme
    rows:
      - {label: "in place, front legs x2.2: attach", point: mpc, where: {event: inplace}, event: 0}
      - {label: "in place, front legs x2.2: removal", point: mpc, where: {event: inplace}, event: 1}
      - {label: "0.8 m/s, 3 kg payload: attach", point: mpc, where: {event: walk}, event: 0}
      - {label: "0.8 m/s, 3 kg payload: removal", point: mpc, where: {event: walk}, event: 1}
    columns:
      - {head: "settle, median / worst seed", value: label}
      - {head: "MPC-WBIC alone", value: settle, point: mpc}
      - {head: "attitude PI", value: settle, point: pi}
      - {head: "L1-adaptive + PI", value: settle, point: l1_pi}
      - {head: "pitch map, never-ending (the paper's rule)", value: settle, point: map_prev}
      - {head: "pitch map, recommended never-ending setting", value: settle, point: rec_prev}
      - {head: "attitude map, recommended never-ending setting", value: settle, point: att_rec_prev}
