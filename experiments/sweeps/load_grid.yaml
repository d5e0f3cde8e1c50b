# The public load grid: every load in place and at 1 m/s under MPC-WBIC alone and every
# map (10 seeds where a method learns; each learns from a fresh map for 100 s in
# never-ending mode, the last 20 s measured); the attitude map's structure on the lateral
# loads; then the payload step while walking, each map starting from the one it learned on
# the unloaded robot at 1 m/s. Loads are the scenario's `load` section, legs in the order
# FR, FL, HR, HL. scripts/results.py writes its tables ("Load grid" in docs/RESULTS.md).
name: load_grid
seeds: 10
scenario: ../loads/learn_grid.yaml
defs:
  off: &off [motor_map.mode=off]
  raw: &raw [motor_map.stance_projection=none, motor_map.output_filter_cycles=0]
  att: &att [motor_map.axes=roll_pitch]
  scaled: &scaled [*att, motor_map.map.explore_ref_reward=1]
  # each action held 40 ms: learning at 25 Hz over the same 100 s (500 epochs of 5), 13
  # phase bins, one per place an update falls in the trot
  hold: &hold [*scaled, motor_map.map.phase_bins=13, motor_map.learn_period_s=0.04,
               motor_map.map.iterations_per_epoch=5, motor_map.map.epochs=500]
  step_ne: &step_ne [motor_map.mode=never_ending]
grid:
  case:
    none: []
    front_x1.25: [load.front_leg_mass_scale=1.25]
    front_x1.75: [load.front_leg_mass_scale=1.75]
    front_x2: [load.front_leg_mass_scale=2.0]
    front_x3: [load.front_leg_mass_scale=3.0]
    rear_x1.5: [load.rear_leg_mass_scale=1.5]
    fr_leg_x3: ["load.leg_mass_scale=[3.0, 1.0, 1.0, 1.0]"]
    payload_2kg_front: [load.payload_kg=2.0, "load.payload_pos_m=[0.10, 0.0, 0.06]"]
    payload_3kg_rear_left: [load.payload_kg=3.0, "load.payload_pos_m=[-0.05, 0.04, 0.06]"]
    payload_4.5kg_front_right: [load.payload_kg=4.5, "load.payload_pos_m=[0.05, -0.05, 0.06]"]
  setting:
    in_place: []
    walk_1mps: [locomotion.command.vx_mps=1.0]
points:
  - {name: mpc, seeds: [1], set: [*off]}
  # the pitch map as this project applies its forces, and as the paper does
  - {name: pitch_map, set: [motor_map.axes=pitch]}
  - {name: pitch_map_raw, set: [motor_map.axes=pitch, *raw]}
  # the pitch map and the attitude map in the recommended never-ending setting (the
  # profile never_ending)
  - {name: pitch_map_never_ending, set: [motor_map.axes=pitch, profile=never_ending]}
  - {name: attitude_map_never_ending, set: [*att, profile=never_ending]}
  # the attitude map with the paper's credit, then named alternatives, each adding one
  - {name: attitude_map, set: [*att]}
  - {name: attitude_map_scaled, set: [*scaled]}
  - {name: attitude_map_phased, set: [*scaled, motor_map.map.phase_bins=26]}
  - {name: attitude_map_25hz, set: [*hold]}
  - {name: attitude_map_roll_torque, set: [*hold, motor_map.output=roll_torque]}
  # the structure: one map over four inputs against a roll map and a pitch map, in place
  # on the lateral loads
  - {name: structure_joint, grid: {case: [payload_3kg_rear_left, payload_4.5kg_front_right], setting: [in_place]},
     set: [*att, motor_map.structure=joint, motor_map.mirror_symmetric=false]}
  # the payload step (3 kg on at 10 s, off at 25 s, walking at 0.8 m/s)
  - {name: step_mpc, scenario: ../loads/payload_step_walk.yaml, grid: false, seeds: [1], set: [*off]}
  - {name: step_attitude_pi, scenario: ../loads/payload_step_walk.yaml, grid: false, seeds: [1],
     set: [*off, attitude_pi.enabled=true]}
  - {name: step_pitch_map, scenario: ../loads/payload_step_walk.yaml, grid: false,
     set: [*step_ne, motor_map.axes=pitch, "motor_map.load_file={point:pitch_map@case=none,setting=walk_1mps}/map.bin"]}
  - {name: step_pitch_map_raw, scenario: ../loads/payload_step_walk.yaml, grid: false,
     set: [*step_ne, motor_map.axes=pitch, *raw,
           "motor_map.load_file={point:pitch_map_raw@case=none,setting=walk_1mps}/map.bin"]}
  - {name: step_attitude_map, scenario: ../loads/payload_step_walk.yaml, grid: false,
     set: [*step_ne, *att, "motor_map.load_file={point:attitude_map@case=none,setting=walk_1mps}/map.bin"]}
  - {name: step_attitude_map_scaled, scenario: ../loads/payload_step_walk.yaml, grid: false,
     set: [*step_ne, *scaled, "motor_map.load_file={point:attitude_map_scaled@case=none,setting=walk_1mps}/map.bin"]}
  - {name: step_attitude_map_phased, scenario: ../loads/payload_step_walk.yaml, grid: false,
     set: [*step_ne, *scaled, motor_map.map.phase_bins=26,
           "motor_map.load_file={point:attitude_map_phased@case=none,setting=walk_1mps}/map.bin"]}
  - {name: step_attitude_map_25hz, scenario: ../loads/payload_step_walk.yaml, grid: false,
     set: [*step_ne, *hold, "motor_map.load_file={point:attitude_map_25hz@case=none,setting=walk_1mps}/map.bin"]}
  - {name: step_attitude_map_roll_torque, scenario: ../loads/payload_step_walk.yaml, grid: false,
     set: [*step_ne, *hold, motor_map.output=roll_torque,
           "motor_map.load_file={point:attitude_map_roll_torque@case=none,setting=walk_1mps}/map.bin"]}
  - {name: step_attitude_map_and_pi, scenario: ../loads/payload_step_walk.yaml, grid: false,
     set: [*step_ne, *att, attitude_pi.enabled=true,
           "motor_map.load_file={point:attitude_map@case=none,setting=walk_1mps}/map.bin"]}
table: [steady.mean_pitch_deg, steady.mean_roll_deg, steady.rms_attitude_deg, steady.ripple_roll_deg]
table_absolute: true

# The tables of docs/RESULTS.md ("Load grid"; its caption and its targets are
# scripts/results.py's) (scripts/sweeplib/tables.py).
tables:
  - name: load_grid
    across: {axis: setting, section: "### {label}", labels: {in_place: in_place, walk_1mps: walk_1mps}}
    rows:
      - {label: "none", point: mpc, where: {case: "none"}}
      - {label: "front_x1.25", point: mpc, where: {case: "front_x1.25"}}
      - {label: "front_x1.75", point: mpc, where: {case: "front_x1.75"}}
      - {label: "front_x2", point: mpc, where: {case: "front_x2"}}
      - {label: "front_x3", point: mpc, where: {case: "front_x3"}}
      - {label: "rear_x1.5", point: mpc, where: {case: "rear_x1.5"}}
      - {label: "fr_leg_x3", point: mpc, where: {case: "fr_leg_x3"}}
      - {label: "payload_2kg_front", point: mpc, where: {case: "payload_2kg_front"}}
      - {label: "payload_3kg_rear_left", point: mpc, where: {case: "payload_3kg_rear_left"}}
      - {label: "payload_4.5kg_front_right", point: mpc, where: {case: "payload_4.5kg_front_right"}}
    columns:
      - {head: case, value: label}
      - {head: "MPC-WBIC: pitch / roll, RMS att.", point: mpc, value: template, text: "{p} / {r}, {rms}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}}}
      - {head: "pitch_map: pitch / roll, RMS att., falls", point: pitch_map, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
      - {head: "pitch_map_raw: pitch / roll, RMS att., falls", point: pitch_map_raw, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
      - {head: "attitude_map: pitch / roll, RMS att., falls", point: attitude_map, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
      - {head: "attitude_map_scaled: pitch / roll, RMS att., falls", point: attitude_map_scaled, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
      - {head: "attitude_map_phased: pitch / roll, RMS att., falls", point: attitude_map_phased, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
      - {head: "attitude_map_25hz: pitch / roll, RMS att., falls", point: attitude_map_25hz, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
      - {head: "attitude_map_roll_torque: pitch / roll, RMS att., falls", point: attitude_map_roll_torque, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
      - {head: "pitch_map_never_ending: pitch / roll, RMS att., falls", point: pitch_map_never_ending, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
      - {head: "attitude_map_never_ending: pitch / roll, RMS att., falls", point: attitude_map_never_ending, value: template, text: "{p} / {r}, {rms}, {fell}",
         parts: {p: {value: abs, spread: false, metric: steady.mean_pitch_deg}, r: {value: abs, spread: false, metric: steady.mean_roll_deg},
                 rms: {value: abs, spread: false, metric: steady.rms_attitude_deg}, fell: {value: fell}}}
  - name: load_grid.structure
    title: "The attitude map's structure"
    level: 3
    caption: "In place: one map over (pitch, pitch rate, roll, roll rate) against a pitch map and a roll map
      whose forces add (`attitude_map`)."
    rows:
      - {label: "payload_3kg_rear_left", structure: split, point: attitude_map, where: {case: "payload_3kg_rear_left", setting: in_place}}
      - {label: "payload_3kg_rear_left", structure: joint, point: structure_joint, where: {case: "payload_3kg_rear_left", setting: in_place}}
      - {label: "payload_4.5kg_front_right", structure: split, point: attitude_map, where: {case: "payload_4.5kg_front_right", setting: in_place}}
      - {label: "payload_4.5kg_front_right", structure: joint, point: structure_joint, where: {case: "payload_4.5kg_front_right", setting: in_place}}
    columns:
      - {head: case, value: label}
      - {head: structure, value: text, of: structure}
      - {group: attitude}
      - {head: falls, value: fell}
  - name: load_grid.steps
    title: "The payload step while walking"
    level: 3
    caption: "`experiments/loads/payload_step_walk.yaml`; each map starts from the one it learned on the
      unloaded robot at 1 m/s and keeps learning. Peak |pitch| / |roll| after each event, deg; settle: until
      the stride-averaged pitch and roll stay within 0.5 deg for 2 s (median over seeds)."
    rows:
      - {label: mpc, point: step_mpc}
      - {label: attitude_pi, point: step_attitude_pi}
      - {label: pitch_map, point: step_pitch_map}
      - {label: pitch_map_raw, point: step_pitch_map_raw}
      - {label: attitude_map, point: step_attitude_map}
      - {label: attitude_map_scaled, point: step_attitude_map_scaled}
      - {label: attitude_map_phased, point: step_attitude_map_phased}
      - {label: attitude_map_25hz, point: step_attitude_map_25hz}
      - {label: attitude_map_roll_torque, point: step_attitude_map_roll_torque}
      - {label: attitude_map_and_pi, point: step_attitude_map_and_pi}
    columns:
      - {head: method, value: label}
      - {head: "attach: peak, settle", value: template, text: "{p} / {r}, {settle}",
         parts: {p: {value: stats, spread: false, metric: load_events.0.peak_abs_pitch_deg},
                 r: {value: stats, spread: false, metric: load_events.0.peak_abs_roll_deg}, settle: {value: settled, event: 0}}}
      - {head: "removal: peak, settle", value: template, text: "{p} / {r}, {settle}",
         parts: {p: {value: stats, spread: false, metric: load_events.1.peak_abs_pitch_deg},
                 r: {value: stats, spread: false, metric: load_events.1.peak_abs_roll_deg}, settle: {value: settled, event: 1}}}
      - {head: falls, value: fell}
