add_library(mmc_control stand_up/stand_up.cc)
target_link_libraries(mmc_control PUBLIC mmc_model mmc_common)
