// The Motor Map Controller: a Kohonen self-organising map with an output layer
// learned from reward (Arena et al.; docs/METHOD.md). Robot-agnostic:
// inputs and outputs are plain vectors.
//
// The lattice has rows x cols neurons; neuron i at lattice cell (r_i, c_i) holds
//   w_in,i  in R^n_in   input weight            (units of the input)
//   w_out,i in R^n_out  output weight           (units of the output, e.g. N)
//   b_i                 reward-increase baseline
//   g_i in [g_min, 1]   exploration gain
//
// Winner:  s = argmin_i sum_k ((I_k - w_in,i,k) / scale_k)^2   (Euclidean; scale_k = 1
//          reproduces the paper's raw-unit distance)
// Act:     O = w_out,s + x g_s (alpha ⊙ lambda),  lambda_k ~ N(0, 1)
//          x = 1 (the paper), or with explore_ref_reward R_x > 0, x = min(1, sqrt(-R / R_x)):
//          exploration shrinks with the error (for a reward -e^2, x = |e| / sqrt(R_x))
//          with antithetic: lambda of every second iteration is minus the one before, so
//          that the noise sums to zero over each pair (its power falls as f^2 towards 0 Hz)
//          alpha in R^n_out: the exploration amplitude of each output component, given
//          as a pattern repeated over the outputs (the paper's "(1, 1, 5)" read as
//          f_x, f_y, f_z of each leg, in N)
// Learn, one period later, with R the reward of the state then and DeltaR = R - R_prev:
//   if DeltaR > b_s, for every neuron i with lattice distance d(i, s) <= r:   (zeta = 1)
//     w_in,i  += eta_in  (I - w_in,i)                                         (eq. 3)
//     w_out,i += eta_out (O - w_out,i)                                        (eq. 4)
//   b_s += sigma (DeltaR - b_s)      every iteration, or only on an update     (eq. 5)
// Phase credit (phase_bins = P > 0; 0 is the paper): on a periodic task (a gait) much of
// DeltaR is the period's own motion, whatever the action. Each action carries the task's
// phase phi in [0, 1), binned into k = floor(P phi); the credit uses
//   DeltaR' = DeltaR - m_k,   then   m_k += rho (DeltaR - m_k)      (rho = phase_rate)
// in place of DeltaR above, m_k being the running mean of DeltaR of the actions in bin k.
//   g_s  = max(g_min, g_s - eta_s)   each time s wins (a linear decay, slope eta_s)
// Lattice distance d: Chebyshev max(|dr|, |dc|) (a square neighbourhood) or Euclidean.
// Schedule: every K iterations (an epoch) eta_in, eta_out and r move from their initial
// to their final values over `epochs` epochs, linearly or geometrically, then hold.
// Never-ending learning keeps learning after that with rates, radius and gain held at
// least at the plasticity floor, so that the map can follow a new disturbance.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/state_io.h"

namespace mmc::motormap {

enum class Schedule { kLinear, kExponential };
inline constexpr Names<Schedule, 2> kScheduleNames = {{{Schedule::kLinear, "linear"},
                                                       {Schedule::kExponential, "exponential"}}};
enum class LatticeMetric { kChebyshev, kEuclidean };
inline constexpr Names<LatticeMetric, 2> kLatticeMetricNames = {{{LatticeMetric::kChebyshev, "chebyshev"},
                                                                 {LatticeMetric::kEuclidean, "euclidean"}}};
enum class BaselineUpdate { kAlways, kOnUpdate };
inline constexpr Names<BaselineUpdate, 2> kBaselineUpdateNames = {{{BaselineUpdate::kAlways, "always"},
                                                                   {BaselineUpdate::kOnUpdate, "on_update"}}};

struct MotorMapParams {
  int rows = 30;
  int cols = 30;
  int n_in = 2;
  int n_out = 12;

  double eta_in = 1.0;             // initial input learning rate (Table 1)
  double eta_in_final = 0.05;
  double eta_out = 0.8;            // initial output learning rate (Table 1)
  double eta_out_final = 0.05;
  double radius = 10.0;            // initial neighbourhood radius, lattice cells (Table 1)
  double radius_final = 1.0;
  Schedule schedule = Schedule::kExponential;           // linear, or geometric
  LatticeMetric lattice_metric = LatticeMetric::kChebyshev;
  int iterations_per_epoch = 10;   // K: iterations between schedule steps
  int epochs = 1000;               // Table 1

  std::vector<double> alpha = {1.0, 1.0, 5.0};  // exploration amplitude pattern, output units
  double eta_s = 0.05;             // exploration gain decrement per win (Table 1)
  double explore_ref_reward = 0.0; // R_x: 0 = exploration independent of the reward
  bool antithetic = false;         // every second draw of lambda is minus the one before
  double gain_min = 0.1;           // exploration gain floor
  double sigma = 0.8;              // baseline rate (Table 1)
  BaselineUpdate baseline_update = BaselineUpdate::kAlways;
  int phase_bins = 0;              // P: bins of the phase credit (0 = the paper's DeltaR)
  double phase_rate = 0.05;        // rho: rate of each bin's running mean of DeltaR

  std::vector<double> input_scale = {1.0};        // per input (or one for all)
  std::vector<double> input_init_lo = {-1.0};     // initial w_in, uniform, per input
  std::vector<double> input_init_hi = {1.0};
  double output_init = 0.0;        // initial w_out uniform in [-this, this]
  // > 0: every output weight is kept in [-this, this] after each update (anti-windup: a
  // weight beyond the clamp its output meets downstream leaves exploration no effect to
  // learn from); 0: unbounded, as the paper's rule
  double output_limit = 0.0;

  // never-ending learning: the least plasticity kept
  double floor_eta_in = 0.05;
  double floor_eta_out = 0.2;
  double floor_radius = 3.0;
  double floor_gain = 0.5;

  std::uint64_t seed = 1;

  template <class V>
  void Visit(V& v) {
    v("rows", rows, Range{1, 1000}, kCount);
    v("cols", cols, Range{1, 1000}, kCount);
    v("n_in", n_in, Range{1, 64}, kCount);  // the winner search keeps the input on the stack
    v("n_out", n_out, Range{1, 256}, kCount);
    v("eta_in", eta_in, Range{0.0, 1.0}, kUnitless);
    v("eta_in_final", eta_in_final, Range{0.0, 1.0}, kUnitless);
    v("eta_out", eta_out, Range{0.0, 1.0}, kUnitless);
    v("eta_out_final", eta_out_final, Range{0.0, 1.0}, kUnitless);
    v("radius", radius, Range{0.0, 1000.0}, kUnitless);
    v("radius_final", radius_final, Range{0.0, 1000.0}, kUnitless);
    v("schedule", schedule, kScheduleNames);
    v("lattice_metric", lattice_metric, kLatticeMetricNames);
    v("iterations_per_epoch", iterations_per_epoch, Range{1, 1e6}, kCount);
    v("epochs", epochs, Range{1, 1e8}, kCount);
    v("alpha", alpha, Range{0.0, 1e6}, kOutputs);
    v("eta_s", eta_s, Range{0.0, 1.0}, kUnitless);
    v("explore_ref_reward", explore_ref_reward, Range{0.0, 1e9}, Fixed(kUnitless, "a reward, in its host's units"));
    v("antithetic", antithetic);
    v("gain_min", gain_min, Range{0.0, 1.0}, kUnitless);
    v("sigma", sigma, Range{0.0, 1.0}, kUnitless);
    v("baseline_update", baseline_update, kBaselineUpdateNames);
    v("phase_bins", phase_bins, Range{0, 10000}, kCount);
    v("phase_rate", phase_rate, Range{0.0, 1.0}, kUnitless);
    v("input_scale", input_scale, Range{1e-9, 1e9}, kInputs);
    v("input_init_lo", input_init_lo, Range{-1e9, 1e9}, kInputs);
    v("input_init_hi", input_init_hi, Range{-1e9, 1e9}, kInputs);
    v("output_init", output_init, Range{0.0, 1e6}, kOutputs);
    v("output_limit", output_limit, Range{0.0, 1e9}, kOutputs);
    v("floor_eta_in", floor_eta_in, Range{0.0, 1.0}, kUnitless);
    v("floor_eta_out", floor_eta_out, Range{0.0, 1.0}, kUnitless);
    v("floor_radius", floor_radius, Range{0.0, 1000.0}, kUnitless);
    v("floor_gain", floor_gain, Range{0.0, 1.0}, kUnitless);
    v("seed", seed);
  }
};

// Validates ranges and vector sizes (a per-input vector has n_in entries or one; alpha
// has 1, 3 (a force's x, y, z, repeated) or n_out). Throws ConfigError naming the field.
void ValidateParams(const MotorMapParams& p, const std::string& source);

// The paper's reward (eq. 2), with errors in degrees and degrees per second:
//   R = -e^2 - beta edot^2 / (e^4 + 1)
double PaperReward(double e_deg, double edot_deg_s, double beta = 0.001);

enum class Mode { kLearn, kDeploy, kNeverEnding };

// How well the input layer spans the inputs it is shown. For an input I with winner s,
// in the winner search's scaled units:
//   quantisation error  q = |I - w_in,s|
//   local spacing       h = mean over s's lattice neighbours n (4-neighbourhood) of
//                           |w_in,n - w_in,s|
// and I is covered when q <= h: it falls within one lattice spacing of the layer. A
// layer collapsed onto a small region leaves the inputs outside it uncovered.
struct Coverage {
  std::int64_t inputs = 0;
  std::int64_t covered = 0;
  double sum_quantisation = 0.0;

  double fraction() const { return inputs ? double(covered) / double(inputs) : 0.0; }
  double mean_quantisation() const { return inputs ? sum_quantisation / double(inputs) : 0.0; }
  template <class A>
  void State(A& ar) {
    ar(inputs)(covered)(sum_quantisation);
  }
};

class MotorMap {
 public:
  using Vector = Eigen::VectorXd;
  using ConstRef = Eigen::Ref<const Vector>;
  using Ref = Eigen::Ref<Vector>;
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // Allocates everything and draws the initial weights from params.seed.
  explicit MotorMap(const MotorMapParams& params);

  // Deploy: the winner's output, no noise and no update. Allocates nothing.
  void Lookup(ConstRef input, Ref output) const;

  // One learning iteration (call once per learning period). `reward` is R of the state
  // that `input` describes. It first credits the previous action with
  // DeltaR = reward - R_prev, then picks the winner for `input` and writes the perturbed
  // output to apply until the next call. `phase` in [0, 1) is the periodic task's phase
  // now, used with phase_bins > 0. Allocates nothing. In kDeploy mode it is Lookup.
  void Learn(ConstRef input, double reward, Ref output, double phase = 0.0);

  // Forgets the pending action (e.g. after the map was switched off for a while), so
  // the next Learn credits nothing.
  void ClearPending() { has_pending_ = false; }

  int Winner(ConstRef input) const;
  // Adds `input` to `coverage` (see Coverage). Allocates nothing.
  void Measure(ConstRef input, Coverage* coverage) const;

  void set_mode(Mode m) { mode_ = m; }
  Mode mode() const { return mode_; }

  const MotorMapParams& params() const { return params_; }
  int size() const { return params_.rows * params_.cols; }
  // Row i is neuron i = row * cols + col.
  const Matrix& input_weights() const { return w_in_; }
  const Matrix& output_weights() const { return w_out_; }
  const Vector& baselines() const { return baseline_; }
  // For warm starts and tests: set one neuron's weights.
  void SetNeuron(int i, ConstRef w_in, ConstRef w_out);
  const Vector& gains() const { return gain_; }
  // m_k of the phase credit, one per bin (empty with phase_bins 0).
  const Vector& phase_means() const { return phase_mean_; }

  std::int64_t iteration() const { return iteration_; }
  std::int64_t epoch() const { return epoch_; }
  std::int64_t updates() const { return updates_; }
  double eta_in_now() const { return eta_in_now_; }
  double eta_out_now() const { return eta_out_now_; }
  double radius_now() const { return radius_now_; }

  // Versioned binary file; see motor_map_file.cc for the layout. Throws std::runtime_error.
  void Save(const std::string& path) const;
  // Reads a file into a new map. Truncated, corrupt (checksum), wrong-magic or
  // wrong-version files throw std::runtime_error naming the file and the problem.
  static MotorMap Load(const std::string& path);
  // The same for a file's bytes; `path` names them in errors.
  static MotorMap Parse(const std::string& bytes, const std::string& path);
  // Reads a file's learned state into this map: weights, baselines, gains, the schedule's
  // progress and the random state. This map's parameters stay (the scenario's rates,
  // floors, exploration and input scales apply to a loaded map). A file of other
  // dimensions is an error too. On any error this map is left untouched.
  void LoadInto(const std::string& path);
  // Starts the exploration's random numbers over from `seed`: a map loaded from a file
  // otherwise draws on from where the run that saved it stopped.
  void Reseed(std::uint64_t seed);

  // One row per neuron: neuron,row,col,in_0..,out_0..,baseline,gain.
  void ExportCsv(const std::string& path) const;

  // Where the map learned, as the application records it (YAML text; for instance the
  // plant's load and the seconds of learning). Saved and loaded with the map, and carried
  // by LoadInto; the map itself never reads it. Empty for a fresh map and for files of
  // format version 1 and 2.
  const std::string& provenance() const { return provenance_; }
  void set_provenance(std::string yaml) { provenance_ = std::move(yaml); }

  // The checkpoint's fields (common/state_io.h): every learned value, the schedule's
  // progress, the action awaiting its reward and the random state; not the parameters.
  template <class A>
  void State(A& ar) {
    ar(mode_)(w_in_)(w_out_)(baseline_)(gain_)(iteration_)(epoch_)(updates_)(eta_in_now_)
        (eta_out_now_)(radius_now_)(has_pending_)(pending_winner_)(pending_reward_)
        (pending_in_)(pending_out_)(pending_bin_)(phase_mean_)(rng_)(normal_)(noise_)(mirror_next_);
    if constexpr (std::is_same_v<A, StateReader>) {
      if (w_in_.rows() != size() || w_in_.cols() != params_.n_in || w_out_.rows() != size() ||
          w_out_.cols() != params_.n_out || phase_mean_.size() != params_.phase_bins ||
          noise_.size() != params_.n_out) {
        ar.Fail("the checkpoint's map has other dimensions than the scenario's");
      }
      for (int i = 0; i < size(); ++i) RefreshSearch(i);
    }
  }

 private:
  // Sets params_ (validated) and everything derived from it (the search copy from w_in_).
  void Configure(const MotorMapParams& params);
  void AdvanceSchedule();
  void RefreshSearch(int neuron);
  double LatticeDistance(int a, int b) const;

  MotorMapParams params_;
  // the string choices of params_, decided once rather than per neighbour
  bool euclidean_ = false;
  bool exponential_ = true;
  bool baseline_always_ = true;
  Mode mode_ = Mode::kLearn;
  Matrix w_in_;   // size x n_in, neuron-major
  Matrix w_out_;  // size x n_out, neuron-major
  Vector baseline_;
  Vector gain_;
  Vector alpha_;           // n_out, the pattern expanded
  Vector inv_scale_;       // n_in, 1 / scale
  Eigen::MatrixXd search_; // size x n_in, column-major: w_in / scale, for the winner search

  std::int64_t iteration_ = 0;
  std::int64_t epoch_ = 0;
  std::int64_t updates_ = 0;
  double eta_in_now_ = 0, eta_out_now_ = 0, radius_now_ = 0;

  // the action awaiting its reward
  bool has_pending_ = false;
  int pending_winner_ = -1;
  double pending_reward_ = 0;
  Vector pending_in_, pending_out_;
  int pending_bin_ = 0;
  Vector phase_mean_;  // phase_bins
  Vector noise_;       // n_out: lambda of the last action
  bool mirror_next_ = false;  // antithetic: the next action takes -noise_

  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::string provenance_;
};

}  // namespace mmc::motormap
