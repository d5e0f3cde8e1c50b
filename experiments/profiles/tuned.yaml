# This project's choices where they differ from the paper's (docs/METHOD.md, "Two
# profiles"; each one's effect is a row of the ablation table in docs/RESULTS.md): left
# and right forces mirrored (the sagittal plane only), exploration (2, 0, 10) N, the pitch
# rate weighed 1/10 in the winner search, stiffer MPC roll/pitch weights, and each map's
# forces projected for the stance feet onto its own axis, with the deployed output
# smoothed over a gait cycle (docs/ROCKING.md).
locomotion:
  mpc:
    weights: [3, 3, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1]
    alpha: 1.0e-5
motor_map:
  mirror_symmetric: true
  stance_projection: own_axis
  output_filter_cycles: 1
  map:
    alpha: [2, 0, 10]
    input_scale: [1, 10]
