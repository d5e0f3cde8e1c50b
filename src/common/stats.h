// Running statistics of a signal over a window of a run, and of the attitude over whole
// gait cycles (strides): what a person watching the robot would see beside the mean.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mmc {

// Mean, standard deviation (Welford's update), RMS and peak |x| of the samples so far.
class RunningStat {
 public:
  void Add(double x) {
    ++n_;
    const double d = x - mean_;
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (x - mean_);
    sum_sq_ += x * x;
    peak_abs_ = std::fmax(peak_abs_, std::abs(x));
  }
  std::int64_t count() const { return n_; }
  double mean() const { return n_ ? mean_ : NAN; }
  double stddev() const { return n_ > 1 ? std::sqrt(m2_ / static_cast<double>(n_ - 1)) : NAN; }
  double rms() const { return n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : NAN; }
  double peak_abs() const { return n_ ? peak_abs_ : NAN; }
  template <class A>
  void State(A& ar) {
    ar(n_)(mean_)(m2_)(sum_sq_)(peak_abs_);
  }

 private:
  std::int64_t n_ = 0;
  double mean_ = 0, m2_ = 0, sum_sq_ = 0, peak_abs_ = 0;
};

// One signal cut into consecutive strides of T seconds from its first sample. Over the
// complete strides k = 1..K, with x_k,j the samples of stride k and m_k their mean:
//   stride mean  = mean over the strides' samples (the mean over whole gait cycles)
//   ripple       = sqrt( sum_k sum_j (x_k,j - m_k)^2 / sum_k n_k )   (the sd within a stride)
// A stride in progress at the end is left out of both.
class StrideStat {
 public:
  explicit StrideStat(double stride_s = 1.0) : stride_s_(stride_s) {}

  void Add(double t_s, double x) {
    if (n_ == 0 && strides_ == 0) start_s_ = t_s;
    // a sample at or past the stride's end closes it (half a sample early, against rounding)
    if (n_ > 0 && t_s >= start_s_ + stride_s_ * (1.0 - 1e-9)) {
      const double mean = sum_ / static_cast<double>(n_);
      done_n_ += n_;
      done_sum_ += sum_;
      done_ss_ += std::fmax(0.0, sum_sq_ - sum_ * mean);
      ++strides_;
      start_s_ += stride_s_;
      n_ = 0;
      sum_ = sum_sq_ = 0.0;
    }
    ++n_;
    sum_ += x;
    sum_sq_ += x * x;
  }
  std::int64_t strides() const { return strides_; }
  double mean() const { return done_n_ ? done_sum_ / static_cast<double>(done_n_) : NAN; }
  double ripple() const { return done_n_ ? std::sqrt(done_ss_ / static_cast<double>(done_n_)) : NAN; }
  template <class A>
  void State(A& ar) {
    ar(stride_s_)(start_s_)(n_)(sum_)(sum_sq_)(strides_)(done_n_)(done_sum_)(done_ss_);
  }

 private:
  double stride_s_;
  double start_s_ = 0.0;
  std::int64_t n_ = 0;           // the stride in progress
  double sum_ = 0.0, sum_sq_ = 0.0;
  std::int64_t strides_ = 0;     // complete strides
  std::int64_t done_n_ = 0;
  double done_sum_ = 0.0, done_ss_ = 0.0;
};

// The whole attitude over a window, roll and pitch in degrees about a reference of zero:
// for each, the mean, sd, RMS, peak |error|, stride mean and ripple; and the RMS attitude
// error sqrt(mean(roll^2 + pitch^2)), one figure for both.
class AttitudeStats {
 public:
  explicit AttitudeStats(double stride_s = 1.0) : roll_strides_(stride_s), pitch_strides_(stride_s) {}

  void Add(double t_s, double roll_deg, double pitch_deg) {
    roll_.Add(roll_deg);
    pitch_.Add(pitch_deg);
    roll_strides_.Add(t_s, roll_deg);
    pitch_strides_.Add(t_s, pitch_deg);
    square_.Add(roll_deg * roll_deg + pitch_deg * pitch_deg);
  }
  const RunningStat& roll() const { return roll_; }
  const RunningStat& pitch() const { return pitch_; }
  const StrideStat& roll_strides() const { return roll_strides_; }
  const StrideStat& pitch_strides() const { return pitch_strides_; }
  double rms_attitude() const { return std::sqrt(square_.mean()); }
  template <class A>
  void State(A& ar) {
    ar(roll_)(pitch_)(roll_strides_)(pitch_strides_)(square_);
  }

 private:
  RunningStat roll_, pitch_;
  StrideStat roll_strides_, pitch_strides_;
  RunningStat square_;
};

// The mean of the last n samples (fewer until n have come): a signal averaged over one
// stride. Its buffer is allocated once, at construction.
class MovingAverage {
 public:
  explicit MovingAverage(std::int64_t n = 1) : buffer_(static_cast<std::size_t>(n < 1 ? 1 : n), 0.0) {}

  double Add(double x) {
    const std::size_t i = static_cast<std::size_t>(count_ % static_cast<std::int64_t>(buffer_.size()));
    if (count_ >= static_cast<std::int64_t>(buffer_.size())) sum_ -= buffer_[i];
    buffer_[i] = x;
    sum_ += x;
    ++count_;
    // the running sum drifts by rounding: recompute it once per pass over the buffer
    if (i + 1 == buffer_.size()) {
      sum_ = 0.0;
      for (double v : buffer_) sum_ += v;
    }
    return value();
  }
  double value() const {
    const std::int64_t n = std::min<std::int64_t>(count_, static_cast<std::int64_t>(buffer_.size()));
    return n ? sum_ / static_cast<double>(n) : NAN;
  }
  template <class A>
  void State(A& ar) {
    ar(buffer_)(sum_)(count_);
  }

 private:
  std::vector<double> buffer_;
  double sum_ = 0.0;
  std::int64_t count_ = 0;
};

}  // namespace mmc
