// The simulation clock and the rates components declare against it.
//
// Time advances in whole physics steps: t = index x step_s, exactly. A component declares
// its period as a Rate, which must be a whole multiple of the step (to 1e-9 relative);
// the owner of the clock asks `tick.Due(rate)` and calls the component then. Nothing
// counts ticks by itself.
#pragma once

#include <cstdint>
#include <string>

namespace mmc {

class Rate {
 public:
  // Throws ConfigError naming `name` unless period_s is a whole number of step_s.
  Rate(const std::string& name, double period_s, double step_s);

  std::int64_t period_ticks() const { return period_ticks_; }

 private:
  std::int64_t period_ticks_ = 1;
};

// One physics step of the clock.
struct Tick {
  std::int64_t index = 0;
  double time_s = 0.0;

  bool Due(const Rate& r) const { return index % r.period_ticks() == 0; }
};

class Clock {
 public:
  explicit Clock(double step_s);

  Tick Now() const { return {index_, static_cast<double>(index_) * step_s_}; }
  void Advance() { ++index_; }
  double step_s() const { return step_s_; }
  template <class A>
  void State(A& ar) {
    ar(index_);
  }

 private:
  double step_s_;
  std::int64_t index_ = 0;
};

}  // namespace mmc
