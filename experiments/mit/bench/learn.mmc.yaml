__collection-name__: mmc-parameters

# mmc_ctrl's map for the bench's first half: it learns (the paper's 100 Hz rule, with
# the stance projection) from a fresh map
mmc_enable                 : 1
mmc_mode                   : 1
mmc_recommended            : 1
mmc_output_filter_cycles   : 1
mmc_seed                   : 1
mmc_load_map               : 0
mmc_save_period_s          : 10
mmc_max_force_n            : 60
mmc_max_force_rate_n_per_s : 20000
mmc_guard_deg              : 0
