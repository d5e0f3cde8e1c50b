# The Mini Cheetah, for the controller: what its MJCF cannot say.
name: mini_cheetah
mjcf: mini_cheetah.xml
torso_body: body
root_joint: root
leg_names: [FR, FL, HR, HL]
joint_names: [abad, hip, knee]
foot_sites: ["{leg}_foot"]
touch_sensors: ["{leg}_touch"]
stand_q_rad: [0.0, -0.8, 1.6]   # MIT's stand posture
body_height_m: 0.29             # MIT's trotting height
folded_q_rad: [0.0, -1.4, 2.7]  # lying on its belly, legs folded, where a stand-up starts
folded_height_m: 0.11
# The published motors: gear ratios 6, 6 and 9.33, torque constant, winding resistance
# and a 24 V battery (docs/MODEL.md); the torque caps are the MJCF's ctrlrange.
motor:
  model: bldc
  gear_ratio: [6.0, 6.0, 9.33]
  kt: 0.05
  resistance_ohm: 0.173
  battery_v: 24.0
# MIT's MPC models the robot as one rigid body of 9 kg with this inertia (not the CAD
# torso's); the whole-body values from the MJCF would be 8.912 kg and about
# diag(0.075, 0.256, 0.299) kg m^2 (`cheetah-mmc info` prints them)
mpc_mass_kg: 9.0
mpc_inertia_kg_m2: [0.07, 0.26, 0.242]
