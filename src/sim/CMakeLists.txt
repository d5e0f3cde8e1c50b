add_library(mmc_sim actuator.cc plant.cc scheduler.cc csv_log.cc)
target_link_libraries(mmc_sim PUBLIC mmc_model mmc_common)
