// The motor map's learning rule; its files are in motor_map_file.cc.
#include "motormap/motor_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mmc::motormap {
namespace {

// A per-input vector given with one entry applies to all inputs.
double PerInput(const std::vector<double>& v, int k) { return v.size() == 1 ? v[0] : v[k]; }

// d[j] = sum_k (x_k - w[k stride + j])^2 for j < len, one fused pass per pair of inputs.
void BlockDistances(const double* w, int stride, const double* x, int n_in, int len, double* d) {
  const double x0 = x[0];
  if (n_in == 1) {
    for (int j = 0; j < len; ++j) d[j] = (x0 - w[j]) * (x0 - w[j]);
    return;
  }
  const double* w1 = w + stride;
  const double x1 = x[1];
  for (int j = 0; j < len; ++j) {
    const double e0 = x0 - w[j], e1 = x1 - w1[j];
    d[j] = e0 * e0 + e1 * e1;
  }
  for (int k = 2; k < n_in; ++k) {
    const double* wk = w + static_cast<std::ptrdiff_t>(k) * stride;
    const double xk = x[k];
    for (int j = 0; j < len; ++j) d[j] += (xk - wk[j]) * (xk - wk[j]);
  }
}

double Scheduled(bool exponential, double v0, double v1, double progress) {
  if (exponential && v0 > 0 && v1 > 0) return v0 * std::pow(v1 / v0, progress);
  return v0 + (v1 - v0) * progress;
}

}  // namespace

void ValidateParams(const MotorMapParams& p, const std::string& source) {
  CheckParams(p, source);
  auto per_input = [&](const char* field, const std::vector<double>& v) {
    if (v.size() != 1 && v.size() != static_cast<std::size_t>(p.n_in)) {
      throw ConfigError(source + ": field '" + field + "' needs 1 or n_in = " +
                        std::to_string(p.n_in) + " entries, has " + std::to_string(v.size()));
    }
  };
  per_input("input_scale", p.input_scale);
  per_input("input_init_lo", p.input_init_lo);
  per_input("input_init_hi", p.input_init_hi);
  for (int k = 0; k < p.n_in; ++k) {
    if (PerInput(p.input_init_lo, k) > PerInput(p.input_init_hi, k)) {
      throw ConfigError(source + ": field 'input_init_lo' must not exceed 'input_init_hi'");
    }
  }
  // one amplitude for every output, a force's (x, y, z) repeated over them, or one each
  const std::size_t a = p.alpha.size(), n = static_cast<std::size_t>(p.n_out);
  if (!(a == 1 || a == n || (a == 3 && n % 3 == 0))) {
    throw ConfigError(source + ": field 'alpha' has " + std::to_string(a) + " entries; allowed: 1 (every output), " +
                      "3 (a force's x, y, z, repeated; n_out a multiple of 3) or n_out = " + std::to_string(n));
  }
}

double PaperReward(double e_deg, double edot_deg_s, double beta) {
  const double e2 = e_deg * e_deg;
  return -e2 - beta * edot_deg_s * edot_deg_s / (e2 * e2 + 1.0);
}

void MotorMap::Configure(const MotorMapParams& params) {
  params_ = params;
  euclidean_ = params_.lattice_metric == LatticeMetric::kEuclidean;
  exponential_ = params_.schedule == Schedule::kExponential;
  baseline_always_ = params_.baseline_update == BaselineUpdate::kAlways;
  alpha_.resize(params_.n_out);
  for (int k = 0; k < params_.n_out; ++k) alpha_[k] = params_.alpha[k % params_.alpha.size()];
  inv_scale_.resize(params_.n_in);
  for (int k = 0; k < params_.n_in; ++k) inv_scale_[k] = 1.0 / PerInput(params_.input_scale, k);
  search_.resize(size(), params_.n_in);
  for (int i = 0; i < size(); ++i) RefreshSearch(i);
  // means learned with other bins say nothing about these
  if (phase_mean_.size() != params_.phase_bins) {
    phase_mean_ = Vector::Zero(params_.phase_bins);
    pending_bin_ = 0;
  }
}

MotorMap::MotorMap(const MotorMapParams& params) : params_(params), rng_(params.seed) {
  ValidateParams(params_, "motor_map");
  const int n = size();
  w_in_.resize(n, params_.n_in);
  w_out_.resize(n, params_.n_out);
  baseline_ = Vector::Zero(n);
  gain_ = Vector::Ones(n);
  pending_in_ = Vector::Zero(params_.n_in);
  pending_out_ = Vector::Zero(params_.n_out);
  noise_ = Vector::Zero(params_.n_out);

  // initial weights: inputs uniform in their box, outputs uniform in +-output_init
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < params_.n_in; ++k) {
      const double lo = PerInput(params_.input_init_lo, k), hi = PerInput(params_.input_init_hi, k);
      w_in_(i, k) = lo + (hi - lo) * unit(rng_);
    }
    for (int k = 0; k < params_.n_out; ++k) {
      w_out_(i, k) = params_.output_init * (2.0 * unit(rng_) - 1.0);
    }
  }
  Configure(params_);
  eta_in_now_ = params_.eta_in;
  eta_out_now_ = params_.eta_out;
  radius_now_ = params_.radius;
}

int MotorMap::Winner(ConstRef input) const {
  // distances over blocks of neurons into a stack buffer (a loop the compiler
  // vectorises), then a scan for the least; the search copy is input-major and
  // pre-scaled, so each input's weights are contiguous
  constexpr int kBlock = 64;
  const int n = size(), n_in = params_.n_in;
  double x[64];
  for (int k = 0; k < n_in; ++k) x[k] = input[k] * inv_scale_[k];
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  alignas(64) double d[kBlock];
  for (int i0 = 0; i0 < n; i0 += kBlock) {
    const int len = std::min(kBlock, n - i0);
    BlockDistances(search_.data() + i0, n, x, n_in, len, d);
    // the block's least distance, then (rarely) where it is: ties go to the lowest index
    double m = std::numeric_limits<double>::infinity();
#pragma omp simd reduction(min : m)
    for (int j = 0; j < len; ++j) m = m < d[j] ? m : d[j];
    if (m < best_d) {
      best_d = m;
      for (int j = 0; j < len; ++j) {
        if (d[j] == m) {
          best = i0 + j;
          break;
        }
      }
    }
  }
  return best;
}

void MotorMap::SetNeuron(int i, ConstRef w_in, ConstRef w_out) {
  w_in_.row(i) = w_in.transpose();
  w_out_.row(i) = w_out.transpose();
  RefreshSearch(i);
}

void MotorMap::RefreshSearch(int i) {
  for (int k = 0; k < params_.n_in; ++k) search_(i, k) = w_in_(i, k) * inv_scale_[k];
}

void MotorMap::Lookup(ConstRef input, Ref output) const {
  output = w_out_.row(Winner(input)).transpose();
}

void MotorMap::Measure(ConstRef input, Coverage* coverage) const {
  const int s = Winner(input);
  auto scaled_distance = [&](int i, const auto& x) {
    double d2 = 0.0;
    for (int k = 0; k < params_.n_in; ++k) {
      const double d = (x[k] - w_in_(i, k)) * inv_scale_[k];
      d2 += d * d;
    }
    return std::sqrt(d2);
  };
  const int r = s / params_.cols, c = s % params_.cols;
  double spacing = 0.0;
  int neighbours = 0;
  for (const auto& [dr, dc] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
    if (r + dr < 0 || r + dr >= params_.rows || c + dc < 0 || c + dc >= params_.cols) continue;
    spacing += scaled_distance((r + dr) * params_.cols + c + dc, w_in_.row(s));
    ++neighbours;
  }
  const double q = scaled_distance(s, input);
  ++coverage->inputs;
  coverage->covered += neighbours > 0 && q <= spacing / neighbours;
  coverage->sum_quantisation += q;
}

double MotorMap::LatticeDistance(int a, int b) const {
  const int dr = std::abs(a / params_.cols - b / params_.cols);
  const int dc = std::abs(a % params_.cols - b % params_.cols);
  if (euclidean_) return std::sqrt(double(dr * dr + dc * dc));
  return std::max(dr, dc);
}

void MotorMap::Learn(ConstRef input, double reward, Ref output, double phase) {
  if (mode_ == Mode::kDeploy) {
    Lookup(input, output);
    return;
  }
  // credit the previous action with the reward change it caused
  if (has_pending_) {
    const int s = pending_winner_;
    double delta_r = reward - pending_reward_;
    if (params_.phase_bins > 0) {
      double& m = phase_mean_[pending_bin_];
      const double raw = delta_r;
      delta_r -= m;
      m += params_.phase_rate * (raw - m);
    }
    const bool improved = delta_r > baseline_[s];
    if (improved) {
      const int reach = static_cast<int>(std::floor(radius_now_));
      const int r0 = s / params_.cols, c0 = s % params_.cols;
      for (int r = std::max(0, r0 - reach); r <= std::min(params_.rows - 1, r0 + reach); ++r) {
        for (int c = std::max(0, c0 - reach); c <= std::min(params_.cols - 1, c0 + reach); ++c) {
          const int i = r * params_.cols + c;
          if (LatticeDistance(i, s) > radius_now_) continue;
          w_in_.row(i) += eta_in_now_ * (pending_in_.transpose() - w_in_.row(i));
          RefreshSearch(i);
          w_out_.row(i) += eta_out_now_ * (pending_out_.transpose() - w_out_.row(i));
          if (params_.output_limit > 0.0) {
            w_out_.row(i) = w_out_.row(i).cwiseMax(-params_.output_limit).cwiseMin(params_.output_limit);
          }
        }
      }
      ++updates_;
    }
    if (improved || baseline_always_) {
      baseline_[s] += params_.sigma * (delta_r - baseline_[s]);
    }
  }

  // schedules advance every K iterations
  ++iteration_;
  if (iteration_ % params_.iterations_per_epoch == 0) AdvanceSchedule();

  // act: the winner's output plus its exploration noise
  const int s = Winner(input);
  const double floor_gain = mode_ == Mode::kNeverEnding ? params_.floor_gain : params_.gain_min;
  const double g = gain_[s];
  // scaled to the error when asked: a map that is right stops shaking the plant
  const double explore = params_.explore_ref_reward > 0
                             ? std::min(1.0, std::sqrt(std::max(0.0, -reward) / params_.explore_ref_reward))
                             : 1.0;
  const bool mirrored = params_.antithetic && mirror_next_;
  for (int k = 0; k < params_.n_out; ++k) {
    noise_[k] = mirrored ? -noise_[k] : normal_(rng_);
    pending_out_[k] = w_out_(s, k) + explore * g * alpha_[k] * noise_[k];
  }
  mirror_next_ = params_.antithetic && !mirrored;
  gain_[s] = std::max(floor_gain, g - params_.eta_s);
  pending_in_ = input;
  pending_winner_ = s;
  pending_reward_ = reward;
  if (params_.phase_bins > 0) {
    // a phase outside [0, 1) wraps; one that is not finite counts as 0
    const double wrapped = std::isfinite(phase) ? phase - std::floor(phase) : 0.0;
    pending_bin_ = std::min(params_.phase_bins - 1, static_cast<int>(wrapped * params_.phase_bins));
  }
  has_pending_ = true;
  output = pending_out_;
}

void MotorMap::AdvanceSchedule() {
  ++epoch_;
  const double p = std::min(1.0, static_cast<double>(epoch_) / params_.epochs);
  eta_in_now_ = Scheduled(exponential_, params_.eta_in, params_.eta_in_final, p);
  eta_out_now_ = Scheduled(exponential_, params_.eta_out, params_.eta_out_final, p);
  radius_now_ = Scheduled(exponential_, params_.radius, params_.radius_final, p);
  if (mode_ == Mode::kNeverEnding) {
    eta_in_now_ = std::max(eta_in_now_, params_.floor_eta_in);
    eta_out_now_ = std::max(eta_out_now_, params_.floor_eta_out);
    radius_now_ = std::max(radius_now_, params_.floor_radius);
  }
}

void MotorMap::Reseed(std::uint64_t seed) {
  rng_.seed(seed);
  normal_.reset();
  mirror_next_ = false;
}

}  // namespace mmc::motormap
