#include "common/clock.h"

#include <cmath>
#include <sstream>

#include "common/config.h"

namespace mmc {

Rate::Rate(const std::string& name, double period_s, double step_s) {
  const double ratio = period_s / step_s;
  const double n = std::round(ratio);
  if (!(n >= 1) || std::abs(ratio - n) > 1e-9 * n) {
    std::ostringstream s;
    s << name << ": period " << period_s << " s is not a whole multiple of the physics step "
      << step_s << " s";
    throw ConfigError(s.str());
  }
  period_ticks_ = static_cast<std::int64_t>(n);
}

Clock::Clock(double step_s) : step_s_(step_s) {
  CheckValue("clock", "physics_dt_s", step_s, Range{1e-6, 1.0});
}

}  // namespace mmc
