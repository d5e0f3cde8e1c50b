__collection-name__: mmc-parameters

# mmc_ctrl's map for the bench's second half: the learned map (--map) as a static lookup
# at the controller's 500 Hz tick, its output low-passed over one gait cycle
mmc_enable                 : 1
mmc_mode                   : 2
mmc_recommended            : 1
mmc_output_filter_cycles   : 1
mmc_seed                   : 1
mmc_load_map               : 1
mmc_save_period_s          : 0
mmc_max_force_n            : 60
mmc_max_force_rate_n_per_s : 20000
mmc_guard_deg              : 0
