// The multi-rate clock. Components declare a period; the loop calls each one on the
// physics ticks where it is due, in the order they were added. No component counts
// ticks itself.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mmc::sim {

class MultiRateLoop {
 public:
  using Task = std::function<void(double t_s)>;

  explicit MultiRateLoop(double physics_dt_s);

  // Adds a task run every period_s seconds, starting at t = 0. The period must be a
  // whole multiple of the physics step (to 1e-9 relative); anything else is a
  // ConfigError naming the task and the step.
  void AddTask(std::string name, double period_s, Task task);

  // Runs the tasks due at the current tick, then advances the tick.
  void RunDue();

  double time_s() const { return static_cast<double>(tick_) * dt_s_; }

 private:
  struct Entry {
    std::string name;
    std::int64_t period_ticks;
    Task task;
  };
  double dt_s_;
  std::int64_t tick_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace mmc::sim
