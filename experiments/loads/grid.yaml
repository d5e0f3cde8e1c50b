# The public load grid: every case in place and at 1 m/s, under MPC-WBIC alone, the
# pitch-only motor map and the roll-and-pitch (attitude) motor map, 10 seeds where a method
# learns; then the payload step while walking, with each map starting from the one it
# learned on the unloaded robot at 1 m/s. Run by scripts/load_grid.py; each entry of
# `cases` is the scenario's `load` section; legs are in the order FR, FL, HR, HL.
base: learn_grid.yaml
seeds: 10
cases:
  none: {}
  front_x1.25: {front_leg_mass_scale: 1.25}
  front_x1.75: {front_leg_mass_scale: 1.75}
  front_x2: {front_leg_mass_scale: 2.0}
  front_x3: {front_leg_mass_scale: 3.0}
  rear_x1.5: {rear_leg_mass_scale: 1.5}
  fr_leg_x3: {leg_mass_scale: [3.0, 1.0, 1.0, 1.0]}
  payload_2kg_front: {payload_kg: 2.0, payload_pos_m: [0.10, 0.0, 0.06]}
  payload_3kg_rear_left: {payload_kg: 3.0, payload_pos_m: [-0.05, 0.04, 0.06]}
  payload_4.5kg_front_right: {payload_kg: 4.5, payload_pos_m: [0.05, -0.05, 0.06]}
settings:
  in_place: []
  walk_1mps: [locomotion.command.vx_mps=1.0]
methods:
  mpc: {set: [motor_map.mode=off], learns: false}
  pitch_map: {set: [motor_map.axes=pitch], learns: true}
  attitude_map: {set: [motor_map.axes=roll_pitch], learns: true}
  # exploration that shrinks with the error (motor_map.map.explore_ref_reward)
  attitude_map_scaled: {set: [motor_map.axes=roll_pitch, motor_map.map.explore_ref_reward=1], learns: true}
  # and the phase credit: each reward change less its gait phase's running mean
  # (motor_map.map.phase_bins, one bin per 10 ms of the 0.26 s trot)
  attitude_map_phased: {set: [motor_map.axes=roll_pitch, motor_map.map.explore_ref_reward=1,
                              motor_map.map.phase_bins=26], learns: true}
  # and each action held 40 ms: learning at 25 Hz, with its schedule over the same 100 s
  # (500 epochs of 5 iterations) and 13 phase bins, one per place an update falls in the trot
  attitude_map_25hz: {set: [motor_map.axes=roll_pitch, motor_map.map.explore_ref_reward=1,
                            motor_map.map.phase_bins=13, motor_map.learn_period_s=0.04,
                            motor_map.map.iterations_per_epoch=5, motor_map.map.epochs=500],
                      learns: true}
  # and the roll map's output one torque about the body's x axis, applied as vertical
  # forces, rather than 12 forces (motor_map.output, explored at motor_map.torque_alpha_nm)
  attitude_map_roll_torque: {set: [motor_map.axes=roll_pitch, motor_map.map.explore_ref_reward=1,
                                   motor_map.map.phase_bins=13, motor_map.learn_period_s=0.04,
                                   motor_map.map.iterations_per_epoch=5, motor_map.map.epochs=500,
                                   motor_map.output=roll_torque],
                             learns: true}
# The step runs every method above, and these beside them; `map` names the method whose
# learned map a method starts from (its own by default).
step:
  scenario: payload_step_walk.yaml
  map_from: [none, walk_1mps]
  set: [motor_map.mode=never_ending]
  methods:
    attitude_pi: {set: [motor_map.mode=off, attitude_pi.enabled=true], learns: false}
    attitude_map_and_pi: {set: [motor_map.axes=roll_pitch, attitude_pi.enabled=true], learns: true,
                          map: attitude_map}
# The structure of the attitude map, by measurement: one map over four inputs, or a roll
# map and a pitch map whose forces add; in place, on the cases with a lateral load.
structures:
  cases: [payload_3kg_rear_left, payload_4.5kg_front_right]
  setting: in_place
  methods:
    split: [motor_map.axes=roll_pitch, motor_map.structure=split]
    joint: [motor_map.axes=roll_pitch, motor_map.structure=joint, motor_map.mirror_symmetric=false]
