#include "sim/scheduler.h"

#include <cmath>
#include <sstream>

#include "common/config.h"

namespace mmc::sim {

MultiRateLoop::MultiRateLoop(double physics_dt_s) : dt_s_(physics_dt_s) {
  CheckValue("scheduler", "physics_dt_s", physics_dt_s, Range{1e-6, 1.0});
}

void MultiRateLoop::AddTask(std::string name, double period_s, Task task) {
  const double ratio = period_s / dt_s_;
  const double n = std::round(ratio);
  if (!(n >= 1) || std::abs(ratio - n) > 1e-9 * n) {
    std::ostringstream s;
    s << "task '" << name << "': period " << period_s
      << " s is not a whole multiple of the physics step " << dt_s_ << " s";
    throw ConfigError(s.str());
  }
  entries_.push_back({std::move(name), static_cast<std::int64_t>(n), std::move(task)});
}

void MultiRateLoop::RunDue() {
  const double t = time_s();
  for (Entry& e : entries_) {
    if (tick_ % e.period_ticks == 0) e.task(t);
  }
  ++tick_;
}

}  // namespace mmc::sim
