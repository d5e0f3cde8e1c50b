# One folder per locomotion backend, each holding its entry; registry.h lists them. A new
# folder is picked up as it is.
file(GLOB_RECURSE mmc_backend_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(mmc_backends ${mmc_backend_sources})
mmc_layer(mmc_backends backends)
target_link_libraries(mmc_backends PUBLIC mmc_mit mmc_control mmc_model mmc_common)
