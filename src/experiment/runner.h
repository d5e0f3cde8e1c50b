// The one run driver: it owns a ClosedLoop, steps it, and tells its observers after
// every physics step. Safety (the fall check) and the metrics are always on; a log, a
// renderer or a viewer are observers added by whoever runs it (`run`, `render`, `view`,
// the benchmarks, the tests).
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiment/closed_loop.h"
#include "experiment/metrics.h"
#include "experiment/scenario.h"
#include "motormap/motor_map.h"

namespace mmc::experiment {

// The motor map's on/off windows: stats over [from_s + settle, to_s).
struct Window {
  double from_s = 0.0, to_s = 0.0;
  bool map_on = false;
  RunningStat pitch_deg, roll_deg, vx_mps;
};

struct RunResult {
  std::string status = "completed";  // completed | fell
  std::string fall_reason;
  double end_time_s = 0.0;
  double wall_time_s = 0.0;
  std::int64_t physics_steps = 0;
  Metrics steady;                    // over [log.metrics_start_s, end]
  RobotState initial_state, final_state;
  int mpc_failures = 0, wbic_failures = 0;
  std::vector<Window> windows;       // with a motor map configured
  RunningStat reward;                // the map's reward, over the steady window
  motormap::Coverage coverage;       // of map 0's inputs, over the steady window while on
  std::vector<LoadResponse> load_responses;  // one per load event applied
};

class Observer {
 public:
  virtual ~Observer() = default;
  // Once, before the first step.
  virtual void OnStart(const ClosedLoop&) {}
  // After every physics step, with the run's result so far.
  virtual void OnStep(const ClosedLoop& sim, const RunResult& result) = 0;
  // Once, when the run has ended.
  virtual void OnEnd(const ClosedLoop&, const RunResult&) {}
};

class RunDriver {
 public:
  explicit RunDriver(const Scenario& s);

  // Observers are not owned; they must outlive the driver's run.
  void AddObserver(Observer* o) { observers_.push_back(o); }

  // One physics step, then the safety check, the metrics and the observers. Returns false
  // (and does nothing) once the run has ended: its duration reached, or a fall.
  bool Step();
  // Steps until the end, then finishes.
  RunResult Run();
  // Ends the run now: final state, counters, wall time, the observers' OnEnd.
  const RunResult& Finish();

  bool ended() const { return ended_; }
  const RunResult& result() const { return result_; }
  ClosedLoop& sim() { return *sim_; }
  const ClosedLoop& sim() const { return *sim_; }
  const Scenario& scenario() const { return scenario_; }

 private:
  Scenario scenario_;
  std::unique_ptr<ClosedLoop> sim_;
  std::vector<Observer*> observers_;
  RunResult result_;
  std::int64_t steps_;
  bool started_ = false, ended_ = false, finished_ = false;
  std::int64_t measured_updates_ = 0;  // the map updates whose input coverage has counted
  double wall_start_s_;
};

// Runs `s`; with a non-empty out_dir, creates it and writes scenario.resolved.yaml,
// robot.resolved.yaml, log.csv (and log.units.json), summary.json and, with a motor map,
// map_weights.csv and the saved map.
RunResult RunScenario(const Scenario& s, const std::string& out_dir);

nlohmann::json SummaryJson(const Scenario& s, const RunResult& r);

}  // namespace mmc::experiment
