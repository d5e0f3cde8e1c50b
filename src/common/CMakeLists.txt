add_library(mmc_common atomic_file.cc clock.cc config.cc resources.cc rotation.cc)
mmc_layer(mmc_common common)
target_link_libraries(mmc_common PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
