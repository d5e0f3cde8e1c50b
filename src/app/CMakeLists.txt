add_executable(cheetah-mmc main.cc)
target_link_libraries(cheetah-mmc PRIVATE mmc_experiment CLI11::CLI11)
