add_library(mmc_common config.cc rotation.cc)
target_include_directories(mmc_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mmc_common PUBLIC Eigen3::Eigen yaml-cpp)
