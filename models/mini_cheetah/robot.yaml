# The Mini Cheetah, for the controller: what its MJCF cannot say.
name: mini_cheetah
mjcf: mini_cheetah.xml
torso_body: body
root_joint: root
leg_names: [FR, FL, HR, HL]
joint_names: [abad, hip, knee]
stand_q_rad: [0.0, -0.8, 1.6]   # MIT's stand posture
body_height_m: 0.29             # MIT's trotting height
# MIT's MPC models the robot as one rigid body of 9 kg with this inertia (not the CAD
# torso's); the whole-body values from the MJCF would be 8.912 kg and about
# diag(0.075, 0.256, 0.299) kg m^2 (`cheetah-mmc info` prints them)
mpc_mass_kg: 9.0
mpc_inertia_kg_m2: [0.07, 0.26, 0.242]
