add_library(mmc_model scene.cc robot_index.cc kinematics.cc load.cc)
target_link_libraries(mmc_model PUBLIC mmc_common mmc_mujoco)
