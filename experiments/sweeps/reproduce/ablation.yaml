# The ablation: from the paper profile, one deviation at a time, and from the tuned
# profile, one of its choices undone at a time. Each row learns its map, then tests it in
# place and at 1 m/s beside MPC-WBIC alone. The tests run at 2 ms physics with the map at
# 500 Hz (shorter runs, the same seeds), so that every row, the profiles' own included, is
# measured alike. The paper and tuned rows learn exactly as reproduce_paper's and
# reproduce_tuned's learning runs do, to the same maps. Part of scripts/reproduce.sh.
name: reproduce_ablation
seeds: 10
layout: "seed_{seed}/ablate_{row}/{point}"
defs:
  inplace: &inplace [log.metrics_start_s=5]
  walk: &walk [log.metrics_start_s=4]
  always_on: &always_on [motor_map.enabled=true, "motor_map.toggle_times_s=[]"]
  fast: &fast [plant.physics_dt_s=0.002, motor_map.deploy_period_s=0.002]
  map: &map ["motor_map.load_file={point:learn}/map.bin"]
grid:
  row:
    paper: [profile=paper]
    mirror: [profile=paper, motor_map.mirror_symmetric=true]
    alpha: [profile=paper, "motor_map.map.alpha=[2,0,10]"]
    scale: [profile=paper, "motor_map.map.input_scale=[1,10]"]
    mpc_weights: [profile=paper, "locomotion.mpc.weights=[3,3,10,2,2,50,0,0,0.3,0.2,0.2,0.1]",
                  locomotion.mpc.alpha=1e-5]
    projection: [profile=paper, motor_map.stance_projection=own_axis]
    filter: [profile=paper, motor_map.output_filter_cycles=1]
    linear: [profile=paper, motor_map.map.schedule=linear]
    epochs_980: {set: [profile=paper], points: {learn: [duration_s=100, log.metrics_start_s=80]}}
    tuned: [profile=tuned]
    tuned_no_mirror: [profile=tuned, motor_map.mirror_symmetric=false]
    tuned_alpha: [profile=tuned, "motor_map.map.alpha=[1,1,5]"]
    tuned_scale: [profile=tuned, "motor_map.map.input_scale=[1,1]"]
    tuned_mpc_weights: [profile=tuned, "locomotion.mpc.weights=[0.25,0.25,10,2,2,50,0,0,0.3,0.2,0.2,0.1]",
                        locomotion.mpc.alpha=4e-5]
    tuned_no_projection: [profile=tuned, motor_map.stance_projection=none]
    tuned_no_filter: [profile=tuned, motor_map.output_filter_cycles=0]
points:
  - {name: learn, scenario: ../../paper/learn_in_place.yaml}
  - {name: inplace_mpc, scenario: ../../paper/test_in_place.yaml, seeds: [1],
     set: [*fast, *inplace, motor_map.mode=off]}
  - {name: inplace_map, scenario: ../../paper/test_in_place.yaml, set: [*fast, *inplace, *map, *always_on]}
  - {name: walk_mpc, scenario: ../../paper/walk_1mps.yaml, seeds: [1], set: [*fast, *walk, motor_map.mode=off]}
  - {name: walk_map, scenario: ../../paper/walk_1mps.yaml, set: [*fast, *walk, *map, *always_on]}

# The table of docs/RESULTS.md (scripts/sweeplib/tables.py).
tables:
  - name: ablation
    title: "Ablation: from the paper profile one deviation at a time, and from the tuned one one choice undone
      at a time"
    caption: "Each row learns 1000 epochs in place (front legs x2) and is tested at 2 ms physics with the map
      at 500 Hz: per-seed |mean pitch|, MPC-WBIC alone -> with the map (cut); the RMS attitude error and the
      roll ripple with the map, deg; falls in the learning and test runs. Seeds: {seeds}."
    figures:
      seeds: {value: runs, point: learn, where: {row: paper}}
    rows:
      - {label: "paper profile (the method as written)", point: inplace_map, where: {row: paper}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "+ left/right mirrored forces", point: inplace_map, where: {row: mirror}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "+ exploration (2, 0, 10) N", point: inplace_map, where: {row: alpha}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "+ pitch rate weighed 1/10 in the winner search", point: inplace_map, where: {row: scale}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "+ MPC roll/pitch weights 3, alpha 1e-5", point: inplace_map, where: {row: mpc_weights}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "+ forces projected for the stance feet onto pitch", point: inplace_map, where: {row: projection}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "+ the deployed output smoothed over a gait cycle", point: inplace_map, where: {row: filter}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "+ linear instead of geometric schedules", point: inplace_map, where: {row: linear}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "+ 980 epochs (learning 98 s of the 100 s run)", point: inplace_map, where: {row: epochs_980}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "tuned profile (all of the first six)", point: inplace_map, where: {row: tuned}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "tuned, - mirroring (12 independent outputs)", point: inplace_map, where: {row: tuned_no_mirror}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "tuned, - exploration back to (1, 1, 5) N", point: inplace_map, where: {row: tuned_alpha}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "tuned, - winner search back to raw units", point: inplace_map, where: {row: tuned_scale}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "tuned, - MPC weights back to MIT's", point: inplace_map, where: {row: tuned_mpc_weights}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "tuned, - stance projection", point: inplace_map, where: {row: tuned_no_projection}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
      - {label: "tuned, - stride filter", point: inplace_map, where: {row: tuned_no_filter}, base: inplace_mpc, wb: walk_mpc, wm: walk_map}
    columns:
      - {head: row, value: label}
      - {head: "in place: pitch (cut)", value: template, text: "{b} -> {m} ({c})",
         parts: {b: {value: abs, spread: false, metric: steady.mean_pitch_deg, of: base},
                 m: {value: abs, spread: false, metric: steady.mean_pitch_deg},
                 c: {value: cut, metric: steady.mean_pitch_deg, base: base}}}
      - {head: "in place: RMS attitude, roll ripple", value: template, text: "{rms}, {ripple}",
         parts: {rms: {value: abs, spread: false, metric: steady.rms_attitude_deg},
                 ripple: {value: abs, spread: false, metric: steady.ripple_roll_deg}}}
      - {head: "1 m/s: pitch (cut)", value: template, text: "{b} -> {m} ({c})",
         parts: {b: {value: abs, spread: false, metric: steady.mean_pitch_deg, of: wb},
                 m: {value: abs, spread: false, metric: steady.mean_pitch_deg, of: wm},
                 c: {value: cut, metric: steady.mean_pitch_deg, base: wb, of: wm}}}
      - {head: "1 m/s: RMS attitude, roll ripple", value: template, text: "{rms}, {ripple}",
         parts: {rms: {value: abs, spread: false, metric: steady.rms_attitude_deg, of: wm},
                 ripple: {value: abs, spread: false, metric: steady.ripple_roll_deg, of: wm}}}
      - {head: falls, value: falls, point: [inplace_map, walk_map, learn]}
