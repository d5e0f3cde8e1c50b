// Runs one scenario: builds the nominal model and the loaded plant, wires the
// components into the multi-rate loop, checks safety every physics step, and writes
// scenario.resolved.yaml, log.csv and summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiment/metrics.h"
#include "experiment/scenario.h"

namespace mmc::experiment {

// The motor map's on/off windows: stats over [from_s + settle, to_s).
struct Window {
  double from_s = 0.0, to_s = 0.0;
  bool map_on = false;
  RunningStat pitch_deg, vx_mps;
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
};

// Runs `s`; with a non-empty out_dir, creates it and writes the run's files there.
RunResult RunScenario(const Scenario& s, const std::string& out_dir);

nlohmann::json SummaryJson(const Scenario& s, const RunResult& r);

}  // namespace mmc::experiment
