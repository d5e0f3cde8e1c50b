// Running statistics of a run's steady window.
#pragma once

#include <algorithm>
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
  template <class A>
  void State(A& ar) {
    ar(n_)(mean_)(m2_)(sum_sq_);
  }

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
  template <class A>
  void State(A& ar) {
    ar(pitch_deg)(abs_pitch_deg)(roll_deg)(height_m)(vx_mps)(vy_mps)(p_start)(p_end)(started);
  }
};

// The attitude's answer to a load event at t_s: the largest |roll| and |pitch| after it
// (deg), and the settle time, from the event until both stay within `band_deg` of zero
// for `hold_s` (NaN while they have not).
struct LoadResponse {
  double t_s = 0.0;
  double peak_abs_pitch_deg = 0.0, peak_abs_roll_deg = 0.0;
  double settle_s = NAN;

  void Add(const RobotState& s, double band_deg, double hold_s) {
    const double pitch = std::abs(s.rpy.y()) * kDegPerRad, roll = std::abs(s.rpy.x()) * kDegPerRad;
    peak_abs_pitch_deg = std::max(peak_abs_pitch_deg, pitch);
    peak_abs_roll_deg = std::max(peak_abs_roll_deg, roll);
    if (!std::isnan(settle_s)) return;
    if (pitch > band_deg || roll > band_deg) {
      inside_since_s_ = NAN;
      return;
    }
    if (std::isnan(inside_since_s_)) inside_since_s_ = s.time_s;
    if (s.time_s - inside_since_s_ >= hold_s) settle_s = inside_since_s_ - t_s;
  }
  template <class A>
  void State(A& ar) {
    ar(t_s)(peak_abs_pitch_deg)(peak_abs_roll_deg)(settle_s)(inside_since_s_);
  }

 private:
  double inside_since_s_ = NAN;  // when both last entered the band
};

}  // namespace mmc::experiment
