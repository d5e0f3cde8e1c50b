# Why an unloaded trot leaned nose-down with speed: each candidate cause switched on its
# own (docs/WALKING.md). experiments/walk_1mps.yaml, unloaded, 12 s, the last 8 s
# measured; every run is deterministic. The fixes at five speeds; the other candidates at
# 1 m/s on the stack before and after the fix. scripts/results.py writes the tables.
name: walking
seeds: [1]
scenario: ../walk_1mps.yaml
defs:
  old: &old [locomotion.mpc.lever_arms=held, locomotion.leg.stance_damping=zero]
grid:
  locomotion.command.vx_mps: [0.0, 0.5, 1.0, 1.5, 2.0]
  stack:
    before: [*old]
    after: []
points:
  # the two causes found, separately and together (after: the default stack)
  - {name: fix_both_off, grid: {locomotion.command.vx_mps: [0.0, 0.5, 1.0, 1.5, 2.0], stack: [before]}}
  - {name: fix_damping_only, grid: {stack: [after]}, set: [locomotion.mpc.lever_arms=held]}
  - {name: fix_arms_only, grid: {stack: [after]}, set: [locomotion.leg.stance_damping=zero]}
  - {name: fix_no_damping_held_arms, grid: {stack: [after]},
     set: [locomotion.mpc.lever_arms=held, locomotion.leg.kd_stance_cartesian=0]}
  - {name: fix_both_on, grid: {stack: [after]}}
  - {name: fix_mpc_only, grid: {stack: [after]}, set: [locomotion.mode=mpc_only]}
  # other candidates, one at a time, at 1 m/s, before and after
  - {name: cand_none, grid: {locomotion.command.vx_mps: [1.0]}}
  - {name: cand_light_legs_known, grid: {locomotion.command.vx_mps: [1.0]},
     set: [load.front_leg_mass_scale=0.5, load.rear_leg_mass_scale=0.5, controller_knows_load=true]}
  - {name: cand_wbic_base_weight_x100, grid: {locomotion.command.vx_mps: [1.0]}, set: [locomotion.wbic.w_base=10]}
  - {name: cand_wbic_force_weight_div100, grid: {locomotion.command.vx_mps: [1.0]}, set: [locomotion.wbic.w_force=0.01]}
  - {name: cand_no_raibert_feedback, grid: {locomotion.command.vx_mps: [1.0]}, set: [locomotion.swing.k_v=0]}
  - {name: cand_footholds_under_hip, grid: {locomotion.command.vx_mps: [1.0]}, set: [locomotion.swing.hip_outward_m=0]}
  - {name: cand_swing_apex_0.10, grid: {locomotion.command.vx_mps: [1.0]}, set: [locomotion.swing.height_m=0.10]}
  - {name: cand_gait_period_0.40, grid: {locomotion.command.vx_mps: [1.0]}, set: [locomotion.gait_period_s=0.4]}
  - {name: cand_horizon_5, grid: {locomotion.command.vx_mps: [1.0]}, set: [locomotion.mpc.horizon=5]}
  - {name: cand_horizon_16, grid: {locomotion.command.vx_mps: [1.0]}, set: [locomotion.mpc.horizon=16]}
  - {name: cand_friction_2.0, grid: {locomotion.command.vx_mps: [1.0]}, set: [terrain.friction=2.0]}
  - {name: cand_ideal_motors, grid: {locomotion.command.vx_mps: [1.0]}, set: [actuator.enabled=false]}
  - {name: cand_mpc_weights_10, grid: {locomotion.command.vx_mps: [1.0]},
     set: ["locomotion.mpc.weights=[10,10,10,2,2,50,0,0,0.3,0.2,0.2,0.1]"]}
table: [steady.mean_pitch_deg, steady.mean_vx_mps, steady.mean_planned_my_B_nm, steady.mean_ground_my_B_nm]

# The tables of docs/WALKING.md (scripts/sweeplib/tables.py).
tables:
  - name: walking
    caption: "Mean pitch [deg, + nose-down] of the unloaded trot, last 8 s of 12 (mean vx [m/s]):"
    rows: &fixes
      - {label: "before: lever arms held, stance feet damped to zero velocity", point: fix_both_off}
      - {label: "stance feet damped to their expected velocity only", point: fix_damping_only}
      - {label: "predicted lever arms only", point: fix_arms_only}
      - {label: "no stance damping, lever arms held", point: fix_no_damping_held_arms}
      - {label: "after: predicted lever arms, damping to the expected velocity (default)", point: fix_both_on}
      - {label: "after, MPC-only mode (no WBIC)", point: fix_mpc_only}
    columns:
      - {head: controller, value: label}
      - {head: 0 m/s, where: {locomotion.command.vx_mps: 0.0}, value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, metric: steady.mean_pitch_deg}, vx: {value: stats, metric: steady.mean_vx_mps}}}
      - {head: 0.5 m/s, where: {locomotion.command.vx_mps: 0.5}, value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, metric: steady.mean_pitch_deg}, vx: {value: stats, metric: steady.mean_vx_mps}}}
      - {head: 1 m/s, where: {locomotion.command.vx_mps: 1.0}, value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, metric: steady.mean_pitch_deg}, vx: {value: stats, metric: steady.mean_vx_mps}}}
      - {head: 1.5 m/s, where: {locomotion.command.vx_mps: 1.5}, value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, metric: steady.mean_pitch_deg}, vx: {value: stats, metric: steady.mean_vx_mps}}}
      - {head: 2 m/s, where: {locomotion.command.vx_mps: 2.0}, value: template, if_fell: fell, text: "{pitch} ({vx})",
         parts: {pitch: {value: stats, metric: steady.mean_pitch_deg}, vx: {value: stats, metric: steady.mean_vx_mps}}}
  - name: walking.moments
    caption: "The MPC's planned pitch moment about its COM and the ground's actual moment about the robot's
      COM [N m, in B, mean], at 1 m/s:"
    where: {locomotion.command.vx_mps: 1.0}
    rows: *fixes
    columns:
      - {head: controller, value: label}
      - {head: planned, value: stats, metric: steady.mean_planned_my_B_nm}
      - {head: actual, value: stats, metric: steady.mean_ground_my_B_nm}
      - {head: "mean pitch [deg]", value: stats, metric: steady.mean_pitch_deg}
  - name: walking.candidates
    caption: "Other candidates, one at a time at 1 m/s: mean pitch [deg] on the stack before and after the
      fix:"
    where: {locomotion.command.vx_mps: 1.0}
    rows:
      - {label: "none", point: cand_none}
      - {label: "light legs known", point: cand_light_legs_known}
      - {label: "wbic base weight x100", point: cand_wbic_base_weight_x100}
      - {label: "wbic force weight div100", point: cand_wbic_force_weight_div100}
      - {label: "no raibert feedback", point: cand_no_raibert_feedback}
      - {label: "footholds under hip", point: cand_footholds_under_hip}
      - {label: "swing apex 0.10", point: cand_swing_apex_0.10}
      - {label: "gait period 0.40", point: cand_gait_period_0.40}
      - {label: "horizon 5", point: cand_horizon_5}
      - {label: "horizon 16", point: cand_horizon_16}
      - {label: "friction 2.0", point: cand_friction_2.0}
      - {label: "ideal motors", point: cand_ideal_motors}
      - {label: "mpc weights 10", point: cand_mpc_weights_10}
    columns:
      - {head: candidate, value: label}
      - {head: before, value: stats, metric: steady.mean_pitch_deg, where: {stack: before}, if_fell: fell}
      - {head: after, value: stats, metric: steady.mean_pitch_deg, where: {stack: after}, if_fell: fell}
