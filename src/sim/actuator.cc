#include "sim/actuator.h"

#include <algorithm>

namespace mmc::sim {

ActuatorModel::ActuatorModel(const ActuatorParams& params, const model::MotorParams& motor,
                             const Vec12& torque_cap_nm)
    : back_emf_(params.enabled && motor.model == model::MotorModelType::kBldc), motor_(motor), cap_(torque_cap_nm) {
  CheckParams(params, "actuator");
  CheckParams(motor_, "motor");
}

double ActuatorModel::Torque(int k, double tau_cmd, double qd) const {
  const double cap = cap_[k];
  if (!back_emf_) return std::clamp(tau_cmd, -cap, cap);
  const double g = motor_.gear_ratio[k % kJointsPerLeg];
  const double k_t = 1.5 * motor_.kt;
  const double k_e = 2.0 * motor_.kt;
  const double bemf = k_e * g * qd;
  const double i_des = tau_cmd / (g * k_t);
  const double v = std::clamp(i_des * motor_.resistance_ohm + bemf, -motor_.battery_v, motor_.battery_v);
  return std::clamp(g * k_t * (v - bemf) / motor_.resistance_ohm, -cap, cap);
}

}  // namespace mmc::sim
