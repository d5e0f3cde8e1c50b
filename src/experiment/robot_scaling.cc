#include "experiment/robot_scaling.h"

#include <cmath>

#include "experiment/scenario.h"

namespace mmc::experiment {
namespace {

// `period_s` scaled by `time`, kept a whole number (at least one) of `unit_s`.
double ScalePeriod(double period_s, double time, double unit_s) {
  return std::max(1.0, std::round(period_s * time / unit_s)) * unit_s;
}

template <std::size_t N>
void ScaleAll(std::array<double, N>* a, double k) {
  for (double& x : *a) x *= k;
}

}  // namespace

Similarity SimilarityBetween(const model::RobotDescription& reference, const model::RobotDescription& robot) {
  Similarity k;
  k.mass = robot.mass_kg / reference.mass_kg;
  k.length = robot.leg_reach_m / reference.leg_reach_m;
  k.time = std::sqrt(k.length);
  k.joint_inertia = robot.joint_inertia_stand.cwiseQuotient(reference.joint_inertia_stand);
  return k;
}

void ScaleScenario(const Similarity& k, Scenario* s) {
  const double M = k.mass, L = k.length, T = k.time;
  const Vec3& I = k.joint_inertia;
  control::LocomotionParams& l = s->locomotion;
  const double control_s = l.wbic.period_s;
  l.gait_period_s *= T;
  l.mpc.period_s = ScalePeriod(l.mpc.period_s, T, control_s);
  // cost weights: the inverse square of each error's scale (rpy 1, position L, angular
  // rate 1/T, velocity L/T; forces M)
  const double w[4] = {1.0, 1.0 / (L * L), T * T, T * T / (L * L)};
  for (int i = 0; i < 12; ++i) l.mpc.weights[i] *= w[i / 3];
  l.mpc.alpha /= M * M;
  l.mpc.f_max_n *= M;
  l.mpc.max_lead_m *= L;
  l.swing.height_m *= L;
  l.swing.k_v *= T;
  l.swing.max_offset_m *= L;
  l.swing.hip_outward_m *= L;
  // the WBIC's task gains are accelerations per error: 1/T^2 and 1/T
  l.wbic.kp_ori /= T * T;
  l.wbic.kd_ori /= T;
  l.wbic.kp_pos /= T * T;
  l.wbic.kd_pos /= T;
  l.wbic.kp_swing /= T * T;
  l.wbic.kd_swing /= T;
  l.wbic.w_force /= M * M;
  l.wbic.fz_max_n *= M;
  for (int j = 0; j < kJointsPerLeg; ++j) {
    l.leg.kp_joint[j] *= I[j] / (T * T);
    l.leg.kd_joint[j] *= I[j] / T;
  }
  l.leg.kd_stance_cartesian *= M / T;
  ScaleAll(&l.leg.kp_swing_cartesian, M / (T * T));
  l.leg.kd_swing_cartesian *= M / T;
  // stand-up: a joint PD against gravity, torques M g L
  s->stand_up.kp *= M * L;
  s->stand_up.kd *= M * L * T;
  s->stand_up.rise_time_s *= T;
  s->safety.min_height_m *= L;
  s->plant.contact_threshold_n *= M;
  // the map explores and is clamped in the robot's weight
  auto& map = s->compensators.get<compensators::MotorMapPlugin::Params>();
  for (double& a : map.map.alpha) a *= M;
  map.max_force_n *= M;
  map.map.output_limit *= M;
  map.torque_alpha_nm *= M * L;
  auto& constant = s->compensators.get<compensators::ConstantForcePlugin::Params>();
  ScaleAll(&constant.f_B_n, M);
}

}  // namespace mmc::experiment
