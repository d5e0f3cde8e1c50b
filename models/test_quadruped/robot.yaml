# The second quadruped, for the controller. No MPC body is given: the MPC takes the
# whole robot's mass and its inertia at the stand pose from the MJCF.
name: test_quadruped
mjcf: test_quadruped.xml
torso_body: trunk
root_joint: floating
leg_names: [rf, lf, rh, lh]
joint_names: [hx, hy, kn]
stand_q_rad: [0.0, 0.75, -1.5]
body_height_m: 0.35
