// MMC_Controller's own parameters, in Cheetah-Software's parameter format (the collection
// "mmc-parameters", config/mmc-ctrl-parameters.yaml). MIT's user parameters stay in
// MIT's file, untouched.
#pragma once

#include "ControlParameters/ControlParameters.h"

class MMC_Parameters : public ControlParameters {
 public:
  MMC_Parameters()
      : ControlParameters("mmc-parameters"),
        INIT_PARAMETER(mmc_enable),
        INIT_PARAMETER(mmc_mode),
        INIT_PARAMETER(mmc_recommended),
        INIT_PARAMETER(mmc_output_filter_cycles),
        INIT_PARAMETER(mmc_seed),
        INIT_PARAMETER(mmc_load_map),
        INIT_PARAMETER(mmc_save_period_s),
        INIT_PARAMETER(mmc_max_force_n),
        INIT_PARAMETER(mmc_max_force_rate_n_per_s),
        INIT_PARAMETER(mmc_guard_deg) {}

  // 1: the map may act; 0: it never does. The gamepad's B turns it off at once, A back on.
  DECLARE_PARAMETER(double, mmc_enable);
  // 1 learn, 2 deploy (a static lookup), 3 never-ending learning
  DECLARE_PARAMETER(double, mmc_mode);
  // 1: the stance projection; 0: the paper's rule
  DECLARE_PARAMETER(double, mmc_recommended);
  // the deployed map's output low-passed with this time constant, gait cycles (0: none,
  // the paper's)
  DECLARE_PARAMETER(double, mmc_output_filter_cycles);
  DECLARE_PARAMETER(double, mmc_seed);
  // 1: start from the map file (mmc_ctrl's --map); 0: a fresh map
  DECLARE_PARAMETER(double, mmc_load_map);
  // while learning, how often the map is saved to the map file, s (0: only when it stops)
  DECLARE_PARAMETER(double, mmc_save_period_s);
  // the safety stage on the applied force of each leg: its norm, N, and its rate, N/s
  DECLARE_PARAMETER(double, mmc_max_force_n);
  DECLARE_PARAMETER(double, mmc_max_force_rate_n_per_s);
  // the map held off for 2 s when |roll| or |pitch| passes this, deg; a learning map then
  // starts again from where it began (0: no guard, the paper's)
  DECLARE_PARAMETER(double, mmc_guard_deg);
};
