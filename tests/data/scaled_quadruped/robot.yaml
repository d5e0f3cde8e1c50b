# The test quadruped with the Mini Cheetah's numbers scaled to it: a scaled robot for the
# tests that need one without the published models.
name: test_quadruped
mjcf: ../../../models/test_quadruped/test_quadruped.xml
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
scale_from: ../../../models/mini_cheetah/robot.yaml
