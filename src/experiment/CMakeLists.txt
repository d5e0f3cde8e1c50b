add_library(mmc_experiment scenario.cc robot_scaling.cc robot_report.cc closed_loop.cc runner.cc signals.cc)
mmc_layer(mmc_experiment experiment)
target_link_libraries(mmc_experiment PUBLIC mmc_sim mmc_plants mmc_backends mmc_compensators mmc_control mmc_model mmc_common
                      nlohmann_json::nlohmann_json)
