// The motor map's cost: deploy lookup and one learning iteration, 30x30, 2 in, 12 out.
#include <benchmark/benchmark.h>

#include <random>

#include "motormap/motor_map.h"

namespace mmc::motormap {
namespace {

MotorMapParams RobotShaped() {
  MotorMapParams p;
  p.input_init_lo = {-5.0, -30.0};
  p.input_init_hi = {5.0, 30.0};
  return p;
}

void BM_Lookup(benchmark::State& st) {
  const MotorMap m(RobotShaped());
  MotorMap::Vector in(2), out(12);
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 3.0);
  for (auto _ : st) {
    in << n(rng), 5 * n(rng);
    m.Lookup(in, out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_Lookup);

// Learning with the given neighbourhood radius held (10 at the start, 1 at the end).
void BM_Learn(benchmark::State& st) {
  MotorMapParams p = RobotShaped();
  p.radius = p.radius_final = static_cast<double>(st.range(0));
  MotorMap m(p);
  MotorMap::Vector in(2), out(12);
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 3.0);
  for (auto _ : st) {
    in << n(rng), 5 * n(rng);
    m.Learn(in, PaperReward(in[0], in[1]), out);
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["update_fraction"] = static_cast<double>(m.updates()) / m.iteration();
}
BENCHMARK(BM_Learn)->Arg(10)->Arg(3)->Arg(1);

}  // namespace
}  // namespace mmc::motormap

BENCHMARK_MAIN();
