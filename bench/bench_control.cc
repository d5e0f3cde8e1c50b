// The locomotion stack's cost on a real trot: MPC build + solve, one WBIC tick, a whole
// 500 Hz control tick, and the closed-loop real-time factor.
#include <benchmark/benchmark.h>

#include <chrono>

#include "experiment/closed_loop.h"

namespace mmc::experiment {
namespace {

// A loaded robot trotting at 1 m/s, run for 3 s so that every component is warm.
std::unique_ptr<ClosedLoop> TrottingRobot() {
  Scenario s = LoadScenario(std::string(MMC_SOURCE_DIR) + "/experiments/walk_1mps.yaml",
                            {"load.front_leg_mass_scale=2"});
  auto sim = std::make_unique<ClosedLoop>(s);
  for (int i = 0; i < 6000; ++i) sim->Step();
  return sim;
}

void BM_MpcBuildAndSolve(benchmark::State& st) {
  auto sim = TrottingRobot();
  for (auto _ : st) sim->locomotion()->UpdateMpc(sim->state());
  st.counters["qp_vars"] = sim->locomotion()->mpc().problem().num_vars();
}
BENCHMARK(BM_MpcBuildAndSolve)->Unit(benchmark::kMicrosecond);

// gait, footsteps, WBIC (dynamics on the nominal model, task passes, QP) and leg commands
void BM_WbicTick(benchmark::State& st) {
  auto sim = TrottingRobot();
  for (auto _ : st) sim->locomotion()->UpdateWbic(sim->state());
}
BENCHMARK(BM_WbicTick)->Unit(benchmark::kMicrosecond);

// one 2 ms control period: 4 physics steps with the leg controller, one WBIC tick and
// 1/13 of an MPC call, measured by running the closed loop
void BM_ControlPeriod(benchmark::State& st) {
  auto sim = TrottingRobot();
  for (auto _ : st) {
    for (int i = 0; i < 4; ++i) sim->Step();
  }
}
BENCHMARK(BM_ControlPeriod)->Unit(benchmark::kMicrosecond);

// simulated seconds per wall second, closed loop at 0.5 ms physics, one core
void BM_RealTimeFactor(benchmark::State& st) {
  auto sim = TrottingRobot();
  double simulated = 0, wall = 0;
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 2000; ++i) sim->Step();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated += 1.0;
  }
  st.counters["real_time_factor"] = simulated / wall;
}
BENCHMARK(BM_RealTimeFactor)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace mmc::experiment

BENCHMARK_MAIN();
