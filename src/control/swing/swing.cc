#include "control/swing/swing.h"

#include <algorithm>


namespace mmc::control {
namespace {

// b(s) = 3 s^2 - 2 s^3 and its first two derivatives
double B0(double s) { return s * s * (3.0 - 2.0 * s); }
double B1(double s) { return 6.0 * s * (1.0 - s); }
double B2(double s) { return 6.0 - 12.0 * s; }

}  // namespace

FootTarget BezierSwing(const Vec3& p0, const Vec3& pf, double h, double s, double T) {
  s = std::clamp(s, 0.0, 1.0);
  FootTarget t;
  const Vec3 d = pf - p0;
  t.p.head<2>() = p0.head<2>() + B0(s) * d.head<2>();
  t.v.head<2>() = B1(s) / T * d.head<2>();
  t.a.head<2>() = B2(s) / (T * T) * d.head<2>();
  // each half runs at twice the phase rate
  if (s < 0.5) {
    const double u = 2.0 * s;
    t.p.z() = p0.z() + B0(u) * h;
    t.v.z() = B1(u) * 2.0 / T * h;
    t.a.z() = B2(u) * 4.0 / (T * T) * h;
  } else {
    const double u = 2.0 * s - 1.0, drop = pf.z() - p0.z() - h;
    t.p.z() = p0.z() + h + B0(u) * drop;
    t.v.z() = B1(u) * 2.0 / T * drop;
    t.a.z() = B2(u) * 4.0 / (T * T) * drop;
  }
  return t;
}

SwingPlanner::SwingPlanner(const SwingParams& params, const model::RobotDescription& robot)
    : params_(params), robot_(&robot) {
  CheckParams(params_, "swing");
}

void SwingPlanner::Reset(const RobotState& s) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    swinging_[leg] = false;
    p0_[leg] = footstep_[leg] = s.p_WF[leg];
    target_[leg] = FootTarget{s.p_WF[leg], Vec3::Zero(), Vec3::Zero()};
  }
}

void SwingPlanner::Update(const RobotState& s, const GaitPhase& phase, const Vec3& v_des_W,
                          double yaw_rate, const GroundPlane& ground) {
  const Mat3 Rz = Eigen::AngleAxisd(s.rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  const Vec3 w_des(0.0, 0.0, yaw_rate);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegPhase& ph = phase.legs[leg];
    if (ph.stance) {
      swinging_[leg] = false;
      target_[leg] = FootTarget{s.p_WF[leg], Vec3::Zero(), Vec3::Zero()};
      continue;
    }
    if (!swinging_[leg]) {
      swinging_[leg] = true;
      p0_[leg] = s.p_WF[leg];
    }
    // the hip, with yaw only, so that body pitch does not move the footstep
    const Vec3 hip_B = robot_->legs[leg].root_B() + Vec3(0.0, robot_->side[leg] * params_.hip_outward_m, 0.0);
    const Vec3 p_hip = s.p_WB + Rz * hip_B;
    Vec3 offset = v_des_W * ph.remaining_s + 0.5 * s.v_WB * ph.stance_duration_s +
                  params_.k_v * (s.v_WB - v_des_W) +
                  0.5 * robot_->body_height_m / kGravity * s.v_WB.cross(w_des);
    for (int k = 0; k < 2; ++k) {
      offset[k] = std::clamp(offset[k], -params_.max_offset_m, params_.max_offset_m);
    }
    Vec3 pf = p_hip + offset;
    pf.z() = ground.FootHeight(pf.x(), pf.y());
    footstep_[leg] = pf;
    target_[leg] = BezierSwing(p0_[leg], pf, params_.height_m, ph.phase, ph.swing_duration_s);
  }
}

}  // namespace mmc::control
