// The ground under the robot, estimated from where the feet last stood: the
// least-squares plane z = a + b x + c y through the four latest contact points (the mean
// height when they are degenerate). The controller knows no terrain otherwise.
#pragma once

#include <array>

#include "common/robot_state.h"

namespace mmc::control {

class GroundPlane {
 public:
  // The ground lies this far below a foot point in contact (a sphere foot's radius).
  void set_foot_radius(double r_m) { foot_radius_m_ = r_m; }

  // Starts from the feet where they are now.
  void Reset(const RobotState& s);

  // Records where the feet marked `standing` are (on the ground), then refits once.
  void Observe(const std::array<bool, kNumLegs>& standing, const LegVectors& p_WF);

  double Height(double x, double y) const { return coef_[0] + coef_[1] * x + coef_[2] * y; }
  // Where a foot point stands on the ground at (x, y).
  double FootHeight(double x, double y) const { return Height(x, y) + foot_radius_m_; }

  template <class A>
  void State(A& ar) {
    ar(contacts_)(coef_);
  }

 private:
  void Fit();
  LegVectors contacts_ = ZeroLegVectors();
  Vec3 coef_ = Vec3::Zero();
  double foot_radius_m_ = 0.0;
};

}  // namespace mmc::control
