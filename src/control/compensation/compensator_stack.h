// The compensators a controller runs, each at its declared rate, their summed output, and
// the safety stage that limits the sum before it reaches the legs.
//
// Every physics step, with f_t,i the summed force of leg i (B, N) and f_i its last
// applied value:
//   non-finite  a NaN or infinity anywhere in the sum zeroes the whole sum
//   norm        f_t,i <- f_t,i min(1, F / |f_t,i|)                      F: max_force_n
//   rate        f_i   <- f_i + d min(1, R dt / |d|),  d = f_t,i - f_i    R: max_force_rate_n_per_s
// with dt the physics step. F and R come from the robot's description; each step on which
// a limit changed a force counts once. Zero compensation passes untouched.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/clock.h"
#include "control/controller.h"

namespace mmc::control {

struct CompensationLimits {
  double max_force_n = 1e9;             // |f| per leg, N
  double max_force_rate_n_per_s = 1e12;  // |df/dt| per leg, N/s
};

// How often the safety stage acted: physics steps.
struct SafetyCounts {
  std::int64_t norm_clamped = 0;
  std::int64_t rate_limited = 0;
  std::int64_t non_finite = 0;
  template <class A>
  void State(A& ar) {
    ar(norm_clamped)(rate_limited)(non_finite);
  }
};

class CompensatorStack {
 public:
  CompensatorStack(std::vector<std::unique_ptr<Compensator>> compensators,
                   const CompensationLimits& limits, double physics_dt_s);
  // A copy clones the compensators; a move keeps them where they are.
  CompensatorStack(const CompensatorStack& o);
  CompensatorStack& operator=(const CompensatorStack& o);
  CompensatorStack(CompensatorStack&&) = default;
  CompensatorStack& operator=(CompensatorStack&&) = default;

  void Reset(const RobotState& s);
  // Runs every compensator whose rate is due, sums their held outputs and applies the
  // safety stage; returns what the legs get.
  const CompensatorOutput& Update(const Tick& now, const RobotState& estimate,
                                  const CompensatorContext& context);

  bool empty() const { return running_.empty(); }
  // After the safety stage, as applied at the last step.
  const CompensatorOutput& applied() const { return applied_; }
  const SafetyCounts& counts() const { return counts_; }
  const CompensationLimits& limits() const { return limits_; }
  // "compensator NAME" for the first whose last output is not finite, or empty.
  std::string NonFinite() const;

  template <class A>
  void State(A& ar) {
    ar(applied_)(counts_);
    for (Running& c : running_) {
      ar(c.out);
      if constexpr (std::is_same_v<A, StateWriter>) {
        c.comp->SaveState(ar);
      } else {
        c.comp->RestoreState(ar);
      }
    }
  }

 private:
  struct Running {
    std::unique_ptr<Compensator> comp;
    Rate rate;
    CompensatorOutput out;
  };
  void Limit(const CompensatorOutput& sum);

  CompensationLimits limits_;
  double dt_s_;
  std::vector<Running> running_;
  CompensatorOutput sum_, applied_;
  SafetyCounts counts_;
};

}  // namespace mmc::control
