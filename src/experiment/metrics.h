// The run's own measurements: the steady window's whole attitude and motion, and the
// attitude's answer to each load event.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/robot_state.h"
#include "common/stats.h"

namespace mmc::experiment {

struct Metrics {
  AttitudeStats attitude;          // roll and pitch, deg, with strides of one gait cycle
  RunningStat abs_pitch_deg, height_m, vx_mps, vy_mps;
  // the ground's and the MPC's moments about the COM, roll and pitch, in B, N m
  RunningStat ground_mx_nm, ground_my_nm, planned_mx_nm, planned_my_nm;
  Vec3 p_start = Vec3::Zero();
  Vec3 p_end = Vec3::Zero();
  bool started = false;

  explicit Metrics(double stride_s = 1.0) : attitude(stride_s) {}

  // height_above_ground_m: torso height above the terrain under it.
  void Add(const RobotState& s, double height_above_ground_m) {
    if (!started) p_start = s.p_WB;
    started = true;
    p_end = s.p_WB;
    attitude.Add(s.time_s, s.rpy.x() * kDegPerRad, s.rpy.y() * kDegPerRad);
    abs_pitch_deg.Add(std::abs(s.rpy.y()) * kDegPerRad);
    height_m.Add(height_above_ground_m);
    vx_mps.Add(s.v_WB.x());
    vy_mps.Add(s.v_WB.y());
  }
  void AddMoments(const Vec3& ground_B, const Vec3& planned_B) {
    ground_mx_nm.Add(ground_B.x());
    ground_my_nm.Add(ground_B.y());
    planned_mx_nm.Add(planned_B.x());
    planned_my_nm.Add(planned_B.y());
  }
  template <class A>
  void State(A& ar) {
    ar(attitude)(abs_pitch_deg)(height_m)(vx_mps)(vy_mps)(ground_mx_nm)(ground_my_nm)(planned_mx_nm)
        (planned_my_nm)(p_start)(p_end)(started);
  }
};

// The attitude over each pass of a slopes terrain (a climb and a descent): RMS pitch and
// RMS attitude error, deg.
struct TerrainPass {
  RunningStat pitch_deg, attitude_sq_deg2;
  template <class A>
  void State(A& ar) {
    ar(pitch_deg)(attitude_sq_deg2);
  }
};

// The attitude's answer to a load event at t_s: the largest |roll| and |pitch| after it
// (deg, raw), and the settle time, from the event until both, each averaged over the last
// gait cycle, stay within `band_deg` of zero for `hold_s` (NaN while they have not). The
// trot's own ripple would otherwise decide a narrow band.
struct LoadResponse {
  static constexpr double kRmsSpanS = 10.0;  // the RMS attitude error's span after the event

  double t_s = 0.0;
  double peak_abs_pitch_deg = 0.0, peak_abs_roll_deg = 0.0;
  double settle_s = NAN;

  // sqrt(mean(roll^2 + pitch^2)) over [t_s, t_s + kRmsSpanS), or up to the next event, deg
  double rms_attitude_deg() const { return samples_ ? std::sqrt(sum_sq_deg2_ / samples_) : NAN; }

  // roll and pitch raw and over the last gait cycle, deg
  void Add(double time_s, double roll_deg, double pitch_deg, double roll_cycle_deg, double pitch_cycle_deg,
           double band_deg, double hold_s) {
    peak_abs_pitch_deg = std::max(peak_abs_pitch_deg, std::abs(pitch_deg));
    peak_abs_roll_deg = std::max(peak_abs_roll_deg, std::abs(roll_deg));
    if (time_s < t_s + kRmsSpanS) {
      sum_sq_deg2_ += roll_deg * roll_deg + pitch_deg * pitch_deg;
      ++samples_;
    }
    if (!std::isnan(settle_s)) return;
    if (std::abs(pitch_cycle_deg) > band_deg || std::abs(roll_cycle_deg) > band_deg) {
      inside_since_s_ = NAN;
      return;
    }
    if (std::isnan(inside_since_s_)) inside_since_s_ = time_s;
    if (time_s - inside_since_s_ >= hold_s) settle_s = inside_since_s_ - t_s;
  }
  template <class A>
  void State(A& ar) {
    ar(t_s)(peak_abs_pitch_deg)(peak_abs_roll_deg)(settle_s)(inside_since_s_)(sum_sq_deg2_)(samples_);
  }

 private:
  double inside_since_s_ = NAN;  // when both last entered the band
  double sum_sq_deg2_ = 0.0;
  std::int64_t samples_ = 0;
};

}  // namespace mmc::experiment
