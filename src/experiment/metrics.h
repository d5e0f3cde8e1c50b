// Running statistics of a run's steady window.
#pragma once

#include <cmath>
#include <cstdint>

#include "common/robot_state.h"

namespace mmc::experiment {

// Mean and standard deviation by Welford's update.
class RunningStat {
 public:
  void Add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
    sum_sq_ += x * x;
  }
  std::int64_t count() const { return n_; }
  double mean() const { return n_ ? mean_ : NAN; }
  double stddev() const { return n_ > 1 ? std::sqrt(m2_ / static_cast<double>(n_ - 1)) : NAN; }
  double rms() const { return n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : NAN; }

 private:
  std::int64_t n_ = 0;
  double mean_ = 0, m2_ = 0, sum_sq_ = 0;
};

struct Metrics {
  RunningStat pitch_deg, abs_pitch_deg, roll_deg, height_m, vx_mps, vy_mps;
  Vec3 p_start = Vec3::Zero();
  Vec3 p_end = Vec3::Zero();
  bool started = false;

  // height_above_ground_m: torso height above the terrain under it.
  void Add(const RobotState& s, double height_above_ground_m) {
    if (!started) p_start = s.p_WB;
    started = true;
    p_end = s.p_WB;
    pitch_deg.Add(s.rpy.y() * kDegPerRad);
    abs_pitch_deg.Add(std::abs(s.rpy.y()) * kDegPerRad);
    roll_deg.Add(s.rpy.x() * kDegPerRad);
    height_m.Add(height_above_ground_m);
    vx_mps.Add(s.v_WB.x());
    vy_mps.Add(s.v_WB.y());
  }
};

}  // namespace mmc::experiment
