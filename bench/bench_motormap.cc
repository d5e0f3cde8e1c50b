// The motor map's cost: the library's deploy lookup and one learning iteration (30x30, 12
// outputs, 2 or 4 inputs), and the attitude compensator's whole update per layout.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include "control/gait/gait.h"
#include "compensators/motor_map/attitude_motor_map.h"
#include "motormap/motor_map.h"

namespace mmc::motormap {
namespace {

MotorMapParams RobotShaped(int n_in) {
  MotorMapParams p;
  p.n_in = n_in;
  p.input_init_lo = {-5.0};
  p.input_init_hi = {5.0};
  return p;
}

// An input like the robot's: errors of a few degrees, rates five times larger.
void Draw(std::mt19937* rng, MotorMap::Vector* in) {
  std::normal_distribution<double> n(0.0, 3.0);
  for (int k = 0; k < in->size(); ++k) (*in)[k] = (k % 2 ? 5.0 : 1.0) * n(*rng);
}

// Arg: the number of inputs.
void BM_Lookup(benchmark::State& st) {
  const int n_in = static_cast<int>(st.range(0));
  const MotorMap m(RobotShaped(n_in));
  MotorMap::Vector in(n_in), out(12);
  std::mt19937 rng(1);
  for (auto _ : st) {
    Draw(&rng, &in);
    m.Lookup(in, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_Lookup)->Arg(2)->Arg(4);

// Args: the neighbourhood radius, held (10 at the start, 1 at the end), and the inputs.
void BM_Learn(benchmark::State& st) {
  const int n_in = static_cast<int>(st.range(1));
  MotorMapParams p = RobotShaped(n_in);
  p.radius = p.radius_final = static_cast<double>(st.range(0));
  MotorMap m(p);
  MotorMap::Vector in(n_in), out(12);
  std::mt19937 rng(1);
  for (auto _ : st) {
    Draw(&rng, &in);
    m.Learn(in, PaperReward(in[0], in[1]), out);
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["update_fraction"] = static_cast<double>(m.updates()) / m.iteration();
}
BENCHMARK(BM_Learn)->Args({10, 2})->Args({3, 2})->Args({1, 2})->Args({10, 4})->Args({3, 4});

// The attitude compensator's Update: inputs, reward, every map's lookup or learning step,
// the projections and the clamp, on a trot's clock, the feet under the hips. Args: layout
// (0 pitch, 1 split, 2 joint), learning (0/1), the phase credit's bins (0: the paper's
// DeltaR), output (0 leg_forces, 1 roll_torque, 2 body_torque, 3 leg_forces projected for
// the stance feet onto the map's own axis and low-passed over a stride).
void BM_AttitudeUpdate(benchmark::State& st) {
  using namespace compensators;
  AttitudeMotorMapParams p;
  p.axes = st.range(0) == 0 ? MapAxes::kPitch : MapAxes::kRollPitch;
  p.structure = st.range(0) == 2 ? MapStructure::kJoint : MapStructure::kSplit;
  p.mirror_symmetric = st.range(0) != 2;
  p.mode = st.range(1) ? MapMode::kNeverEnding : MapMode::kDeploy;
  p.map.phase_bins = static_cast<int>(st.range(2));
  p.output = std::array{MapOutput::kLegForces, MapOutput::kRollTorque, MapOutput::kBodyTorque,
                        MapOutput::kLegForces}[st.range(3)];
  if (st.range(3) == 3) {
    p.stance_projection = StanceProjection::kOwnAxis;
    p.output_filter_cycles = 1.0;
  }
  AttitudeMotorMap mm(p);
  const control::GaitScheduler trot(control::NamedGait(control::GaitType::kTrot));
  RobotState s;
  s.p_WB = Vec3(0.0, 0.0, 0.29);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    s.p_WF[leg] = Vec3(leg < 2 ? 0.19 : -0.19, leg % 2 ? 0.11 : -0.11, 0.0);
  }
  control::CompensatorOutput out;
  // the contexts of one 0.26 s cycle, every 10 ms, computed outside the timing: the
  // controller computes them once per tick for everyone
  std::vector<control::CompensatorContext> cycle(26);
  for (int k = 0; k < 26; ++k) {
    const control::GaitPhase g = trot.PhaseAt(0.01 * k);
    cycle[k].stance = g.Stance();
    cycle[k].cycle_phase = g.CyclePhase();
    cycle[k].gait_period_s = 0.26;
  }
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 0.05);
  std::size_t k = 0;
  for (auto _ : st) {
    s.rpy = Vec3(n(rng), n(rng), 0.0);
    s.w_B = Vec3(5 * n(rng), 5 * n(rng), 0.0);
    mm.Update(s, cycle[k], &out);
    k = (k + 1) % cycle.size();
    benchmark::DoNotOptimize(out.f_B.data());
  }
}
BENCHMARK(BM_AttitudeUpdate)
    ->ArgNames({"layout", "learn", "phase_bins", "output"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {0}, {0}})
    ->Args({1, 1, 26, 0})
    ->Args({2, 1, 26, 0})
    ->Args({1, 0, 13, 1})
    ->Args({1, 1, 13, 1})
    ->Args({1, 1, 13, 2})
    ->Args({0, 0, 0, 3})
    ->Args({0, 1, 0, 3});

}  // namespace
}  // namespace mmc::motormap

BENCHMARK_MAIN();
