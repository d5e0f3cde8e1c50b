# The second quadruped, for the controller. No MPC body is given: the MPC takes the
# whole robot's mass and its inertia at the stand pose from the MJCF. It carries the Mini
# Cheetah's motors.
name: test_quadruped
mjcf: test_quadruped.xml
torso_body: trunk
root_joint: floating
leg_names: [rf, lf, rh, lh]
joint_names: [hx, hy, kn]
foot_sites: ["{leg}_foot"]
touch_sensors: ["{leg}_touch"]
stand_q_rad: [0.0, 0.75, -1.5]
body_height_m: 0.35
motor:
  model: bldc
  gear_ratio: [6.0, 6.0, 9.33]
  kt: 0.05
  resistance_ohm: 0.173
  battery_v: 24.0
