#include <cmath>

#include "mit/mit_locomotion.h"

namespace mmc::mit {

double MitTrotPeriod(double controller_dt_s) {
  const double ticks_per_segment = std::floor(0.027 / controller_dt_s + 1e-9);
  return 10.0 * ticks_per_segment * controller_dt_s;
}

}  // namespace mmc::mit
