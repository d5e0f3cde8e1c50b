__collection-name__: mmc-parameters

# 1: the map may act (the gamepad's B switches it off at once, A back on); 0: never
mmc_enable                 : 1
# 1 learn, 2 deploy (a static lookup), 3 never-ending learning
mmc_mode                   : 1
# 1: the stance projection; 0: the paper's rule
mmc_recommended            : 1
# the deployed map's output low-passed over this many gait cycles (0: none, the paper's).
# A map learned as here deploys better with it; one learned in the never-ending setting
# rocks MIT's robot with it and does better without (docs/MIT_BACKEND.md)
mmc_output_filter_cycles   : 1
mmc_seed                   : 1
# 1: start from the map file (mmc_ctrl --map FILE; default config/mmc-map.bin)
mmc_load_map               : 0
# while learning, save the map to the map file this often, s, and when mmc_ctrl stops (0: only then)
mmc_save_period_s          : 30
# the safety stage, per leg: |f| <= 60 N, |df/dt| <= 20000 N/s
mmc_max_force_n            : 60
mmc_max_force_rate_n_per_s : 20000
# the map held off for 2 s when |roll| or |pitch| passes this, deg, a learning map then
# fresh again (0: none, the paper's; 10 beside MIT's controller in docs/MIT_BACKEND.md)
mmc_guard_deg              : 0
