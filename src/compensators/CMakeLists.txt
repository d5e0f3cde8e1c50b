# One folder per compensator, each with its control-side Compensator and its
# experiment-side Plugin; registry.h lists them. A new folder is picked up as it is.
file(GLOB_RECURSE mmc_compensator_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mmc_compensators ${mmc_compensator_sources})
mmc_layer(mmc_compensators compensators)
target_link_libraries(mmc_compensators PUBLIC mmc_control mmc_motormap mmc_model mmc_common
                      nlohmann_json::nlohmann_json)
