# The attitude map's never-ending plasticity, varied: A the exploration scaled to the error
# (R_x = 1) with the default floors; B a lower exploration-gain floor; C lower output-rate
# and radius floors; D exploration scaled harder (R_x = 4). In place, 100 s of learning
# from a fresh map, 3 seeds. None of them brings the residual under 0.3 deg on every case.
name: attitude_floors
scenario: ../loads/learn_grid.yaml
seeds: 3
set: [motor_map.axes=roll_pitch, motor_map.map.explore_ref_reward=1]
grid:
  case:
    none: []
    front_x2: [load.front_leg_mass_scale=2]
    fr_leg_x3: ["load.leg_mass_scale=[3,1,1,1]"]
    payload_3kg_rear_left: [load.payload_kg=3, "load.payload_pos_m=[-0.05,0.04,0.06]"]
  variant:
    A: []
    B: [motor_map.map.floor_gain=0.2]
    C: [motor_map.map.floor_eta_out=0.05, motor_map.map.floor_radius=1]
    D: [motor_map.map.explore_ref_reward=4]
table: [steady.mean_pitch_deg, steady.mean_roll_deg]
