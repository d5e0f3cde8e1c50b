# The paper's method as written (docs/METHOD.md, "Two profiles"): 12 independent force
# outputs applied as they are, exploration amplitudes (1, 1, 5) N per leg, the winner
# searched in raw units (deg, deg/s), and MIT's MPC weights. Everything not named here is
# shared with `tuned`.
locomotion:
  mpc:
    weights: [0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1]
    alpha: 4.0e-5
motor_map:
  mirror_symmetric: false
  stance_projection: none
  stance_net_force: free
  output_filter_cycles: 0
  map:
    alpha: [1, 1, 5]
    input_scale: [1, 1]
