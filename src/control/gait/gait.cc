#include "control/gait/gait.h"

#include <cmath>

namespace mmc::control {

Gait NamedGait(GaitType type) {
  Gait g;
  g.name = NameOf(type, kGaitTypeNames);
  switch (type) {
    case GaitType::kStand:
      g.duty = {1.0, 1.0, 1.0, 1.0};
      g.offset = {0.0, 0.0, 0.0, 0.0};
      break;
    case GaitType::kTrot:
      g.offset = {0.0, 0.5, 0.5, 0.0};
      break;
    case GaitType::kPace:
      g.offset = {0.0, 0.5, 0.0, 0.5};
      break;
    case GaitType::kBound:
      g.offset = {0.0, 0.0, 0.5, 0.5};
      break;
  }
  return g;
}

void ValidateGait(const Gait& g, const std::string& source) {
  CheckParams(g, source);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (g.offset[leg] >= 1.0) {
      throw ConfigError(source + ": field 'offset[" + std::to_string(leg) +
                        "]' must be in [0, 1)");
    }
  }
}

GaitScheduler::GaitScheduler(const Gait& gait) { SetGait(gait, 0.0); }

void GaitScheduler::SetGait(const Gait& gait, double t_s) {
  ValidateGait(gait, "gait '" + gait.name + "'");
  gait_ = gait;
  t0_s_ = t_s;
}

LegPhase GaitScheduler::Phase(int leg, double t_s) const {
  const double T = gait_.period_s, duty = gait_.duty[leg];
  double phi = (t_s - t0_s_) / T + gait_.offset[leg];
  phi -= std::floor(phi);
  LegPhase p;
  p.stance_duration_s = duty * T;
  p.swing_duration_s = (1.0 - duty) * T;
  if (phi < duty || duty >= 1.0) {
    p.stance = true;
    p.phase = duty >= 1.0 ? phi : phi / duty;
    p.remaining_s = duty >= 1.0 ? T : (duty - phi) * T;
  } else {
    p.stance = false;
    p.phase = (phi - duty) / (1.0 - duty);
    p.remaining_s = (1.0 - phi) * T;
  }
  return p;
}

GaitPhase GaitScheduler::PhaseAt(double t_s) const {
  GaitPhase g;
  for (int leg = 0; leg < kNumLegs; ++leg) g.legs[leg] = Phase(leg, t_s);
  return g;
}

std::array<bool, kNumLegs> GaitPhase::Stance() const {
  std::array<bool, kNumLegs> s;
  for (int leg = 0; leg < kNumLegs; ++leg) s[leg] = legs[leg].stance;
  return s;
}

double GaitPhase::CyclePhase() const {
  const LegPhase& p = legs[kFR];
  const double period = p.stance_duration_s + p.swing_duration_s;
  if (period <= 0.0) return 0.0;
  const double into_cycle = p.stance ? p.phase * p.stance_duration_s
                                     : p.stance_duration_s + p.phase * p.swing_duration_s;
  return into_cycle / period;
}

std::array<bool, kNumLegs> GaitPhase::Settled() const {
  std::array<bool, kNumLegs> settled;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegPhase& p = legs[leg];
    const bool always = p.swing_duration_s <= 0.0;
    settled[leg] = p.stance && (always || (p.phase > 0.1 && p.phase < 0.9));
  }
  return settled;
}

}  // namespace mmc::control
