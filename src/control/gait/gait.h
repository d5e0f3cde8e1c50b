// Gaits as plain data, and the scheduler that turns time into contact phases.
//
// Leg i's phase is phi_i = frac(t / period + offset_i) in [0, 1). It is in stance while
// phi_i < duty_i, with stance phase phi_i / duty_i, and in swing otherwise, with swing
// phase (phi_i - duty_i) / (1 - duty_i). Time is in seconds; nothing counts MPC segments.
#pragma once

#include <array>
#include <string>

#include "common/config.h"
#include "common/types.h"

namespace mmc::control {

struct Gait {
  std::string name = "trot";
  double period_s = 0.26;
  std::array<double, kNumLegs> duty = {0.5, 0.5, 0.5, 0.5};     // stance fraction
  std::array<double, kNumLegs> offset = {0.0, 0.5, 0.5, 0.0};   // FR, FL, HR, HL

  template <class V>
  void Visit(V& v) {
    v("name", name);
    v("period_s", period_s, Range{0.05, 5.0}, kSecond);
    v("duty", duty, Range{0.05, 1.0}, kUnitless);
    v("offset", offset, Range{0.0, 1.0}, kUnitless);
  }
  template <class A>
  void State(A& ar) {
    ar(name)(period_s)(duty)(offset);
  }
};

// The named gaits.
enum class GaitType { kStand, kTrot, kPace, kBound };
inline constexpr Names<GaitType, 4> kGaitTypeNames = {{{GaitType::kStand, "stand"},
                                                        {GaitType::kTrot, "trot"},
                                                        {GaitType::kPace, "pace"},
                                                        {GaitType::kBound, "bound"}}};
Gait NamedGait(GaitType type);

// Throws ConfigError unless the gait is well formed (source names it in the message).
void ValidateGait(const Gait& g, const std::string& source);

struct LegPhase {
  bool stance = true;
  double phase = 0.0;             // stance or swing phase in [0, 1)
  double stance_duration_s = 0.0;
  double swing_duration_s = 0.0;
  double remaining_s = 0.0;       // time left in the current stance or swing

  template <class A>
  void State(A& ar) {
    ar(stance)(phase)(stance_duration_s)(swing_duration_s)(remaining_s);
  }
};

// Every leg's phase at one instant.
struct GaitPhase {
  std::array<LegPhase, kNumLegs> legs{};

  bool stance(int leg) const { return legs[leg].stance; }
  std::array<bool, kNumLegs> Stance() const;
  // Stance feet away from the impacts of touchdown and lift-off (the middle 80% of
  // stance; a four-legged stand all along): the ones a state estimator should trust.
  std::array<bool, kNumLegs> Settled() const;
  // Where in its cycle the gait is, in [0, 1): leg FR's phi (offset included).
  double CyclePhase() const;

  template <class A>
  void State(A& ar) {
    ar(legs);
  }
};

class GaitScheduler {
 public:
  explicit GaitScheduler(const Gait& gait);

  // Switches gait; the phase clock restarts at t_s.
  void SetGait(const Gait& gait, double t_s);
  const Gait& gait() const { return gait_; }

  LegPhase Phase(int leg, double t_s) const;
  GaitPhase PhaseAt(double t_s) const;

  // contact[k][leg] for the horizon steps [t + k dt, t + (k + 1) dt), k = 0..horizon-1,
  // sampled at the middle of each step: an MPC that runs on a phase boundary must not
  // have its plan decided by rounding.
  template <int kMaxHorizon>
  void ContactSchedule(double t_s, double dt_s, int horizon,
                       std::array<std::array<bool, kNumLegs>, kMaxHorizon>* contact) const {
    for (int k = 0; k < horizon; ++k) {
      for (int leg = 0; leg < kNumLegs; ++leg) (*contact)[k][leg] = Phase(leg, t_s + (k + 0.5) * dt_s).stance;
    }
  }

  template <class A>
  void State(A& ar) {
    ar(gait_)(t0_s_);
  }

 private:
  Gait gait_;
  double t0_s_ = 0.0;
};

}  // namespace mmc::control
