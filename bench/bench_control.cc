// The locomotion stack's cost on a real trot: MPC build + solve, one WBIC tick, a whole
// 500 Hz control tick, and the closed-loop real-time factor.
#include <benchmark/benchmark.h>

#include <chrono>

#include "common/resources.h"
#include "experiment/closed_loop.h"

namespace mmc::experiment {
namespace {

// A loaded robot trotting at 1 m/s, run for 3 s so that every component is warm.
std::unique_ptr<ClosedLoop> TrottingRobot() {
  Scenario s = LoadScenario(DataPath("experiments/walk_1mps.yaml"),
                            {"load.front_leg_mass_scale=2"});
  auto sim = std::make_unique<ClosedLoop>(s);
  for (int i = 0; i < 6000; ++i) sim->Step();
  return sim;
}

// a copy of the running MPC, solving the trot's problem at the current state
void BM_MpcBuildAndSolve(benchmark::State& st) {
  auto sim = TrottingRobot();
  const control::LocomotionController& loco = *sim->locomotion();
  control::ConvexMpc mpc = loco.mpc();
  control::GaitScheduler gait(control::NamedGait("trot"));
  control::ContactPlan plan;
  gait.ContactSchedule<control::kMaxHorizon>(sim->time_s(), mpc.period_s(), mpc.params().horizon, &plan);
  const control::MpcCommand cmd = loco.mpc_command();
  for (auto _ : st) mpc.Update(sim->estimate(), plan, cmd);
  st.counters["qp_vars"] = mpc.problem().num_vars();
}
BENCHMARK(BM_MpcBuildAndSolve)->Unit(benchmark::kMicrosecond);

// the WBIC alone, on a copy of the running one, with the stack's current command
void BM_WbicUpdate(benchmark::State& st) {
  auto sim = TrottingRobot();
  const control::LocomotionController& loco = *sim->locomotion();
  control::Wbic wbic = *loco.wbic();
  control::WbicCommand cmd;
  const auto& ref = loco.mpc().reference(0);
  cmd.rpy_des = ref.segment<3>(0);
  cmd.p_des_W = ref.segment<3>(3) - sim->estimate().R_WB * loco.mpc().com_offset_B();
  cmd.w_des_W = ref.segment<3>(6);
  cmd.v_des_W = ref.segment<3>(9);
  cmd.stance = loco.gait_phase().Stance();
  cmd.f_mpc_W = loco.mpc_forces();
  control::WbicOutput out;
  for (auto _ : st) wbic.Update(sim->estimate(), cmd, &out);
  st.counters["stance_feet"] = cmd.stance[0] + cmd.stance[1] + cmd.stance[2] + cmd.stance[3];
}
BENCHMARK(BM_WbicUpdate)->Unit(benchmark::kMicrosecond);

// one control tick without the MPC, on a clone of the running controller: gait,
// footsteps, WBIC (dynamics on the nominal model, task passes, QP), leg commands and torques
void BM_WbicTick(benchmark::State& st) {
  auto sim = TrottingRobot();
  auto controller = sim->locomotion()->Clone();
  // a tick on the 500 Hz grid that is not an MPC tick
  Tick now = sim->now();
  while (now.index % 4 != 0 || now.index % 52 == 0) ++now.index;
  now.time_s = now.index * sim->scenario().plant.physics_dt_s;
  for (auto _ : st) benchmark::DoNotOptimize(controller->Update(now, sim->estimate()));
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
