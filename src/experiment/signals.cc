#include "experiment/signals.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "common/atomic_file.h"

namespace mmc::experiment {

std::vector<Signal> StandardSignals(const ClosedLoop& loop) {
  const model::RobotDescription& robot = loop.robot();
  std::vector<Signal> c;
  auto add = [&](std::string name, std::string unit, std::function<double(const ClosedLoop&)> f) {
    c.push_back({std::move(name), std::move(unit), std::move(f)});
  };
  add("t", "s", [](const ClosedLoop& sim) { return sim.truth().time_s; });
  const char* kAngles[] = {"roll", "pitch", "yaw"};
  const char* kAxes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) add(kAngles[k], "rad", [k](const ClosedLoop& sim) { return sim.truth().rpy[k]; });
  for (int k = 0; k < 3; ++k) add(kAxes[k], "m", [k](const ClosedLoop& sim) { return sim.truth().p_WB[k]; });
  for (int k = 0; k < 3; ++k) {
    add(std::string("v") + kAxes[k], "m/s", [k](const ClosedLoop& sim) { return sim.truth().v_WB[k]; });
  }
  add("pitch_rate", "rad/s", [](const ClosedLoop& sim) { return sim.truth().w_B.y(); });
  const struct {
    const char* kind;
    const char* unit;
    Vec12 RobotState::*field;
  } joints[] = {{"q", "rad", &RobotState::q}, {"qd", "rad/s", &RobotState::qd}, {"tau", "N m", &RobotState::tau}};
  for (const auto& j : joints) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int k = 0; k < kJointsPerLeg; ++k) {
        const int i = kJointsPerLeg * leg + k;
        const auto field = j.field;
        add(std::string(j.kind) + "_" + robot.params.leg_names[leg] + "_" + robot.params.joint_names[k],
            j.unit, [field, i](const ClosedLoop& sim) { return (sim.truth().*field)[i]; });
      }
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    add("contact_" + robot.params.leg_names[leg], "1",
        [leg](const ClosedLoop& sim) { return sim.truth().contact[leg] ? 1.0 : 0.0; });
  }
  add("load_events", "1", [](const ClosedLoop& sim) { return double(sim.load_events_applied()); });
  // every compensator's forces summed, after the safety stage (B, N, the foot on the ground)
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < 3; ++k) {
      add(std::string("comp_f") + kAxes[k] + "_" + robot.params.leg_names[leg], "N",
          [leg, k](const ClosedLoop& sim) { return sim.compensation_f_B()[leg][k]; });
    }
  }
  // the roll and pitch moments about the COM, in B: what the ground applied, and what the
  // MPC planned
  for (int k = 0; k < 2; ++k) {
    add(std::string("ground_m") + kAxes[k] + "_B", "N m", [k](const ClosedLoop& sim) { return sim.GroundMoment_B()[k]; });
    add(std::string("mpc_m") + kAxes[k] + "_B", "N m", [k](const ClosedLoop& sim) { return sim.PlannedMoment_B()[k]; });
  }
  // each compensator's own columns
  for (const auto& p : loop.plugins()) {
    for (compensators::Column& col : p->Columns()) {
      add(col.name, col.unit, [read = std::move(col.read)](const ClosedLoop& sim) { return read(sim.truth()); });
    }
  }
  return c;
}

SignalSampler::SignalSampler(std::vector<Signal> signals, double period_s, double physics_dt_s)
    : signals_(std::move(signals)), rate_("log.period_s", period_s, physics_dt_s), row_(signals_.size()) {}

void SignalSampler::OnStep(const ClosedLoop& sim, const RunResult&) {
  if (sim.now().Due(rate_)) Sample(sim);
}

void SignalSampler::Sample(const ClosedLoop& sim) {
  for (std::size_t i = 0; i < signals_.size(); ++i) row_[i] = signals_[i].read(sim);
  Emit(row_);
}

LogObserver::LogObserver(const std::string& dir, std::vector<Signal> signals, double period_s,
                         double physics_dt_s, std::optional<std::uint64_t> resume_bytes)
    : SignalSampler(std::move(signals), period_s, physics_dt_s) {
  std::vector<std::string> names;
  nlohmann::json units = nlohmann::json::object();
  for (const Signal& s : this->signals()) {
    names.push_back(s.name);
    units[s.name] = s.unit;
  }
  log_ = resume_bytes ? std::make_unique<sim::CsvLog>(dir + "/log.csv", names, *resume_bytes)
                     : std::make_unique<sim::CsvLog>(dir + "/log.csv", names);
  WriteFileAtomically(dir + "/log.units.json", units.dump(2) + "\n");
}

void LogObserver::OnEnd(const ClosedLoop&, const RunResult&) { log_->Close(); }

}  // namespace mmc::experiment
