// The experiment-side half of a compensator: what a run measures, logs, writes and
// checkpoints for it. Each compensator's folder holds both halves, the control-side
// control::Compensator and a Plugin; registry.h lists them. The run driver, the summary,
// the log and the checkpoint iterate over the plug-ins and name no method.
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/robot_state.h"
#include "common/state_io.h"
#include "control/controller.h"
#include "model/load.h"
#include "model/robot_description.h"

namespace mmc::compensators {

// What a plug-in is told about its run.
struct RunSetup {
  std::string source;                          // names the scenario in errors
  const model::RobotDescription* robot = nullptr;
  double physics_dt_s = 0.0;
  double duration_s = 0.0;
  double stride_s = 0.26;         // one gait cycle: the strides of the attitude statistics
  double metrics_start_s = 0.0;   // the steady window's start
  double window_settle_s = 0.0;   // skipped at the start of a plug-in's own windows
  double walking_from_s = 0.0;    // the controller walks from here (its windows start here)
  // The plant's load from t = 0, and its changes. For the records a plug-in writes (a map
  // file says what it learned on), never for control: the controller does not know them.
  model::LoadParams load;
  std::vector<model::LoadEvent> load_events;

  // The plant's load at t_s.
  const model::LoadParams& LoadAt(double t_s) const {
    const model::LoadParams* now = &load;
    for (const model::LoadEvent& e : load_events) {
      if (e.t_s <= t_s) now = &e.load;
    }
    return *now;
  }
};

// One physics step, after it: the simulator's true state.
struct StepView {
  const RobotState& truth;
  bool steady = false;  // inside the steady window
};

// A column of log.csv: its name, its unit and how to read it now, given the true state.
struct Column {
  std::string name;
  std::string unit;
  std::function<double(const RobotState& truth)> read;
};

class Plugin {
 public:
  virtual ~Plugin() = default;
  virtual const char* name() const = 0;
  // The control-side compensator, handed over once to the controller, which owns it; the
  // plug-in keeps a view of it for as long as the run lives.
  virtual std::unique_ptr<control::Compensator> TakeCompensator() = 0;
  // Its columns of the log, named after it.
  virtual std::vector<Column> Columns() const { return {}; }
  // After every physics step.
  virtual void Observe(const StepView&) {}
  // Its sections of summary.json.
  virtual void Summarize(nlohmann::json*) const {}
  // Its files, once the run has ended (not after a divergence): into out_dir when the
  // run has one, and wherever its parameters say.
  virtual void Export(const std::string& /*out_dir*/) const {}
  // What a checkpoint holds of it, and back.
  virtual void SaveState(StateWriter&) const {}
  virtual void RestoreState(StateReader&) {}
  // A few words for displays ("learning, 1200 updates"); empty when it has nothing to say.
  virtual std::string Status(double /*t_s*/) const { return ""; }
  // Its state for Python's Simulation.state(): a small map of values.
  virtual nlohmann::json Snapshot(double /*t_s*/) const { return nlohmann::json::object(); }
  // Switches it on or off from now on (a viewer's key); false if it has no such switch.
  virtual bool SetEnabled(bool) { return false; }
};

// State through a plug-in's member `template <class A> void State(A&)`, its one list.
template <class Derived>
class PluginWithState : public Plugin {
 public:
  void SaveState(StateWriter& w) const override {
    const_cast<Derived&>(static_cast<const Derived&>(*this)).State(w);
  }
  void RestoreState(StateReader& r) override { static_cast<Derived&>(*this).State(r); }
};

}  // namespace mmc::compensators
