# The recommended never-ending setting: the tuned profile with a map that keeps learning
# for as long as it runs, so that it follows a load that changes. Plasticity that rises
# with the error: exploration scaled to it (a map that holds the attitude stops shaking
# the robot; a new load's error brings it back at full amplitude), at 16 N, antithetic
# (every second draw the negative of the one before, so that it has no slow part to sway
# the robot with), whose gain never falls below 1, with the neighbourhood's floor at 8
# cells and the output rate's at 0.5; and the stance projection without lateral forces, so
# that the pitch map's forces cancel their roll without swaying the robot. Each choice is a row of the adaptation
# study's ablation (docs/RESULTS.md, "Adaptation").
profile: tuned
motor_map:
  mode: never_ending
  stance_projection: own_axis_sagittal
  map:
    alpha: [16, 0, 16]
    antithetic: true
    explore_ref_reward: 1
    floor_gain: 1.0
    floor_radius: 8
    floor_eta_out: 0.5
