#include "sim/actuator.h"

#include <algorithm>

namespace mmc::sim {

ActuatorModel::ActuatorModel(const ActuatorParams& params) : params_(params) {
  CheckParams(params_, "actuator");
}

double ActuatorModel::Torque(int j, double tau_cmd, double qd) const {
  const double cap = params_.torque_cap_nm[j];
  if (!params_.enabled) return std::clamp(tau_cmd, -cap, cap);
  const double g = params_.gear_ratio[j];
  const double k_t = 1.5 * params_.kt;
  const double k_e = 2.0 * params_.kt;
  const double bemf = k_e * g * qd;
  const double i_des = tau_cmd / (g * k_t);
  const double v = std::clamp(i_des * params_.resistance_ohm + bemf, -params_.battery_v,
                              params_.battery_v);
  return std::clamp(g * k_t * (v - bemf) / params_.resistance_ohm, -cap, cap);
}

}  // namespace mmc::sim
