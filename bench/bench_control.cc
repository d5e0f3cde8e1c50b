// The locomotion stack's cost on a real trot: MPC build + solve, one WBIC tick, a whole
// 500 Hz control tick, the controller's time per control period with each compensating
// method, and the closed-loop real-time factor.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

#include "common/resources.h"
#include "experiment/closed_loop.h"

namespace mmc::experiment {
namespace {

// A loaded robot trotting at 1 m/s, run for 3 s so that every component is warm.
std::unique_ptr<ClosedLoop> TrottingRobot(const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> sets = {"load.front_leg_mass_scale=2"};
  sets.insert(sets.end(), overrides.begin(), overrides.end());
  Scenario s = LoadScenario(DataPath("experiments/walk_1mps.yaml"), sets);
  auto sim = std::make_unique<ClosedLoop>(s);
  for (int i = 0; i < 6000; ++i) sim->Step();
  return sim;
}

// a copy of the running MPC, solving the trot's problem at the current state
void BM_MpcBuildAndSolve(benchmark::State& st) {
  auto sim = TrottingRobot();
  const control::LocomotionController& loco = *sim->locomotion();
  control::ConvexMpc mpc = loco.mpc();
  control::GaitScheduler gait(control::NamedGait(control::GaitType::kTrot));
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

// Each method of the comparison, labelled as in its table (scripts/results.py) and
// switched on by its scenario keys; the maps fresh, deployed at the physics rate (0.5 ms
// here), learning at 100 Hz (rt_learning: 25 Hz).
struct Method {
  const char* name;
  std::vector<std::string> sets;
};
const std::vector<Method>& Methods() {
  static const std::vector<Method> methods = {
      {"mpc", {}},
      {"integral", {"mit_integral.enabled=true"}},
      {"pi", {"attitude_pi.enabled=true"}},
      {"l1", {"l1_adaptive.enabled=true"}},
      {"l1_pi", {"l1_adaptive.enabled=true", "attitude_pi.enabled=true"}},
      {"oracle", {"controller_knows_load=true"}},
      {"raw", {"motor_map.mode=deploy", "motor_map.enabled=true", "motor_map.stance_projection=none",
               "motor_map.output_filter_cycles=0"}},
      {"raw_learning", {"motor_map.mode=never_ending", "motor_map.enabled=true", "motor_map.stance_projection=none"}},
      {"map", {"motor_map.mode=deploy", "motor_map.enabled=true"}},
      {"map_learning", {"motor_map.mode=never_ending", "motor_map.enabled=true"}},
      {"att", {"motor_map.mode=deploy", "motor_map.enabled=true", "motor_map.axes=roll_pitch"}},
      {"att_learning",
       {"motor_map.mode=never_ending", "motor_map.enabled=true", "motor_map.axes=roll_pitch"}},
      {"map_pi", {"motor_map.mode=deploy", "motor_map.enabled=true", "attitude_pi.enabled=true"}},
      {"rt", {"motor_map.mode=deploy", "motor_map.enabled=true", "motor_map.axes=roll_pitch",
              "motor_map.output=roll_torque"}},
      {"rt_learning",
       {"motor_map.mode=never_ending", "motor_map.enabled=true", "motor_map.axes=roll_pitch",
        "motor_map.output=roll_torque", "motor_map.learn_period_s=0.04", "motor_map.map.phase_bins=13",
        "motor_map.map.explore_ref_reward=1"}},
  };
  return methods;
}

// The controller's time per 2 ms control period with a method: a clone of the running
// controller ticks through one MPC period (52 physics steps: 13 control periods, one MPC
// solve) on the current estimate; the counter is the mean per control period.
void BM_ControllerPeriod(benchmark::State& st) {
  const Method& m = Methods()[st.range(0)];
  std::vector<std::string> sets = {"motor_map.mode=off", "motor_map.deploy_period_s=0.0005",
                                   "motor_map.load_file=\"\"", "motor_map.save_file=\"\""};
  sets.insert(sets.end(), m.sets.begin(), m.sets.end());
  auto sim = TrottingRobot(sets);
  auto controller = sim->locomotion()->Clone();
  Tick now = sim->now();
  for (auto _ : st) {
    for (int i = 0; i < 52; ++i, ++now.index) {
      now.time_s = now.index * sim->scenario().plant.physics_dt_s;
      benchmark::DoNotOptimize(controller->Update(now, sim->estimate()));
    }
  }
  st.SetLabel(m.name);
  st.counters["per_control_period"] =
      benchmark::Counter(13, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ControllerPeriod)
    ->DenseRange(0, static_cast<int>(Methods().size()) - 1)
    ->Unit(benchmark::kMicrosecond);

#ifdef MMC_HAVE_CHEETAH_SOFTWARE
// BM_ControlPeriod with MIT's Cheetah-Software stack (the mit backend, no map) on the same
// plant, loaded, walking at 1 m/s from 7 s, warm at 10 s. The backend runs once per process
// and Google Benchmark calls a benchmark several times, so the robot is built once and
// walks on between calls. Its controller's tick is this less BM_ControlPeriod, plus our
// controller's own (BM_ControllerPeriod/0): the physics of the two is the same.
void BM_MitControlPeriod(benchmark::State& st) {
  static const std::unique_ptr<ClosedLoop> sim = [] {
    auto s = std::make_unique<ClosedLoop>(LoadScenario(
        DataPath("experiments/mit/walk_1mps.yaml"), {"load.front_leg_mass_scale=2", "motor_map.mode=off"}));
    while (s->time_s() < 10.0) s->Step();
    return s;
  }();
  for (auto _ : st) {
    for (int i = 0; i < 4; ++i) sim->Step();
  }
}
BENCHMARK(BM_MitControlPeriod)->Unit(benchmark::kMicrosecond);
#endif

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
