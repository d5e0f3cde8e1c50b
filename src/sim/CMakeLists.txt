add_library(mmc_sim actuator.cc mujoco_engine.cc plant.cc csv_log.cc)
mmc_layer(mmc_sim sim)
target_link_libraries(mmc_sim PUBLIC mmc_model mmc_common)
