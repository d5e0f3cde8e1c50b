#include "motormap/motor_map.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <thread>

#include "support/test_dir.h"

namespace mmc::motormap {
namespace {

using Vector = MotorMap::Vector;

MotorMapParams SmallParams() {
  MotorMapParams p;
  p.rows = 5;
  p.cols = 6;
  p.n_in = 2;
  p.n_out = 3;
  p.alpha = {1.0, 2.0, 3.0};
  p.radius = 1.0;
  p.radius_final = 1.0;
  p.iterations_per_epoch = 4;
  p.epochs = 10;
  p.output_init = 0.5;
  p.seed = 11;
  return p;
}

// ---------------------------------------------------------------- one iteration by hand

TEST(MotorMapTest, WinnerIsTheNearestNeuronInScaledInputSpace) {
  MotorMapParams p = SmallParams();
  p.input_scale = {1.0, 10.0};
  const MotorMap m(p);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector in = Vector::NullaryExpr(2, [&] { return u(rng); });
    int best = -1;
    double best_d = 1e300;
    for (int i = 0; i < m.size(); ++i) {
      const double d0 = in[0] - m.input_weights()(i, 0), d1 = (in[1] - m.input_weights()(i, 1)) / 10;
      if (d0 * d0 + d1 * d1 < best_d) best_d = d0 * d0 + d1 * d1, best = i;
    }
    EXPECT_EQ(m.Winner(in), best);
  }
}

TEST(MotorMapTest, OneIterationMatchesEquationsThreeToFive) {
  MotorMapParams p = SmallParams();
  MotorMap m(p);
  const Vector in1 = (Vector(2) << 0.3, -0.2).finished();
  const Vector in2 = (Vector(2) << -0.7, 0.9).finished();
  // make an interior neuron, (2, 3), the winner
  const int s = 2 * p.cols + 3;
  m.SetNeuron(s, in1, m.output_weights().row(s).transpose());
  ASSERT_EQ(m.Winner(in1), s);
  const MotorMap::Matrix w_in0 = m.input_weights(), w_out0 = m.output_weights();
  Vector o1(3), o2(3);

  // the first call only acts: O = w_out,s + g alpha lambda, and nothing is learned yet
  m.Learn(in1, -4.0, o1);
  EXPECT_EQ(m.input_weights(), w_in0);
  EXPECT_EQ(m.output_weights(), w_out0);
  EXPECT_NEAR(m.gains()[s], 1.0 - p.eta_s, 1e-15);  // the winner's gain decays on its win

  // the reward rose by 1.5 > b_s = 0: the 3x3 (Chebyshev radius 1) block around s learns
  m.Learn(in2, -2.5, o2);
  const int rs = s / p.cols, cs = s % p.cols;
  int changed = 0;
  for (int i = 0; i < m.size(); ++i) {
    const bool inside = std::max(std::abs(i / p.cols - rs), std::abs(i % p.cols - cs)) <= 1;
    const Eigen::RowVectorXd want_in =
        inside ? Eigen::RowVectorXd(w_in0.row(i) + p.eta_in * (in1.transpose() - w_in0.row(i)))
               : Eigen::RowVectorXd(w_in0.row(i));
    const Eigen::RowVectorXd want_out =
        inside ? Eigen::RowVectorXd(w_out0.row(i) + p.eta_out * (o1.transpose() - w_out0.row(i)))
               : Eigen::RowVectorXd(w_out0.row(i));
    EXPECT_LT((m.input_weights().row(i) - want_in).norm(), 1e-15) << i;
    EXPECT_LT((m.output_weights().row(i) - want_out).norm(), 1e-15) << i;
    changed += inside;
  }
  EXPECT_EQ(changed, 9);
  EXPECT_EQ(m.updates(), 1);
  EXPECT_NEAR(m.baselines()[s], p.sigma * 1.5, 1e-15);  // eq. 5 from b = 0
}

TEST(MotorMapTest, AnOutputLimitKeepsEveryWeightWithinIt) {
  // a reward that grows with the first output: learning pushes that weight up without end
  auto run = [](double limit) {
    MotorMapParams p = SmallParams();
    p.output_limit = limit;
    p.epochs = 1000;
    MotorMap m(p);
    Vector o = Vector::Zero(3);
    for (int i = 0; i < 400; ++i) m.Learn(Vector::Zero(2), o[0], o);
    return m.output_weights();
  };
  const MotorMap::Matrix free = run(0.0), limited = run(2.0);
  EXPECT_GT(free.col(0).maxCoeff(), 5.0);  // measured 9.66
  EXPECT_LE(limited.cwiseAbs().maxCoeff(), 2.0);
  EXPECT_GT(limited.col(0).maxCoeff(), 1.9);   // it still learns up to the limit
}

TEST(MotorMapTest, NoUpdateWhenRewardIncreaseIsBelowTheBaseline) {
  MotorMapParams p = SmallParams();
  p.baseline_update = BaselineUpdate::kOnUpdate;
  MotorMap m(p);
  const Vector in = (Vector(2) << 0.1, 0.1).finished();
  Vector o(3);
  m.Learn(in, -1.0, o);
  const MotorMap::Matrix w_out0 = m.output_weights();
  m.Learn(in, -1.2, o);  // DeltaR = -0.2 < b = 0
  EXPECT_EQ(m.output_weights(), w_out0);
  EXPECT_EQ(m.updates(), 0);
  EXPECT_EQ(m.baselines()[m.Winner(in)], 0.0);  // on_update: the baseline holds too
}

TEST(MotorMapTest, EuclideanNeighbourhoodIsADisc) {
  MotorMapParams p = SmallParams();
  p.rows = p.cols = 9;
  p.radius = p.radius_final = 2.0;
  p.lattice_metric = LatticeMetric::kEuclidean;
  p.eta_in = 0.5;
  MotorMap m(p);
  // put the winner at the centre cell
  for (int i = 0; i < m.size(); ++i) {
    m.SetNeuron(i, Vector::Constant(2, i == 40 ? 0.0 : 10.0), Vector::Zero(3));
  }
  const MotorMap::Matrix w0 = m.input_weights();
  Vector o(3);
  m.Learn(Vector::Zero(2), -1.0, o);
  m.Learn(Vector::Zero(2), 0.0, o);
  int changed = 0;
  for (int i = 0; i < m.size(); ++i) changed += (m.input_weights().row(i) != w0.row(i));
  EXPECT_EQ(changed, 12);  // cells within distance 2 of the centre, bar the centre itself
}

TEST(MotorMapTest, SchedulesStepEveryKIterations) {
  MotorMapParams p = SmallParams();
  p.radius = 8.0;
  p.radius_final = 1.0;
  p.schedule = Schedule::kLinear;
  MotorMap m(p);
  Vector o(3);
  for (int i = 0; i < 3; ++i) m.Learn(Vector::Zero(2), 0.0, o);
  EXPECT_EQ(m.epoch(), 0);
  EXPECT_DOUBLE_EQ(m.radius_now(), 8.0);
  m.Learn(Vector::Zero(2), 0.0, o);
  EXPECT_EQ(m.epoch(), 1);
  EXPECT_NEAR(m.radius_now(), 8.0 - 7.0 / 10, 1e-12);
  EXPECT_NEAR(m.eta_out_now(), 0.8 + (0.05 - 0.8) / 10, 1e-12);
  for (int i = 0; i < 100; ++i) m.Learn(Vector::Zero(2), 0.0, o);
  EXPECT_EQ(m.epoch(), 26);
  EXPECT_DOUBLE_EQ(m.radius_now(), 1.0);  // holds at the final value after `epochs`

  p.schedule = Schedule::kExponential;
  MotorMap e(p);
  for (int i = 0; i < 20; ++i) e.Learn(Vector::Zero(2), 0.0, o);
  EXPECT_NEAR(e.radius_now(), 8.0 * std::pow(1.0 / 8.0, 5.0 / 10), 1e-12);
}

TEST(MotorMapTest, ExplorationNoiseHasTheAlphaAmplitudes) {
  MotorMapParams p = SmallParams();
  p.eta_s = 0.0;  // keep the gain at 1
  p.eta_in = p.eta_out = p.eta_in_final = p.eta_out_final = 0.0;
  MotorMap m(p);
  const Vector in = Vector::Zero(2);
  const int s = m.Winner(in);
  Vector o(3), sum = Vector::Zero(3), sq = Vector::Zero(3);
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    m.Learn(in, 0.0, o);
    const Vector d = o - m.output_weights().row(s).transpose();
    sum += d;
    sq += d.cwiseProduct(d);
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sum[k] / n, 0.0, 0.05 * p.alpha[k]);
    EXPECT_NEAR(std::sqrt(sq[k] / n), p.alpha[k], 0.03 * p.alpha[k]);
  }
}

TEST(MotorMapTest, ScaledExplorationShrinksWithTheError) {
  MotorMapParams p = SmallParams();
  MotorMap paper(p);
  p.explore_ref_reward = 4.0;
  MotorMap scaled(p);  // the same seed: the same weights and the same draws
  const Vector in = Vector::Zero(2);
  const Vector w = paper.output_weights().row(paper.Winner(in)).transpose();
  Vector o_paper(3), o_scaled(3);
  // R = -1 against R_x = 4: half the amplitude
  paper.Learn(in, -1.0, o_paper);
  scaled.Learn(in, -1.0, o_scaled);
  EXPECT_LT(((o_scaled - w) - 0.5 * (o_paper - w)).norm(), 1e-12);
  EXPECT_GT((o_paper - w).norm(), 0.1);
  // a map with no error left explores no more; a large error gets the full amplitude
  MotorMap calm(p), wild(p);
  Vector o(3);
  calm.Learn(in, 0.0, o);
  EXPECT_EQ(o, w);
  wild.Learn(in, -100.0, o);
  EXPECT_LT((o - o_paper).norm(), 1e-12);
}

TEST(MotorMapTest, AntitheticNoiseAlternatesWithItsNegative) {
  MotorMapParams p = SmallParams();
  p.eta_s = 0.0;  // keep the gain at 1
  p.eta_in = p.eta_out = p.eta_in_final = p.eta_out_final = 0.0;
  p.antithetic = true;
  MotorMap m(p);
  const Vector in = Vector::Zero(2);
  const Vector w = m.output_weights().row(m.Winner(in)).transpose();
  Vector o(3);
  std::vector<Vector> noise;
  for (int i = 0; i < 6; ++i) {
    m.Learn(in, 0.0, o);
    noise.push_back(o - w);
  }
  for (int i = 0; i < 6; i += 2) {
    EXPECT_GT(noise[i].norm(), 0.1);
    EXPECT_LT((noise[i + 1] + noise[i]).norm(), 1e-12) << "draw " << i + 1 << " mirrors draw " << i;
  }
  // each pair draws afresh
  EXPECT_GT((noise[2] - noise[0]).norm(), 0.1);
  EXPECT_GT((noise[2] + noise[0]).norm(), 0.1);
}

// ---------------------------------------------------------------- modes

TEST(MotorMapTest, DeployIsAStaticNoiselessLookup) {
  MotorMap m(SmallParams());
  m.set_mode(Mode::kDeploy);
  const MotorMap::Matrix w0 = m.output_weights();
  const Vector in = (Vector(2) << 0.2, 0.4).finished();
  Vector a(3), b(3);
  m.Learn(in, -1.0, a);
  m.Learn(in, 5.0, b);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, w0.row(m.Winner(in)).transpose());
  EXPECT_EQ(m.output_weights(), w0);
  EXPECT_EQ(m.iteration(), 0);
}

// ---------------------------------------------------------------- the toy plant

// A 1-DoF pitch-like plant: J th'' = -c th' + PD + tau_bias - L f, with the map's force f
// pushing against the bias through a lever L. The map learns at 100 Hz; the plant is
// integrated at 1 kHz. Returns the mean pitch error in degrees over the last `tail`
// learning periods of a deployed phase that follows `learn_iters` learning iterations.
struct ToyPlant {
  double inertia = 0.3, damping = 1.0, kp = 50.0, kd = 5.0, lever = 0.19;
  double bias = 4.0;  // N m: a steady error of bias / kp = 4.6 deg without the map
  double th = 0.0, w = 0.0;
  void Settle() { th = bias / kp, w = 0.0; }
  Vector Input() const { return (Vector(2) << th * 57.29578, w * 57.29578).finished(); }
  void Advance(double force) {
    for (int k = 0; k < 10; ++k) {
      const double tau = -kp * th - (kd + damping) * w + bias - lever * force;
      w += 0.001 * tau / inertia;
      th += 0.001 * w;
    }
  }
};

MotorMapParams ToyParams(std::uint64_t seed, int iterations) {
  MotorMapParams p;
  p.n_out = 1;
  p.alpha = {5.0};
  p.input_init_lo = {-5.0, -30.0};
  p.input_init_hi = {5.0, 30.0};
  p.epochs = iterations / p.iterations_per_epoch;
  p.seed = seed;
  return p;
}

double RunToy(MotorMap& m, ToyPlant& plant, int iterations, Mode mode) {
  m.set_mode(mode);
  Vector f(1);
  double sum = 0;
  int n = 0;
  for (int i = 0; i < iterations; ++i) {
    const Vector in = plant.Input();
    m.Learn(in, PaperReward(in[0], in[1]), f);
    plant.Advance(f[0]);
    if (i >= iterations / 2) sum += plant.th * 57.29578, ++n;
  }
  return sum / n;
}

constexpr int kToyIterations = 3000;  // 30 s of learning at 100 Hz

TEST(MotorMapToyTest, LearnsToCancelAnUnknownBias) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    ToyPlant plant;
    plant.Settle();
    const double before = plant.th * 57.29578;
    MotorMap m(ToyParams(seed, kToyIterations));
    RunToy(m, plant, kToyIterations, Mode::kLearn);
    const double after = RunToy(m, plant, 400, Mode::kDeploy);
    EXPECT_LT(std::abs(after), 0.1 * std::abs(before)) << "seed " << seed;
  }
}

TEST(MotorMapToyTest, InputWeightsOrderOverTheVisitedRegion) {
  ToyPlant plant;
  plant.Settle();
  MotorMap m(ToyParams(3, kToyIterations));
  // record the visited inputs while learning
  m.set_mode(Mode::kLearn);
  std::vector<Vector> visited;
  Vector f(1);
  for (int i = 0; i < kToyIterations; ++i) {
    const Vector in = plant.Input();
    visited.push_back(in);
    m.Learn(in, PaperReward(in[0], in[1]), f);
    plant.Advance(f[0]);
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
  for (const Vector& v : visited) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Eigen::Vector2d margin = 0.1 * (hi - lo);
  int inside = 0;
  for (int i = 0; i < m.size(); ++i) {
    const Eigen::Vector2d w = m.input_weights().row(i).transpose();
    inside += ((w.array() >= (lo - margin).array()) && (w.array() <= (hi + margin).array())).all();
  }
  // the initial weights filled a box far larger than the visited region
  EXPECT_GT(inside, 0.9 * m.size());
  // topology: lattice neighbours sit closer in input space than random pairs do
  std::mt19937 rng(1);
  std::uniform_int_distribution<int> any(0, m.size() - 1);
  double neighbour = 0, random = 0;
  int nn = 0;
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c + 1 < 30; ++c, ++nn) {
      neighbour += (m.input_weights().row(r * 30 + c) - m.input_weights().row(r * 30 + c + 1)).norm();
      random += (m.input_weights().row(any(rng)) - m.input_weights().row(any(rng))).norm();
    }
  }
  EXPECT_LT(neighbour, 0.5 * random);
}

TEST(MotorMapTest, CoverageCountsInputsWithinOneLatticeSpacingOfTheirWinner) {
  // a 5 x 6 layer on a regular grid of spacing 1 x 2 (input 1 in units of 2: scale 2)
  MotorMapParams p = SmallParams();
  p.input_scale = {1.0, 2.0};
  MotorMap m(p);
  for (int i = 0; i < m.size(); ++i) {
    Vector w_in(2);
    w_in << i / p.cols, 2.0 * (i % p.cols);
    m.SetNeuron(i, w_in, m.output_weights().row(i).transpose());
  }
  Coverage c;
  Vector in(2);
  in << 2.3, 4.6;  // 0.3 from neuron (2, 2) in x, 0.6 / 2 = 0.3 in y: q = 0.42 <= spacing 1
  m.Measure(in, &c);
  in << 4.5, 10.0;  // past the last row by 0.5: still within a spacing
  m.Measure(in, &c);
  in << 7.0, 4.0;  // 3 spacings beyond the layer's edge
  m.Measure(in, &c);
  in << 2.0, 30.0;  // 10 spacings beyond, in the scaled input
  m.Measure(in, &c);
  EXPECT_EQ(c.inputs, 4);
  EXPECT_EQ(c.covered, 2);
  EXPECT_DOUBLE_EQ(c.fraction(), 0.5);
  EXPECT_NEAR(c.mean_quantisation(), (std::hypot(0.3, 0.3) + 0.5 + 3.0 + 10.0) / 4.0, 1e-12);
}

TEST(MotorMapToyTest, WithoutABiasTheOutputStaysNearZero) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    ToyPlant plant;
    plant.bias = 0.0;
    MotorMap m(ToyParams(seed, kToyIterations));
    RunToy(m, plant, kToyIterations, Mode::kLearn);
    const double err = RunToy(m, plant, 400, Mode::kDeploy);
    Vector f(1);
    m.Lookup(plant.Input(), f);
    // cancelling the 4 N m bias takes 21 N; with none, the map should add far less
    EXPECT_LT(std::abs(f[0]), 3.0) << "seed " << seed;
    EXPECT_LT(std::abs(err), 0.1) << "seed " << seed;
  }
}

TEST(MotorMapToyTest, NeverEndingLearningFollowsANewDisturbance) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    ToyPlant plant;
    plant.Settle();
    MotorMap m(ToyParams(seed, kToyIterations));
    RunToy(m, plant, kToyIterations, Mode::kLearn);
    plant.bias = -3.0;  // the load moves: the lean flips
    const double stale = RunToy(m, plant, 300, Mode::kDeploy);
    EXPECT_LT(stale, -0.5 * 3.0 / 50.0 * 57.29578);  // the old map does not fit
    RunToy(m, plant, kToyIterations, Mode::kNeverEnding);
    const double adapted = RunToy(m, plant, 400, Mode::kDeploy);
    EXPECT_LT(std::abs(adapted), 0.2 * std::abs(stale)) << "seed " << seed;
  }
}

// A task whose reward swings with its period, R_k = 10 sin(2 pi phi_k) - (O_k-1 - 3)^2: the
// action's part is small against the period's, which the phase credit learns to discount.
double PeriodicTaskError(int phase_bins, std::uint64_t seed) {
  MotorMapParams p;
  p.rows = p.cols = 3;
  p.n_in = 1;
  p.n_out = 1;
  p.alpha = {1.0};
  p.input_init_lo = p.input_init_hi = {0.0};
  p.eta_out = 0.3;
  p.radius = p.radius_final = 1.0;
  p.epochs = 400;
  p.phase_bins = phase_bins;
  p.phase_rate = 0.1;
  p.seed = seed;
  MotorMap m(p);
  m.set_mode(Mode::kNeverEnding);
  constexpr int kPeriod = 8;
  const Vector in = Vector::Zero(1);
  Vector o = Vector::Zero(1);
  for (int k = 0; k < 4000; ++k) {
    const double phase = double(k % kPeriod) / kPeriod;
    m.Learn(in, 10.0 * std::sin(2.0 * M_PI * phase) - (o[0] - 3.0) * (o[0] - 3.0), o, phase);
  }
  return std::abs(m.output_weights().mean() - 3.0);
}

TEST(MotorMapTest, PhaseCreditFindsTheOptimumUnderAPeriodicReward) {
  double paper = 0.0, phased = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    paper += PeriodicTaskError(0, seed) / 10;
    phased += PeriodicTaskError(8, seed) / 10;
  }
  // measured: 0.65 with the paper's DeltaR, 0.16 with 8 phase bins
  EXPECT_LT(phased, 0.4);
  EXPECT_LT(phased, 0.5 * paper);
  EXPECT_GT(paper, 0.3);
}

// ---------------------------------------------------------------- determinism, files

// A map of `seed` that learned the settled toy plant for `steps` steps.
MotorMap TrainedToyMap(std::uint64_t seed, int steps) {
  ToyPlant plant;
  plant.Settle();
  MotorMap m(ToyParams(seed, steps));
  RunToy(m, plant, steps, Mode::kLearn);
  return m;
}

TEST(MotorMapTest, SameSeedAndInputsGiveBitIdenticalWeights) {
  auto train = [](std::uint64_t seed) { return TrainedToyMap(seed, 500); };
  const MotorMap a = train(7), b = train(7), c = train(8);
  EXPECT_EQ(a.input_weights(), b.input_weights());
  EXPECT_EQ(a.output_weights(), b.output_weights());
  EXPECT_EQ(a.baselines(), b.baselines());
  EXPECT_NE(a.output_weights(), c.output_weights());
}

// A saved file's bytes with the checksum made anew.
std::vector<char> Rehashed(std::vector<char> b) {
  const std::uint64_t hash = Fnv1a(b.data(), b.size() - sizeof(hash));
  std::memcpy(b.data() + b.size() - sizeof(hash), &hash, sizeof(hash));
  return b;
}

// Where a version 3 file's provenance length lies: after the header (28 bytes) and the
// parameters' length and text.
std::size_t ProvenanceAt(const std::vector<char>& b) {
  std::uint64_t params = 0;
  std::memcpy(&params, b.data() + 28, sizeof(params));
  return 28 + sizeof(params) + params;
}

// A version 3 file with an empty provenance as the older `version` wrote it: no
// provenance field (a map without phase bins has no phase means either).
std::vector<char> OlderVersion(std::vector<char> b, char version) {
  const auto at = b.begin() + static_cast<std::ptrdiff_t>(ProvenanceAt(b));
  EXPECT_TRUE(std::all_of(at, at + 8, [](char c) { return c == 0; })) << "a provenance is set";
  b.erase(at, at + 8);
  b[8] = version;
  return Rehashed(std::move(b));
}

class MotorMapFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = dir_ / "map.bin";
    map_ = std::make_unique<MotorMap>(TrainedToyMap(5, 300));
    map_->Save(path_);
    std::ifstream f(path_, std::ios::binary);
    bytes_.assign(std::istreambuf_iterator<char>(f), {});
  }
  void WriteBytes(const std::vector<char>& b) {
    std::ofstream(path_, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  std::string LoadError() {
    try {
      MotorMap::Load(path_);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  const mmc::testing::TestDir dir_;
  std::string path_;
  std::unique_ptr<MotorMap> map_;
  std::vector<char> bytes_;
};

TEST_F(MotorMapFileTest, RoundTripRestoresWeightsScheduleAndRandomState) {
  const MotorMap back = MotorMap::Load(path_);
  EXPECT_EQ(back.input_weights(), map_->input_weights());
  EXPECT_EQ(back.output_weights(), map_->output_weights());
  EXPECT_EQ(back.baselines(), map_->baselines());
  EXPECT_EQ(back.gains(), map_->gains());
  EXPECT_EQ(back.iteration(), map_->iteration());
  EXPECT_EQ(back.epoch(), map_->epoch());
  EXPECT_EQ(back.radius_now(), map_->radius_now());
  EXPECT_EQ(back.params().seed, 5u);
  // learning on from the file continues exactly as the original does
  MotorMap a = *map_, b = back;
  a.ClearPending();
  b.ClearPending();
  ToyPlant pa, pb;
  pa.Settle(), pb.Settle();
  RunToy(a, pa, 200, Mode::kLearn);
  RunToy(b, pb, 200, Mode::kLearn);
  EXPECT_EQ(a.output_weights(), b.output_weights());
}

// The child of the kill test below: saves the fixture's map and the other map in turn
// into $MMC_SAVE_FOREVER until it is killed. It runs only when that test starts it, and
// writes nothing else (killed, it could not remove a folder of its own).
TEST(MotorMapFileChild, DISABLED_SavesTwoMapsForever) {
  const char* path = std::getenv("MMC_SAVE_FOREVER");
  if (!path) GTEST_SKIP() << "started by MotorMapFileTest.AKillWhileSavingLeavesTheOldOrTheNewFile";
  const MotorMap mine = TrainedToyMap(5, 300), other = TrainedToyMap(6, 300);
  for (;;) {
    mine.Save(path);
    other.Save(path);
  }
}

// A child process (this binary, exec'd: a fresh process) saves two different maps in
// turn, as fast as it can, and is killed with SIGKILL at seeded random instants: each
// time, the file must be one of the two maps whole. Many kills land inside a save (a
// .tmp is left): a file written in place would then be truncated.
TEST_F(MotorMapFileTest, AKillWhileSavingLeavesTheOldOrTheNewFile) {
  const MotorMap other = TrainedToyMap(6, 300);
  const std::string target = path_ + ".target";
  other.Save(target);
  std::ifstream f(target, std::ios::binary);
  const std::vector<char> other_bytes((std::istreambuf_iterator<char>(f)), {});
  ASSERT_NE(other_bytes, bytes_);
  setenv("MMC_SAVE_FOREVER", target.c_str(), 1);
  std::mt19937 rng(11);
  int inside_a_save = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      execl("/proc/self/exe", "motormap_test", "--gtest_also_run_disabled_tests",
            "--gtest_filter=MotorMapFileChild.DISABLED_SavesTwoMapsForever", nullptr);
      _exit(127);
    }
    // wait for the child's first save, then a random instant
    const auto t0 = std::chrono::steady_clock::now();
    while (!std::filesystem::exists(target + ".tmp") &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20)) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    std::this_thread::sleep_for(std::chrono::microseconds(2000 + rng() % 20000));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child exited on its own: " << status;
    std::ifstream now(target, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(now)), {});
    EXPECT_TRUE(bytes == bytes_ || bytes == other_bytes) << "trial " << trial << ": " << bytes.size() << " bytes";
    EXPECT_NO_THROW(MotorMap::Load(target));
    inside_a_save += std::filesystem::exists(target + ".tmp");
    std::filesystem::remove(target + ".tmp");
  }
  unsetenv("MMC_SAVE_FOREVER");
  EXPECT_GE(inside_a_save, 4);  // measured 17 to 20 of 40, and 7 to 9 under the sanitizers
}

TEST_F(MotorMapFileTest, LoadingIntoAMapKeepsItsParameters) {
  MotorMapParams mine = map_->params();
  mine.floor_gain = 0.9;
  mine.input_scale = {1.0, 10.0};
  MotorMap m(mine);
  m.LoadInto(path_);
  // the learned state is the file's; the rates, floors and scales are this map's
  EXPECT_EQ(m.output_weights(), map_->output_weights());
  EXPECT_EQ(m.iteration(), map_->iteration());
  EXPECT_EQ(m.params().floor_gain, 0.9);
  // the winner search uses this map's scales, not the file's (1, 1): over inputs where
  // the two disagree, it picks the neuron nearest in (1, 10)-scaled units
  auto nearest = [&](const Vector& in, double scale_1) {
    int best = 0;
    double best_d = 1e300;
    for (int i = 0; i < m.size(); ++i) {
      const Vector d = in - m.input_weights().row(i).transpose();
      const double di = d[0] * d[0] + d[1] * d[1] / (scale_1 * scale_1);
      if (di < best_d) best = i, best_d = di;
    }
    return best;
  };
  int disagreeing = 0;
  for (double x = -1.0; x <= 1.0; x += 0.25) {
    const Vector in = (Vector(2) << x, -0.5 * x + 0.3).finished();
    if (nearest(in, 10.0) == nearest(in, 1.0)) continue;
    ++disagreeing;
    EXPECT_EQ(m.Winner(in), nearest(in, 10.0)) << x;
  }
  EXPECT_GT(disagreeing, 0);
}

TEST_F(MotorMapFileTest, PhaseMeansRoundTripAndVersionOneFilesLoad) {
  MotorMapParams p = ToyParams(5, 300);
  p.phase_bins = 4;
  MotorMap m(p);
  Vector o(1);
  for (int k = 0; k < 40; ++k) m.Learn(Vector::Constant(2, 0.1 * k), -0.01 * k * k, o, 0.25 * (k % 4));
  ASSERT_GT(m.phase_means().cwiseAbs().minCoeff(), 0.0);
  m.Save(path_);
  EXPECT_EQ(MotorMap::Load(path_).phase_means(), m.phase_means());
  // into a map with other bins, the means start over
  MotorMapParams other = p;
  other.phase_bins = 3;
  MotorMap into(other);
  into.LoadInto(path_);
  EXPECT_EQ(into.phase_means(), Vector::Zero(3));
  EXPECT_EQ(into.output_weights(), m.output_weights());

  // version 1 had no phase credit: the fixture's map without bins, re-labelled
  WriteBytes(OlderVersion(bytes_, 1));
  EXPECT_EQ(MotorMap::Load(path_).output_weights(), map_->output_weights());
}

TEST_F(MotorMapFileTest, TheProvenanceIsSavedLoadedAndCarriedIntoAMap) {
  EXPECT_EQ(map_->provenance(), "");
  const std::string yaml = "load: {front_leg_mass_scale: 2}\nlearned_s: 100\n";
  map_->set_provenance(yaml);
  map_->Save(path_);
  const MotorMap back = MotorMap::Load(path_);
  EXPECT_EQ(back.provenance(), yaml);
  EXPECT_EQ(back.output_weights(), map_->output_weights());
  MotorMap into(map_->params());
  into.LoadInto(path_);
  EXPECT_EQ(into.provenance(), yaml);
  // a version 2 file (no provenance) loads with none, its weights whole
  WriteBytes(OlderVersion(bytes_, 2));
  EXPECT_EQ(MotorMap::Load(path_).provenance(), "");
  EXPECT_EQ(MotorMap::Load(path_).output_weights(), map_->output_weights());
  // a provenance longer than the file is a truncation, named
  std::vector<char> b = bytes_;
  const std::size_t at = ProvenanceAt(b);
  const std::uint64_t huge = 1ull << 40;
  std::memcpy(b.data() + at, &huge, sizeof(huge));
  WriteBytes(Rehashed(b));
  EXPECT_NE(LoadError().find("truncated"), std::string::npos) << LoadError();
}

TEST_F(MotorMapFileTest, BadFilesAreClearErrors) {
  WriteBytes(std::vector<char>(bytes_.begin(), bytes_.begin() + bytes_.size() / 2));
  EXPECT_NE(LoadError().find("checksum"), std::string::npos) << LoadError();
  WriteBytes(std::vector<char>(bytes_.begin(), bytes_.begin() + 10));
  EXPECT_NE(LoadError().find("truncated"), std::string::npos) << LoadError();
  std::vector<char> b = bytes_;
  b[b.size() / 2] ^= 0x40;
  WriteBytes(b);
  EXPECT_NE(LoadError().find("corrupt"), std::string::npos) << LoadError();
  b = bytes_;
  b[0] = 'X';
  WriteBytes(b);
  EXPECT_NE(LoadError().find("bad magic"), std::string::npos) << LoadError();
  b = bytes_;
  b[8] = 9;
  WriteBytes(b);
  EXPECT_NE(LoadError().find("unsupported format version 9"), std::string::npos) << LoadError();
  std::remove(path_.c_str());
  EXPECT_NE(LoadError().find("no such file"), std::string::npos) << LoadError();
}

TEST_F(MotorMapFileTest, WrongDimensionsLeaveTheMapUntouched) {
  MotorMapParams p = ToyParams(5, 300);
  p.n_out = 2;
  p.alpha = {1.0};
  MotorMap other(p);
  const MotorMap::Matrix before = other.output_weights();
  try {
    other.LoadInto(path_);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1 outputs; expected 30x30 with 2 and 2"), std::string::npos) << e.what();
  }
  EXPECT_EQ(other.output_weights(), before);
  WriteBytes(std::vector<char>(bytes_.begin(), bytes_.end() - 3));
  EXPECT_THROW(map_->LoadInto(path_), std::runtime_error);
}

TEST_F(MotorMapFileTest, CsvExportHasOneRowPerNeuron) {
  const std::string csv = path_ + ".csv";
  map_->ExportCsv(csv);
  std::ifstream f(csv);
  std::string header, line;
  std::getline(f, header);
  EXPECT_EQ(header, "neuron,row,col,in_0,in_1,out_0,baseline,gain");
  int rows = 0;
  while (std::getline(f, line)) ++rows;
  EXPECT_EQ(rows, 900);
}

TEST(MotorMapParamsTest, InvalidParamsAreRejected) {
  MotorMapParams p;
  p.alpha = {1.0, 1.0, 1.0, 1.0, 1.0};  // 5 does not divide 12
  EXPECT_THROW(MotorMap{p}, ConfigError);
  p = MotorMapParams{};
  p.sigma = std::nan("");
  EXPECT_THROW(MotorMap{p}, ConfigError);
  p = MotorMapParams{};
  p.input_scale = {1.0, 2.0, 3.0};
  EXPECT_THROW(MotorMap{p}, ConfigError);
  p = MotorMapParams{};
  p.input_init_lo = {2.0};
  p.input_init_hi = {1.0};
  EXPECT_THROW(MotorMap{p}, ConfigError);
}

TEST(PaperRewardTest, MatchesEquationTwo) {
  EXPECT_DOUBLE_EQ(PaperReward(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(PaperReward(2.0, 10.0), -4.0 - 0.001 * 100.0 / 17.0);
  EXPECT_DOUBLE_EQ(PaperReward(0.0, 10.0, 0.01), -1.0);
}

}  // namespace
}  // namespace mmc::motormap
