#include "experiment/robot_scaling.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "common/numbers.h"
#include "experiment/scenario.h"

namespace mmc::experiment {

Similarity SimilarityBetween(const model::RobotDescription& reference, const model::RobotDescription& robot) {
  Similarity k;
  k.mass = robot.mass_kg / reference.mass_kg;
  k.length = robot.leg_reach_m / reference.leg_reach_m;
  k.time = std::sqrt(k.length);
  k.joint_inertia = robot.joint_inertia_stand.cwiseQuotient(reference.joint_inertia_stand);
  return k;
}

double UnitFactor(const Similarity& k, const Unit& u, int joint) {
  if (u.fixed) return 1.0;
  const auto power = [](double x, double e) { return e == 0.0 ? 1.0 : e == 1.0 ? x : std::pow(x, e); };
  return power(k.mass, u.mass) * power(k.length, u.length) * power(k.time, u.time) *
         power(k.joint_inertia[joint], u.joint_inertia);
}

void ScaleScenario(const Similarity& k, Scenario* s) {
  // an entry of a list with a joint's inertia in its unit belongs to joint entry % 3
  ForEachNumber(*s, [&](const std::string& path, auto& x, const Unit& u, int entry) {
    const double factor = UnitFactor(k, u, entry % kJointsPerLeg);
    if constexpr (std::is_same_v<std::remove_reference_t<decltype(x)>, int>) {
      if (factor != 1.0) throw std::logic_error(path + ": an integer field with a unit that scales");
    } else {
      x *= factor;
    }
  });
  control::LocomotionParams& l = s->locomotion;
  const double control_s = l.wbic.period_s;
  l.mpc.period_s = std::max(1.0, std::round(l.mpc.period_s / control_s)) * control_s;
}

}  // namespace mmc::experiment
