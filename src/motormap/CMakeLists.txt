# Robot-agnostic: Eigen and common/ only.
add_library(mmc_motormap motor_map.cc motor_map_file.cc)
mmc_layer(mmc_motormap motormap)
target_link_libraries(mmc_motormap PUBLIC mmc_common Eigen3::Eigen)
# lets the winner search's min-reduction vectorise; no OpenMP runtime is linked
target_compile_options(mmc_motormap PRIVATE -fopenmp-simd)
