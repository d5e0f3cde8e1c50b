// Physics throughput of the standing robot, and what the harness adds per step.
#include <benchmark/benchmark.h>

#include "common/clock.h"
#include "model/robot_description.h"
#include "model/scene.h"
#include "sim/mujoco_engine.h"

namespace mmc {
namespace {

struct Standing {
  model::LoadedRobot nominal = model::LoadRobot(model::DefaultRobotPath(), {});
  sim::Plant plant = sim::MakeMujocoPlant(nominal.model.get(), nominal.robot, {}, {}, sim::PlantParams{});
  Standing() {
    sim::InitialPose pose;
    pose.p_WB_m = {0, 0, 0.3};
    plant.Reset(pose);
  }
};

Vec12 StandTorque(const RobotState& s) {
  Vec12 tau;
  const double q0[3] = {0.0, -0.8, 1.6};
  for (int k = 0; k < kNumJoints; ++k) tau[k] = 80 * (q0[k % 3] - s.q[k]) - s.qd[k];
  return tau;
}

// Raw MuJoCo: the same joint PD written straight into ctrl, then mj_step.
void BM_RawMujocoStep(benchmark::State& st) {
  Standing w;
  const mjModel* m = w.plant.model();
  const model::RobotIndex& idx = w.plant.index();
  mjData* d = mj_copyData(nullptr, m, w.plant.data());
  const double q0[3] = {0.0, -0.8, 1.6};
  for (auto _ : st) {
    for (int k = 0; k < kNumJoints; ++k) {
      d->ctrl[idx.actuator_id[k]] =
          80 * (q0[k % 3] - d->qpos[idx.qpos_adr[k]]) - d->qvel[idx.dof_adr[k]];
    }
    mj_step(m, d);
  }
  mj_deleteData(d);
  st.counters["steps_per_s"] = benchmark::Counter(st.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawMujocoStep);

// The harness: clock, state extraction, PD at 500 Hz, motor model, step1/step2.
void BM_HarnessStep(benchmark::State& st) {
  Standing w;
  Clock clock(w.plant.params().physics_dt_s);
  const Rate pd("pd", 0.002, clock.step_s());
  RobotState s;
  for (auto _ : st) {
    if (clock.Now().Due(pd)) w.plant.SetTorqueCommand(StandTorque(s));
    w.plant.Step();
    clock.Advance();
    w.plant.ReadState(&s);
  }
  st.counters["steps_per_s"] = benchmark::Counter(st.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HarnessStep);

}  // namespace
}  // namespace mmc

BENCHMARK_MAIN();
