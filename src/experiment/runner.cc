#include "experiment/runner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/atomic_file.h"
#include "experiment/signals.h"

namespace mmc::experiment {
namespace {

std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler stores it");

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The windows between the motor map's toggles.
std::vector<Window> MakeWindows(const Scenario& s) {
  const control::AttitudeMotorMapParams& mm = s.compensators.motor_map;
  std::vector<Window> w;
  if (mm.mode == "off") return w;
  std::vector<double> edges = {0.0};
  for (double t : mm.toggle_times_s) {
    if (t < s.duration_s) edges.push_back(t);
  }
  edges.push_back(s.duration_s);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    Window win;
    win.from_s = edges[i];
    win.to_s = edges[i + 1];
    win.map_on = control::MotorMapEnabledAt(mm, 0.5 * (edges[i] + edges[i + 1]));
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

// Creates `dir` and checks that files can be written there: an unusable output folder is
// bad input, found before the run rather than after it.
void PrepareOutputFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError("--out '" + dir + "': cannot create the folder: " + ec.message());
  const std::string probe = dir + "/.write_test";
  if (!std::ofstream(probe)) throw ConfigError("--out '" + dir + "': the folder is not writable");
  std::filesystem::remove(probe, ec);
}

// What each neuron's output of map k applies, per leg (Fig. 6 shows applied forces, not
// weights).
void ExportAppliedForces(const control::AttitudeMotorMap& mm, int k, const model::RobotDescription& robot,
                         const std::string& path) {
  AtomicFile file(path);
  std::ofstream& f = file.stream();
  f.precision(9);
  const auto& map = mm.map(k);
  f << "neuron";
  for (int j = 0; j < map.params().n_in; ++j) f << ",in_" << j;
  for (const std::string& leg : robot.params.leg_names) f << ",fx_" << leg << ",fy_" << leg << ",fz_" << leg;
  f << "\n";
  for (int i = 0; i < map.size(); ++i) {
    f << i;
    for (int j = 0; j < map.params().n_in; ++j) f << "," << map.input_weights()(i, j);
    const LegVectors applied = mm.Applied(map.output_weights().row(i).transpose(), k);
    for (const Vec3& force : applied) f << "," << force.x() << "," << force.y() << "," << force.z();
    f << "\n";
  }
  file.Commit();
}

constexpr char kCheckpointMagic[] = "MMC-CHECKPOINT-3";

std::string ReadFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), {});
}

// dir/checkpoint.bin: a magic, the hash of the run's scenario.resolved.yaml, the log's
// length, the driver's state, and an FNV-1a checksum of all of it.
void WriteCheckpoint(const std::string& dir, const RunDriver& driver, std::uint64_t log_bytes) {
  const std::string scenario = ReadFile(dir + "/scenario.resolved.yaml");
  StateWriter w;
  w(std::string(kCheckpointMagic))(Fnv1a(scenario.data(), scenario.size()))(log_bytes);
  driver.SaveState(w);
  std::string bytes = w.bytes();
  const std::uint64_t sum = Fnv1a(bytes.data(), bytes.size());
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof(sum));
  WriteFileAtomically(dir + "/checkpoint.bin", bytes);
}

// Restores the driver from dir/checkpoint.bin; returns the log's length at that point.
std::uint64_t RestoreCheckpoint(const std::string& dir, RunDriver* driver) {
  const std::string path = dir + "/checkpoint.bin";
  if (!std::filesystem::is_regular_file(path)) {
    throw ConfigError(path + ": no checkpoint to resume from (a run saves one when a "
                      "signal stops it, and every motor_map.checkpoint_period_s until it ends)");
  }
  std::string bytes = ReadFile(path);
  std::uint64_t sum = 0;
  if (bytes.size() < sizeof(sum)) throw ConfigError(path + ": truncated");
  std::memcpy(&sum, bytes.data() + bytes.size() - sizeof(sum), sizeof(sum));
  bytes.resize(bytes.size() - sizeof(sum));
  if (sum != Fnv1a(bytes.data(), bytes.size())) {
    throw ConfigError(path + ": corrupt or truncated (checksum mismatch)");
  }
  const std::string scenario = ReadFile(dir + "/scenario.resolved.yaml");
  try {
    StateReader r(std::move(bytes), path);
    std::string magic;
    std::uint64_t scenario_hash = 0, log_bytes = 0;
    r(magic);
    if (magic != kCheckpointMagic) r.Fail("not a checkpoint of this version");
    r(scenario_hash)(log_bytes);
    if (scenario_hash != Fnv1a(scenario.data(), scenario.size())) {
      r.Fail("it is of another scenario than " + dir + "/scenario.resolved.yaml");
    }
    driver->RestoreState(r);
    r.Finish();
    return log_bytes;
  } catch (const ConfigError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
}

}  // namespace

void RequestStop(int signal) { stop_signal.store(signal, std::memory_order_relaxed); }
int StopRequested() { return stop_signal.load(std::memory_order_relaxed); }

RunDriver::RunDriver(const Scenario& s)
    : scenario_(s),
      sim_(std::make_unique<ClosedLoop>(s)),
      steps_(std::llround(s.duration_s / s.plant.physics_dt_s)),
      wall_start_s_(WallSeconds()) {
  result_.initial_state = sim_->truth();
  result_.windows = MakeWindows(s);
}

bool RunDriver::Step() {
  if (ended_) return false;
  if (!started_) {
    started_ = true;
    for (Observer* o : observers_) o->OnStart(*sim_);
  }
  if (const int signal = StopRequested()) {
    result_.status = "interrupted";
    result_.signal = signal;
    ended_ = true;
    return false;
  }
  sim_->Step();
  if (const auto& d = sim_->diverged()) {
    result_.status = "diverged";
    result_.diverged_component = d->component;
    result_.diverged_at_s = d->time_s;
    ended_ = true;
    return false;
  }
  ++result_.physics_steps;
  const RobotState& state = sim_->truth();
  const double height = sim_->HeightAboveGround();
  // metrics
  const LogParams& log = scenario_.log;
  if (state.time_s >= log.metrics_start_s) {
    result_.steady.Add(state, height);
    if (const auto* mm = sim_->motor_map()) {
      result_.reward.Add(mm->last_reward());
      // each input the map acted on, once: between updates it holds the same one
      if (mm->updates() != measured_updates_) {
        measured_updates_ = mm->updates();
        mm->map().Measure(mm->input(), &result_.coverage);
      }
    }
  }
  for (Window& w : result_.windows) {
    if (state.time_s >= w.from_s + log.window_settle_s && state.time_s < w.to_s) {
      w.pitch_deg.Add(state.rpy.y() * kDegPerRad);
      w.roll_deg.Add(state.rpy.x() * kDegPerRad);
      w.vx_mps.Add(state.v_WB.x());
    }
  }
  // the answer to the latest load event, until the next one
  if (const int k = sim_->load_events_applied(); k > 0) {
    if (static_cast<int>(result_.load_responses.size()) < k) {
      result_.load_responses.emplace_back().t_s = scenario_.load_events[k - 1].t_s;
    }
    result_.load_responses.back().Add(state, log.settle_band_deg, log.settle_hold_s);
  }
  // safety
  if (state.time_s >= scenario_.safety.arm_after_s) {
    result_.fall_reason = FallReason(scenario_.safety, state, height);
    if (!result_.fall_reason.empty()) result_.status = "fell";
  }
  for (Observer* o : observers_) o->OnStep(*sim_, result_);
  ended_ = !result_.fall_reason.empty() || result_.physics_steps >= steps_;
  return true;
}

const RunResult& RunDriver::Finish() {
  if (finished_) return result_;
  finished_ = ended_ = true;
  result_.end_time_s = sim_->truth().time_s;
  result_.final_state = sim_->truth();
  if (const auto* loco = sim_->locomotion()) {
    result_.mpc_failures = loco->mpc_failures();
    result_.wbic_failures = loco->wbic_failures();
  }
  result_.wall_time_s = WallSeconds() - wall_start_s_;
  for (Observer* o : observers_) o->OnEnd(*sim_, result_);
  return result_;
}

void RunDriver::SaveState(StateWriter& w) const {
  w(result_)(measured_updates_)(started_);
  sim_->SaveState(w);
}

void RunDriver::RestoreState(StateReader& r) {
  r(result_)(measured_updates_)(started_);
  sim_->RestoreState(r);
  // a checkpoint written when a signal stopped the run continues as a running one
  result_.status = "completed";
  result_.signal = 0;
}

RunResult RunDriver::Run() {
  while (Step()) {
  }
  return Finish();
}

namespace {

RunResult Execute(const Scenario& s, const std::string& out_dir, bool resume,
                  const std::vector<Observer*>& observers) {
  RunDriver driver(s);
  for (Observer* o : observers) driver.AddObserver(o);
  std::unique_ptr<LogObserver> log;
  std::optional<Rate> checkpoints;
  if (!out_dir.empty()) {
    PrepareOutputFolder(out_dir);
    std::optional<std::uint64_t> log_bytes;
    if (resume) {
      log_bytes = RestoreCheckpoint(out_dir, &driver);
    } else {
      SaveScenario(s, out_dir + "/scenario.resolved.yaml");
      SaveRobot(driver.sim().robot().params, out_dir + "/robot.resolved.yaml");
    }
    log = std::make_unique<LogObserver>(out_dir, StandardSignals(driver.sim().robot()),
                                        s.log.period_s, s.plant.physics_dt_s, log_bytes);
    driver.AddObserver(log.get());
    if (const double period = s.compensators.motor_map.checkpoint_period_s; period > 0) {
      checkpoints.emplace("motor_map.checkpoint_period_s", period, s.plant.physics_dt_s);
    }
  }
  while (driver.Step()) {
    if (checkpoints && driver.sim().now().Due(*checkpoints)) {
      WriteCheckpoint(out_dir, driver, log->Flush());
    }
  }
  // a stopped run can always be resumed; one that ended has nothing left to resume
  const bool interrupted = driver.result().status == "interrupted";
  if (!out_dir.empty() && interrupted) WriteCheckpoint(out_dir, driver, log->Flush());
  const RunResult result = driver.Finish();
  if (!out_dir.empty() && !interrupted) std::filesystem::remove(out_dir + "/checkpoint.bin");

  if (const auto* mm = result.status == "diverged" ? nullptr : driver.sim().motor_map()) {
    std::string save = s.compensators.motor_map.save_file;
    if (!save.empty() && std::filesystem::path(save).is_relative() && !out_dir.empty()) {
      save = out_dir + "/" + save;
    }
    if (!save.empty()) mm->Save(save);
    if (!out_dir.empty()) {
      // a split structure's roll map beside its pitch map
      for (int k = 0; k < mm->num_maps(); ++k) {
        auto file = [&](const std::string& name) { return out_dir + "/" + (k ? control::RollFile(name) : name); };
        mm->map(k).ExportCsv(file("map_weights.csv"));
        ExportAppliedForces(*mm, k, driver.sim().robot(), file("map_applied.csv"));
      }
    }
  }
  if (!out_dir.empty()) {
    WriteFileAtomically(out_dir + "/summary.json", SummaryJson(s, result).dump(2) + "\n");
  }
  return result;
}

}  // namespace

RunResult RunScenario(const Scenario& s, const std::string& out_dir,
                      const std::vector<Observer*>& observers) {
  return Execute(s, out_dir, false, observers);
}

RunResult ResumeScenario(const Scenario& s, const std::string& out_dir,
                         const std::vector<Observer*>& observers) {
  if (out_dir.empty()) throw ConfigError("--resume: give the folder of the run to continue");
  return Execute(s, out_dir, true, observers);
}

nlohmann::json SummaryJson(const Scenario& s, const RunResult& r) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); };
  const Metrics& m = r.steady;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["status"] = r.status;
  if (!r.fall_reason.empty()) j["fall_reason"] = r.fall_reason;
  if (r.signal) j["signal"] = r.signal;
  if (!r.diverged_component.empty()) {
    j["diverged"] = {{"component", r.diverged_component}, {"t_s", r.diverged_at_s}};
  }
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
    j["motor_map"] = {{"mode", s.compensators.motor_map.mode},
                      {"axes", s.compensators.motor_map.axes},
                      {"mean_reward", num(r.reward.mean())},
                      {"coverage", num(r.coverage.inputs ? r.coverage.fraction() : NAN)},
                      {"quantisation_error", num(r.coverage.inputs ? r.coverage.mean_quantisation() : NAN)}};
    if (s.compensators.motor_map.axes == "roll_pitch") {
      j["motor_map"]["structure"] = s.compensators.motor_map.structure;
    }
    for (const Window& w : r.windows) {
      j["windows"].push_back({{"from_s", w.from_s},
                              {"to_s", w.to_s},
                              {"map_on", w.map_on},
                              {"mean_pitch_deg", num(w.pitch_deg.mean())},
                              {"std_pitch_deg", num(w.pitch_deg.stddev())},
                              {"rms_pitch_deg", num(w.pitch_deg.rms())},
                              {"mean_roll_deg", num(w.roll_deg.mean())},
                              {"mean_vx_mps", num(w.vx_mps.mean())}});
    }
  }
  for (const LoadResponse& e : r.load_responses) {
    j["load_events"].push_back({{"t_s", e.t_s},
                                {"peak_abs_pitch_deg", e.peak_abs_pitch_deg},
                                {"peak_abs_roll_deg", e.peak_abs_roll_deg},
                                {"settle_s", num(e.settle_s)}});
  }
  j["wbic_failures"] = r.wbic_failures;
  return j;
}

}  // namespace mmc::experiment
