# Cheetah-Software's side in cheetah-mmc: the hook that puts a compensator stack behind
# MMC_Controller, the Controller that steps MIT's stack through its bridge, and the plant
# engine that steps MIT's simulator dynamics through the plant bridge.
set(mmc_mit_sources stack_hook.cc mit_backend.cc conventions.cc)
if(MMC_HAVE_CHEETAH_SOFTWARE)
  list(APPEND mmc_mit_sources mit_locomotion.cc mit_engine.cc)
else()
  list(APPEND mmc_mit_sources mit_unavailable.cc)
endif()
add_library(mmc_mit ${mmc_mit_sources})
mmc_layer(mmc_mit mit)
target_include_directories(mmc_mit PUBLIC ${PROJECT_SOURCE_DIR}/cheetah-software/MMC_Controller)
target_link_libraries(mmc_mit PUBLIC mmc_sim mmc_control mmc_model mmc_common)
if(MMC_HAVE_CHEETAH_SOFTWARE)
  target_link_libraries(mmc_mit PRIVATE mmc_cheetah_bridge mmc_cheetah_plant mmc_cheetah_host)
  target_compile_definitions(mmc_mit PRIVATE MMC_CHEETAH_CONFIG_DIR="${MMC_CHEETAH_TREE}/config")
endif()
