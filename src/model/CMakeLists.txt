add_library(mmc_model scene.cc robot_index.cc robot_description.cc load.cc)
mmc_layer(mmc_model model)
target_link_libraries(mmc_model PUBLIC mmc_common mmc_mujoco)
