# The tuned profile (this project's choices) in full, with every method of the comparison:
# the maps learned in place, loaded and unloaded; in place, walking, slopes and the
# payload step, each against every baseline. Runs without a map are deterministic and run
# for seed 1 only. `raw` is the pitch map without the stance projection and the stride
# filter: the paper's rule for applying the forces, in this profile. Part of
# scripts/reproduce.sh; scripts/results.py reads its table.
name: reproduce_tuned
seeds: 10
layout: "seed_{seed}/{point}"
set: [profile=tuned]
defs:
  inplace: &inplace [log.metrics_start_s=5]
  walk: &walk [log.metrics_start_s=4]
  always_on: &always_on [motor_map.enabled=true, "motor_map.toggle_times_s=[]"]
  map: &map ["motor_map.load_file={point:learn}/map.bin"]
  raw: &raw [motor_map.stance_projection=none, motor_map.output_filter_cycles=0]
  rawmap: &rawmap [*raw, "motor_map.load_file={point:learn_raw}/map.bin"]
  att: &att [motor_map.axes=roll_pitch]
  amap: &amap [motor_map.axes=roll_pitch, "motor_map.load_file={point:learn_att}/map.bin"]
  # the attitude map as the load grid's attitude_map_roll_torque: exploration scaled to the
  # error, the phase credit, each action held 40 ms, the roll map's output a torque; it is
  # deployed at the 25 Hz it learned at (at 10 kHz it leaves 0.98 deg pitch where it
  # learned 0.08, seed 1)
  rt: &rt [motor_map.axes=roll_pitch, motor_map.output=roll_torque, motor_map.map.explore_ref_reward=1,
           motor_map.map.phase_bins=13, motor_map.learn_period_s=0.04,
           motor_map.map.iterations_per_epoch=5, motor_map.map.epochs=500]
  rtmap: &rtmap [*rt, "motor_map.load_file={point:learn_rt}/map.bin", motor_map.deploy_period_s=0.04]
  pi: &pi [attitude_pi.enabled=true]
  l1: &l1 [l1_adaptive.enabled=true]
  off: &off [motor_map.mode=off]
  ne: &ne [motor_map.mode=never_ending]
  integral: &integral [mit_integral.enabled=true]
  oracle: &oracle [controller_knows_load=true]
  nominal: &nominal [load.front_leg_mass_scale=1]
points:
  # learning: loaded (the paper's case) and nominal (the map must learn to do nothing);
  # the attitude map (roll and pitch) the same two ways
  - {name: learn, scenario: ../../paper/learn_in_place.yaml}
  - {name: learn_nominal, scenario: ../../paper/learn_in_place.yaml, set: [*nominal]}
  - {name: learn_raw, scenario: ../../paper/learn_in_place.yaml, set: [*raw]}
  - {name: learn_att, scenario: ../../paper/learn_in_place.yaml, set: [*att]}
  - {name: learn_att_nominal, scenario: ../../paper/learn_in_place.yaml, set: [*att, *nominal]}
  - {name: learn_rt, scenario: ../../paper/learn_in_place.yaml, set: [*rt]}
  - {name: learn_rt_nominal, scenario: ../../paper/learn_in_place.yaml, set: [*rt, *nominal]}

  # in place, 10 kHz: the baselines, the map always on, the on/off test of Fig. 9
  - {name: inplace_mpc, scenario: ../../paper/test_in_place.yaml, seeds: [1], set: [*inplace, *off]}
  - {name: inplace_integral, scenario: ../../paper/test_in_place.yaml, seeds: [1], set: [*inplace, *off, *integral]}
  - {name: inplace_pi, scenario: ../../paper/test_in_place.yaml, seeds: [1], set: [*inplace, *off, *pi]}
  - {name: inplace_l1, scenario: ../../paper/test_in_place.yaml, seeds: [1], set: [*inplace, *off, *l1]}
  - {name: inplace_l1_pi, scenario: ../../paper/test_in_place.yaml, seeds: [1], set: [*inplace, *off, *l1, *pi]}
  - {name: inplace_oracle, scenario: ../../paper/test_in_place.yaml, seeds: [1], set: [*inplace, *off, *oracle]}
  - {name: inplace_map, scenario: ../../paper/test_in_place.yaml, set: [*inplace, *map, *always_on]}
  - {name: inplace_onoff, scenario: ../../paper/test_in_place.yaml, set: [*map]}
  - {name: inplace_raw, scenario: ../../paper/test_in_place.yaml, set: [*inplace, *rawmap, *always_on]}
  - {name: inplace_map_pi, scenario: ../../paper/test_in_place.yaml, set: [*inplace, *map, *always_on, *pi]}
  - {name: inplace_att, scenario: ../../paper/test_in_place.yaml, set: [*inplace, *amap, *always_on]}
  - {name: inplace_rt, scenario: ../../paper/test_in_place.yaml, set: [*inplace, *rtmap, *always_on]}
  # the same map looked up at 100 Hz and 500 Hz instead of 10 kHz
  - {name: inplace_map_100hz, scenario: ../../paper/test_in_place.yaml,
     set: [*inplace, *map, *always_on, motor_map.deploy_period_s=0.01]}
  - {name: inplace_map_500hz, scenario: ../../paper/test_in_place.yaml,
     set: [*inplace, *map, *always_on, motor_map.deploy_period_s=0.002]}
  # no disturbance: the nominal robot with and without the map it learned
  - {name: nominal_mpc, scenario: ../../paper/test_in_place.yaml, seeds: [1], set: [*inplace, *nominal, *off]}
  - {name: nominal_map, scenario: ../../paper/test_in_place.yaml,
     set: [*inplace, *nominal, "motor_map.load_file={point:learn_nominal}/map.bin", *always_on]}

  # walking at 1 m/s with the map trained in place; 0.5 and 1.5 m/s beside it
  - {name: walk_mpc, scenario: ../../paper/walk_1mps.yaml, seeds: [1], set: [*walk, *off]}
  - {name: walk_integral, scenario: ../../paper/walk_1mps.yaml, seeds: [1], set: [*walk, *off, *integral]}
  - {name: walk_pi, scenario: ../../paper/walk_1mps.yaml, seeds: [1], set: [*walk, *off, *pi]}
  - {name: walk_l1, scenario: ../../paper/walk_1mps.yaml, seeds: [1], set: [*walk, *off, *l1]}
  - {name: walk_l1_pi, scenario: ../../paper/walk_1mps.yaml, seeds: [1], set: [*walk, *off, *l1, *pi]}
  - {name: walk_oracle, scenario: ../../paper/walk_1mps.yaml, seeds: [1], set: [*walk, *off, *oracle]}
  - {name: walk_map, scenario: ../../paper/walk_1mps.yaml, set: [*walk, *map, *always_on]}
  - {name: walk_onoff, scenario: ../../paper/walk_1mps.yaml, set: [*map]}
  - {name: walk_raw, scenario: ../../paper/walk_1mps.yaml, set: [*walk, *rawmap, *always_on]}
  - {name: walk_map_pi, scenario: ../../paper/walk_1mps.yaml, set: [*walk, *map, *always_on, *pi]}
  - {name: walk_att, scenario: ../../paper/walk_1mps.yaml, set: [*walk, *amap, *always_on]}
  - {name: walk_rt, scenario: ../../paper/walk_1mps.yaml, set: [*walk, *rtmap, *always_on]}
  - {name: walk0.5_mpc, scenario: ../../paper/walk_1mps.yaml, seeds: [1],
     set: [*walk, locomotion.command.vx_mps=0.5, motor_map.mode=off]}
  - {name: walk0.5_map, scenario: ../../paper/walk_1mps.yaml,
     set: [*walk, locomotion.command.vx_mps=0.5, *map, *always_on]}
  - {name: walk1.5_mpc, scenario: ../../paper/walk_1mps.yaml, seeds: [1],
     set: [*walk, locomotion.command.vx_mps=1.5, motor_map.mode=off]}
  - {name: walk1.5_map, scenario: ../../paper/walk_1mps.yaml,
     set: [*walk, locomotion.command.vx_mps=1.5, *map, *always_on]}

  # slopes, with never-ending learning from the in-place map, and from a fresh map
  - {name: slopes_mpc, scenario: ../../paper/slopes.yaml, seeds: [1], set: [*off]}
  - {name: slopes_integral, scenario: ../../paper/slopes.yaml, seeds: [1], set: [*off, *integral]}
  - {name: slopes_pi, scenario: ../../paper/slopes.yaml, seeds: [1], set: [*off, *pi]}
  - {name: slopes_l1, scenario: ../../paper/slopes.yaml, seeds: [1], set: [*off, *l1]}
  - {name: slopes_l1_pi, scenario: ../../paper/slopes.yaml, seeds: [1], set: [*off, *l1, *pi]}
  - {name: slopes_oracle, scenario: ../../paper/slopes.yaml, seeds: [1], set: [*off, *oracle]}
  - {name: slopes_map, scenario: ../../paper/slopes.yaml, set: [*map]}
  - {name: slopes_fresh, scenario: ../../paper/slopes.yaml, set: ['motor_map.load_file=""']}
  - {name: slopes_raw, scenario: ../../paper/slopes.yaml, set: [*rawmap]}
  - {name: slopes_map_pi, scenario: ../../paper/slopes.yaml, set: [*map, *pi]}
  - {name: slopes_att, scenario: ../../paper/slopes.yaml, set: [*amap]}
  - {name: slopes_rt, scenario: ../../paper/slopes.yaml, set: [*rtmap]}

  # the payload step while walking (the unloaded robot; 3 kg on at 10 s, off at 25 s); the
  # maps learn on, from the ones learned on the unloaded robot; no oracle for a changing load
  - {name: step_mpc, scenario: ../../loads/payload_step_walk.yaml, seeds: [1], set: [*off]}
  - {name: step_integral, scenario: ../../loads/payload_step_walk.yaml, seeds: [1], set: [*off, *integral]}
  - {name: step_pi, scenario: ../../loads/payload_step_walk.yaml, seeds: [1], set: [*off, *pi]}
  - {name: step_l1, scenario: ../../loads/payload_step_walk.yaml, seeds: [1], set: [*off, *l1]}
  - {name: step_l1_pi, scenario: ../../loads/payload_step_walk.yaml, seeds: [1], set: [*off, *l1, *pi]}
  - {name: step_map, scenario: ../../loads/payload_step_walk.yaml,
     set: [*ne, "motor_map.load_file={point:learn_nominal}/map.bin"]}
  - {name: step_map_pi, scenario: ../../loads/payload_step_walk.yaml,
     set: [*ne, "motor_map.load_file={point:learn_nominal}/map.bin", *pi]}
  - {name: step_att, scenario: ../../loads/payload_step_walk.yaml,
     set: [*ne, *att, "motor_map.load_file={point:learn_att_nominal}/map.bin"]}
  - {name: step_rt, scenario: ../../loads/payload_step_walk.yaml,
     set: [*ne, *rt, "motor_map.load_file={point:learn_rt_nominal}/map.bin"]}

# The tables of docs/RESULTS.md (scripts/sweeplib/tables.py): each setting with every
# method, the deployment rate, the learning run.
tables:
  - name: settings
    across:
      section: "## {label}"
      labels:
        inplace: "In place, front legs x2 (maps at 10 kHz)"
        walk0.5: "Walking 0.5 m/s, front legs x2 (maps learned in place)"
        walk: "Walking 1 m/s, front legs x2 (maps learned in place)"
        walk1.5: "Walking 1.5 m/s, front legs x2 (maps learned in place)"
        slopes: "Alternating +-14 deg slopes at 0.5 m/s, front legs x2 (never-ending learning)"
        nominal: "No disturbance, in place (maps learned on the nominal robot)"
    rows:
      - {label: "MPC-WBIC alone", point: "{across}_mpc", key: mpc}
      - {label: "MIT's speed-gated integral", point: "{across}_integral", key: integral}
      - {label: "attitude PI", point: "{across}_pi", key: pi}
      - {label: "L1-adaptive", point: "{across}_l1", key: l1}
      - {label: "L1-adaptive + attitude PI", point: "{across}_l1_pi", key: l1_pi}
      - {label: "oracle (knows the load)", point: "{across}_oracle", key: oracle}
      - {label: "pitch motor map, forces as the paper applies them", point: "{across}_raw", key: raw}
      - {label: "pitch motor map, recommended (stance projection, stride filter)", point: "{across}_map", key: map}
      - {label: "attitude motor map", point: "{across}_att", key: att}
      - {label: "attitude motor map, 25 Hz, roll torque", point: "{across}_rt", key: rt}
      - {label: "pitch motor map + attitude PI", point: "{across}_map_pi", key: map_pi}
    columns:
      - {head: method, value: label}
      - {head: seeds, value: runs}
      - {group: attitude}
      - {head: "mean forward speed [m/s]", value: stats, metric: steady.mean_vx_mps, digits: 3}
      - {head: falls, value: fell}
      - {head: RMS, value: abs, metric: steady.rms_attitude_deg, spread: false, hidden: true, key: rms_attitude_deg}
      - {head: ripple, value: abs, metric: steady.ripple_roll_deg, spread: false, hidden: true, key: ripple_roll_deg}
      - {head: pitch, value: abs, metric: steady.mean_pitch_deg, spread: false, hidden: true, key: mean_pitch_deg}
  - name: rate
    title: "Deployment rate (in place, front legs x2, the same recommended maps)"
    rows:
      - {label: 10 kHz, point: inplace_map}
      - {label: 500 Hz, point: inplace_map_500hz}
      - {label: 100 Hz, point: inplace_map_100hz}
    columns:
      - {head: map looked up at, value: label}
      - {group: attitude}
      - {head: falls, value: fell}
  - name: learning
    title: "Learning in place (1000 epochs, 100 s)"
    caption: "Mean reward over the last 20 s of learning: {reward} over {seeds} seeds (the paper: about -0.5).
      While it learns, the recommended map's whole attitude over the same 20 s:"
    figures:
      reward: {value: stats, metric: motor_map.mean_reward, point: learn}
      mean_reward: {value: stats, metric: motor_map.mean_reward, spread: false, point: learn}
      seeds: {value: runs, point: learn}
    rows:
      - {label: "pitch motor map, forces as the paper applies them", point: learn_raw}
      - {label: "pitch motor map, recommended (stance projection, stride filter)", point: learn}
    columns:
      - {head: map, value: label}
      - {group: attitude}
  - name: headline
    rows:
      - {label: "in place: abs(mean pitch)", paper: "4.5 -> -0.1", at: inplace, points: "`inplace_*`", point: "{at}_mpc", value: abs, metric: steady.mean_pitch_deg}
      - {label: "in place: RMS attitude error", paper: "-", at: inplace, points: "`inplace_*`", point: "{at}_mpc", value: stats, metric: steady.rms_attitude_deg}
      - {label: "in place: roll ripple", paper: "-", at: inplace, points: "`inplace_*`", point: "{at}_mpc", value: stats, metric: steady.ripple_roll_deg}
      - {label: "in place: peak abs(roll)", paper: "-", at: inplace, points: "`inplace_*`", point: "{at}_mpc", value: stats, metric: steady.peak_abs_roll_deg}
      - {label: "1 m/s: abs(mean pitch)", paper: "5 -> 0.7 ± 0.5", at: walk, points: "`walk_*`", point: "{at}_mpc", value: abs, metric: steady.mean_pitch_deg}
      - {label: "1 m/s: RMS attitude error", paper: "-", at: walk, points: "`walk_*`", point: "{at}_mpc", value: stats, metric: steady.rms_attitude_deg}
      - {label: "1 m/s: roll ripple", paper: "-", at: walk, points: "`walk_*`", point: "{at}_mpc", value: stats, metric: steady.ripple_roll_deg}
      - {label: "1 m/s: peak abs(roll)", paper: "-", at: walk, points: "`walk_*`", point: "{at}_mpc", value: stats, metric: steady.peak_abs_roll_deg}
      - {label: "+-14 deg slopes: abs(mean pitch)", paper: "copes after one pass", at: slopes, points: "`slopes_*`", point: "{at}_mpc", value: abs, metric: steady.mean_pitch_deg}
      - {label: "+-14 deg slopes: RMS attitude error", paper: "-", at: slopes, points: "`slopes_*`", point: "{at}_mpc", value: stats, metric: steady.rms_attitude_deg}
      - {label: "+-14 deg slopes: roll ripple", paper: "-", at: slopes, points: "`slopes_*`", point: "{at}_mpc", value: stats, metric: steady.ripple_roll_deg}
      - {label: "+-14 deg slopes: peak abs(roll)", paper: "-", at: slopes, points: "`slopes_*`", point: "{at}_mpc", value: stats, metric: steady.peak_abs_roll_deg}
    columns:
      - {head: "setting, front legs x2 (deg)", value: label}
      - {head: paper, value: text, of: paper}
      - {head: MPC-WBIC alone, point: "{at}_mpc"}
      - {head: attitude PI, point: "{at}_pi"}
      - {head: pitch map as the paper applies it, point: "{at}_raw"}
      - {head: "pitch map, recommended", point: "{at}_map"}
      - {head: points of `reproduce.sh`, value: text, of: points}
  # the cuts the prose quotes as cut.SETTING.METHOD.pitch|rms
  - name: cut
    rows:
      - {label: inplace, key: inplace, point: inplace_map, base: inplace_mpc, pi: inplace_pi}
      - {label: walk, key: walk, point: walk_map, base: walk_mpc, pi: walk_pi}
      - {label: slopes, key: slopes, point: slopes_map, base: slopes_mpc, pi: slopes_pi}
    columns:
      - {head: setting, value: label}
      - {head: map, value: cut, metric: steady.mean_pitch_deg, base: base, key: map.pitch}
      - {head: map RMS, value: cut, metric: steady.rms_attitude_deg, base: base, key: map.rms}
      - {head: PI, value: cut, metric: steady.mean_pitch_deg, base: base, of: pi, key: pi.pitch}
      - {head: PI RMS, value: cut, metric: steady.rms_attitude_deg, base: base, of: pi, key: pi.rms}
