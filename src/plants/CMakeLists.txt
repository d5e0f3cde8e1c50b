# One folder per plant engine, each holding its entry; registry.h lists them. A new folder
# is picked up as it is.
file(GLOB_RECURSE mmc_plant_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mmc_plants ${mmc_plant_sources})
mmc_layer(mmc_plants plants)
target_link_libraries(mmc_plants PUBLIC mmc_mit mmc_sim mmc_model mmc_common)
