#include "experiment/runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "experiment/closed_loop.h"
#include "sim/csv_log.h"

namespace mmc::experiment {
namespace {

std::vector<std::string> LogColumns() {
  std::vector<std::string> c = {"t", "roll", "pitch", "yaw", "x", "y", "z", "vx", "vy", "vz", "pitch_rate"};
  for (const char* kind : {"q", "qd", "tau"}) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        c.push_back(std::string(kind) + "_" + kLegNames[leg] + "_" + kJointNames[j]);
      }
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) c.push_back(std::string("contact_") + kLegNames[leg]);
  c.push_back("mm_on");
  c.push_back("mm_reward");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (const char* axis : {"x", "z"}) c.push_back(std::string("mm_f") + axis + "_" + kLegNames[leg]);
  }
  return c;
}

void LogRow(const RobotState& s, const ClosedLoop& sim, std::vector<double>* row) {
  row->clear();
  row->push_back(s.time_s);
  for (int k = 0; k < 3; ++k) row->push_back(s.rpy[k]);
  for (int k = 0; k < 3; ++k) row->push_back(s.p_WB[k]);
  for (int k = 0; k < 3; ++k) row->push_back(s.v_WB[k]);
  row->push_back(s.w_B.y());
  for (const Vec12* v : {&s.q, &s.qd, &s.tau}) {
    for (int k = 0; k < kNumJoints; ++k) row->push_back((*v)[k]);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) row->push_back(s.contact[leg] ? 1.0 : 0.0);
  const auto* mm = sim.motor_map();
  row->push_back(mm && mm->enabled_at(s.time_s) ? 1.0 : 0.0);
  row->push_back(mm ? mm->last_reward() : 0.0);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& f = sim.extra_force_B()[leg];
    row->push_back(f.x());
    row->push_back(f.z());
  }
}

// The windows between the motor map's toggles.
std::vector<Window> MakeWindows(const Scenario& s) {
  std::vector<Window> w;
  if (s.motor_map.mode == "off") return w;
  std::vector<double> edges = {0.0};
  for (double t : s.motor_map.toggle_times_s) {
    if (t < s.duration_s) edges.push_back(t);
  }
  edges.push_back(s.duration_s);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    Window win;
    win.from_s = edges[i];
    win.to_s = edges[i + 1];
    win.map_on = control::MotorMapEnabledAt(s.motor_map, 0.5 * (edges[i] + edges[i + 1]));
    w.push_back(win);
  }
  return w;
}

// Empty when the state is safe, otherwise the reason.
std::string FallReason(const SafetyParams& p, const RobotState& s, double height_m) {
  const double roll = std::abs(s.rpy.x()) * kDegPerRad;
  const double pitch = std::abs(s.rpy.y()) * kDegPerRad;
  // checked every physics step: format only on a fall
  if (!(roll > p.max_tilt_deg) && !(pitch > p.max_tilt_deg) && !(height_m < p.min_height_m)) {
    return "";
  }
  std::ostringstream r;
  if (roll > p.max_tilt_deg) r << "|roll| " << roll << " deg > " << p.max_tilt_deg;
  else if (pitch > p.max_tilt_deg) r << "|pitch| " << pitch << " deg > " << p.max_tilt_deg;
  else r << "height " << height_m << " m < " << p.min_height_m;
  return r.str();
}

}  // namespace

RunResult RunScenario(const Scenario& s, const std::string& out_dir) {
  const auto wall_start = std::chrono::steady_clock::now();
  ClosedLoop sim(s);

  std::unique_ptr<sim::CsvLog> log;
  std::vector<double> row;
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    SaveScenario(s, out_dir + "/scenario.resolved.yaml");
    log = std::make_unique<sim::CsvLog>(out_dir + "/log.csv", LogColumns());
    sim.AddTask("log", s.log.period_s, [&](double) {
      LogRow(sim.truth(), sim, &row);
      log->Write(row);
    });
  }

  RunResult result;
  result.initial_state = sim.truth();
  result.windows = MakeWindows(s);
  const auto steps = static_cast<std::int64_t>(std::llround(s.duration_s / s.plant.physics_dt_s));
  for (std::int64_t i = 0; i < steps; ++i) {
    sim.Step();
    ++result.physics_steps;
    const RobotState& state = sim.truth();
    const double height = sim.HeightAboveGround();
    if (state.time_s >= s.log.metrics_start_s) {
      result.steady.Add(state, height);
      if (sim.motor_map()) result.reward.Add(sim.motor_map()->last_reward());
    }
    for (Window& w : result.windows) {
      if (state.time_s >= w.from_s + s.log.window_settle_s && state.time_s < w.to_s) {
        w.pitch_deg.Add(state.rpy.y() * kDegPerRad);
        w.vx_mps.Add(state.v_WB.x());
      }
    }
    if (state.time_s >= s.safety.arm_after_s) {
      result.fall_reason = FallReason(s.safety, state, height);
      if (!result.fall_reason.empty()) {
        result.status = "fell";
        break;
      }
    }
  }
  result.end_time_s = sim.truth().time_s;
  result.final_state = sim.truth();
  if (const auto* loco = sim.locomotion()) {
    result.mpc_failures = loco->mpc_failures();
    result.wbic_failures = loco->wbic_failures();
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  if (const auto* mm = sim.motor_map()) {
    std::string save = s.motor_map.save_file;
    if (!save.empty() && std::filesystem::path(save).is_relative() && !out_dir.empty()) {
      save = out_dir + "/" + save;
    }
    if (!save.empty()) mm->map().Save(save);
    if (!out_dir.empty()) mm->map().ExportCsv(out_dir + "/map_weights.csv");
  }
  if (!out_dir.empty()) {
    std::ofstream f(out_dir + "/summary.json");
    f << SummaryJson(s, result).dump(2) << "\n";
  }
  return result;
}

nlohmann::json SummaryJson(const Scenario& s, const RunResult& r) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  const Metrics& m = r.steady;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["status"] = r.status;
  if (!r.fall_reason.empty()) j["fall_reason"] = r.fall_reason;
  j["end_time_s"] = r.end_time_s;
  j["physics_steps"] = r.physics_steps;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.end_time_s / std::max(r.wall_time_s, 1e-9);
  j["steady"] = {
      {"from_s", s.log.metrics_start_s},
      {"samples", m.pitch_deg.count()},
      {"mean_pitch_deg", num(m.pitch_deg.mean())},
      {"mean_abs_pitch_deg", num(m.abs_pitch_deg.mean())},
      {"std_pitch_deg", num(m.pitch_deg.stddev())},
      {"rms_pitch_deg", num(m.pitch_deg.rms())},
      {"mean_roll_deg", num(m.roll_deg.mean())},
      {"mean_height_m", num(m.height_m.mean())},
      {"mean_vx_mps", num(m.vx_mps.mean())},
      {"mean_vy_mps", num(m.vy_mps.mean())},
      {"drift_xy_m", num((m.p_end - m.p_start).head<2>().norm())},
  };
  // over the whole run
  j["lateral_drift_m"] = std::abs(r.final_state.p_WB.y() - r.initial_state.p_WB.y());
  j["distance_x_m"] = r.final_state.p_WB.x() - r.initial_state.p_WB.x();
  j["mpc_failures"] = r.mpc_failures;
  if (!r.windows.empty()) {
    j["motor_map"] = {{"mode", s.motor_map.mode}, {"mean_reward", num(r.reward.mean())}};
    for (const Window& w : r.windows) {
      j["windows"].push_back({{"from_s", w.from_s},
                              {"to_s", w.to_s},
                              {"map_on", w.map_on},
                              {"mean_pitch_deg", num(w.pitch_deg.mean())},
                              {"std_pitch_deg", num(w.pitch_deg.stddev())},
                              {"rms_pitch_deg", num(w.pitch_deg.rms())},
                              {"mean_vx_mps", num(w.vx_mps.mean())}});
    }
  }
  j["wbic_failures"] = r.wbic_failures;
  return j;
}

}  // namespace mmc::experiment
