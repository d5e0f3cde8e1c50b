# This project's choices where they differ from the paper's (docs/METHOD.md, "Two
# profiles"; each one's effect is a row of the ablation table in docs/RESULTS.md): left
# and right forces mirrored (the sagittal plane only), exploration (2, 0, 10) N, the pitch
# rate weighed 1/10 in the winner search, and stiffer MPC roll/pitch weights.
locomotion:
  mpc:
    weights: [3, 3, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1]
    alpha: 1.0e-5
motor_map:
  mirror_symmetric: true
  map:
    alpha: [2, 0, 10]
    input_scale: [1, 10]
