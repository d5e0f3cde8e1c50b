// The motor map's cost: the library's deploy lookup and one learning iteration (30x30, 12
// outputs, 2 or 4 inputs), and the attitude compensator's whole update per layout.
#include <benchmark/benchmark.h>

#include <random>

#include "control/gait/gait.h"
#include "control/mmc/attitude_motor_map.h"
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
// the projections and the clamp, on a trot's clock. Args: layout (0 pitch, 1 split,
// 2 joint), learning (0/1), the phase credit's bins (0: the paper's DeltaR).
void BM_AttitudeUpdate(benchmark::State& st) {
  control::AttitudeMotorMapParams p;
  p.axes = st.range(0) == 0 ? "pitch" : "roll_pitch";
  p.structure = st.range(0) == 2 ? "joint" : "split";
  p.mirror_symmetric = st.range(0) != 2;
  p.mode = st.range(1) ? "never_ending" : "deploy";
  p.map.phase_bins = static_cast<int>(st.range(2));
  control::AttitudeMotorMap mm(p);
  const control::GaitScheduler trot(control::NamedGait("trot"));
  RobotState s;
  control::CompensatorOutput out;
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 0.05);
  double t = 0.0;
  for (auto _ : st) {
    s.rpy = Vec3(n(rng), n(rng), 0.0);
    s.w_B = Vec3(5 * n(rng), 5 * n(rng), 0.0);
    const control::GaitPhase gait = trot.PhaseAt(t += 0.01);
    mm.Update(s, control::CompensatorContext{&gait}, &out);
    benchmark::DoNotOptimize(out.f_B.data());
  }
}
BENCHMARK(BM_AttitudeUpdate)
    ->ArgNames({"layout", "learn", "phase_bins"})
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {0}})
    ->Args({1, 1, 26})
    ->Args({2, 1, 26});

}  // namespace
}  // namespace mmc::motormap

BENCHMARK_MAIN();
