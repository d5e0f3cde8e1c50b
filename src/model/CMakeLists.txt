add_library(mmc_model scene.cc mjcf_document.cc mjcf_mujoco3.cc robot_index.cc robot_feet.cc robot_description.cc robot_build.cc load.cc)
mmc_layer(mmc_model model)
find_package(tinyxml2 REQUIRED)
target_link_libraries(mmc_model PUBLIC mmc_common mmc_mujoco tinyxml2::tinyxml2)
