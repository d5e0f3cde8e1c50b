#include "experiment/runner.h"

#include <algorithm>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/atomic_file.h"
#include "common/stats_json.h"
#include "experiment/signals.h"

namespace mmc::experiment {
namespace {

std::atomic<int> stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler stores it");

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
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

constexpr char kCheckpointMagic[] = "MMC-CHECKPOINT-5";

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
                      "signal stops it, and every checkpoint_period_s until it ends)");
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
      roll_cycle_deg_(std::llround(s.locomotion.gait_period_s / s.plant.physics_dt_s)),
      pitch_cycle_deg_(std::llround(s.locomotion.gait_period_s / s.plant.physics_dt_s)),
      wall_start_s_(WallSeconds()) {
  result_.initial_state = sim_->truth();
  result_.steady = Metrics(s.locomotion.gait_period_s);
}

bool RunDriver::Step() {
  if (ended_) return false;
  if (!started_) {
    started_ = true;
    for (Observer* o : observers_) o->OnStart(*sim_);
  }
  if (const int signal = StopRequested()) {
    result_.status = RunStatus::kInterrupted;
    result_.signal = signal;
    ended_ = true;
    return false;
  }
  sim_->Step();
  if (const auto& d = sim_->diverged()) {
    result_.status = RunStatus::kDiverged;
    result_.diverged_component = d->component;
    result_.diverged_at_s = d->time_s;
    ended_ = true;
    return false;
  }
  ++result_.physics_steps;
  const RobotState& state = sim_->truth();
  const double height = sim_->HeightAboveGround();
  // metrics: the steady window's, and each compensator's own
  const LogParams& log = scenario_.log;
  const bool steady = state.time_s >= log.metrics_start_s;
  if (steady) {
    result_.steady.Add(state, height);
    result_.steady.AddMoments(sim_->GroundMoment_B(), sim_->PlannedMoment_B());
  }
  if (const int pass = sim_->terrain().Pass(state.p_WB.x()); pass >= 0) {
    if (static_cast<int>(result_.terrain_passes.size()) <= pass) result_.terrain_passes.resize(pass + 1);
    TerrainPass& p = result_.terrain_passes[pass];
    p.pitch_deg.Add(state.rpy.y() * kDegPerRad);
    p.attitude_sq_deg2.Add((state.rpy.x() * state.rpy.x() + state.rpy.y() * state.rpy.y()) * kDegPerRad * kDegPerRad);
  }
  for (const auto& p : sim_->plugins()) p->Observe({state, steady});
  // the answer to the latest load event, and to the latest push, until the next one
  const double roll_deg = state.rpy.x() * kDegPerRad, pitch_deg = state.rpy.y() * kDegPerRad;
  const double roll_cycle = roll_cycle_deg_.Add(roll_deg), pitch_cycle = pitch_cycle_deg_.Add(pitch_deg);
  const auto follow = [&](int started, const auto& events, std::vector<LoadResponse>* responses) {
    if (started == 0) return;
    if (static_cast<int>(responses->size()) < started) responses->emplace_back().t_s = events[started - 1].t_s;
    responses->back().Add(state.time_s, roll_deg, pitch_deg, roll_cycle, pitch_cycle, log.settle_band_deg,
                          log.settle_hold_s);
  };
  follow(sim_->load_events_applied(), scenario_.load_events, &result_.load_responses);
  follow(sim_->push_events_started(), scenario_.push_events, &result_.push_responses);
  const auto& faults = scenario_.plant.motor_faults;
  follow(static_cast<int>(std::count_if(faults.begin(), faults.end(),
                                        [&](const sim::MotorFault& f) { return state.time_s >= f.t_s; })),
         faults, &result_.motor_fault_responses);
  // safety
  if (state.time_s >= scenario_.safety.arm_after_s) {
    result_.fall_reason = FallReason(scenario_.safety, state, height);
    if (!result_.fall_reason.empty()) result_.status = RunStatus::kFell;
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
  if (const auto* c = sim_->controller(); c && c->compensators()) result_.safety = c->compensators()->counts();
  result_.compensators = nlohmann::json::object();
  for (const auto& p : sim_->plugins()) p->Summarize(&result_.compensators);
  result_.wall_time_s = WallSeconds() - wall_start_s_;
  for (Observer* o : observers_) o->OnEnd(*sim_, result_);
  return result_;
}

void RunDriver::SaveState(StateWriter& w) const {
  w(result_)(started_)(roll_cycle_deg_)(pitch_cycle_deg_);
  for (const auto& p : sim_->plugins()) p->SaveState(w);
  sim_->SaveState(w);
}

void RunDriver::RestoreState(StateReader& r) {
  r(result_)(started_)(roll_cycle_deg_)(pitch_cycle_deg_);
  for (const auto& p : sim_->plugins()) p->RestoreState(r);
  sim_->RestoreState(r);
  // a checkpoint written when a signal stopped the run continues as a running one
  result_.status = RunStatus::kCompleted;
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
    log = std::make_unique<LogObserver>(out_dir, StandardSignals(driver.sim()), s.log.period_s,
                                        s.plant.physics_dt_s, log_bytes);
    driver.AddObserver(log.get());
    if (s.checkpoint_period_s > 0) {
      checkpoints.emplace("checkpoint_period_s", s.checkpoint_period_s, s.plant.physics_dt_s);
    }
  }
  while (driver.Step()) {
    if (checkpoints && driver.sim().now().Due(*checkpoints)) {
      WriteCheckpoint(out_dir, driver, log->Flush());
    }
  }
  // a stopped run can always be resumed; one that ended has nothing left to resume
  const bool interrupted = driver.result().status == RunStatus::kInterrupted;
  // a backend or an engine whose state cannot be saved ends there
  const bool resumable = BackendCapabilities(s).checkpointable && PlantCapabilities(s).checkpointable;
  if (!out_dir.empty() && interrupted && resumable) WriteCheckpoint(out_dir, driver, log->Flush());
  const RunResult result = driver.Finish();
  if (!out_dir.empty() && !interrupted) std::filesystem::remove(out_dir + "/checkpoint.bin");
  // a diverged run's state is not worth keeping
  if (result.status != RunStatus::kDiverged) {
    for (const auto& p : driver.sim().plugins()) p->Export(out_dir);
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
  const Metrics& m = r.steady;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["seed"] = s.seed;
  j["status"] = NameOf(r.status, kRunStatusNames);
  if (!r.fall_reason.empty()) j["fall_reason"] = r.fall_reason;
  if (r.signal) j["signal"] = r.signal;
  if (!r.diverged_component.empty()) {
    j["diverged"] = {{"component", r.diverged_component}, {"t_s", r.diverged_at_s}};
  }
  j["end_time_s"] = r.end_time_s;
  j["physics_steps"] = r.physics_steps;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.end_time_s / std::max(r.wall_time_s, 1e-9);
  nlohmann::json steady = {{"from_s", s.log.metrics_start_s}, {"samples", m.attitude.pitch().count()}};
  AddAttitudeJson(m.attitude, &steady);
  steady["mean_abs_pitch_deg"] = JsonNumber(m.abs_pitch_deg.mean());
  steady["mean_height_m"] = JsonNumber(m.height_m.mean());
  steady["mean_vx_mps"] = JsonNumber(m.vx_mps.mean());
  steady["mean_vy_mps"] = JsonNumber(m.vy_mps.mean());
  steady["drift_xy_m"] = JsonNumber((m.p_end - m.p_start).head<2>().norm());
  steady["mean_ground_mx_B_nm"] = JsonNumber(m.ground_mx_nm.mean());
  steady["mean_ground_my_B_nm"] = JsonNumber(m.ground_my_nm.mean());
  steady["mean_planned_mx_B_nm"] = JsonNumber(m.planned_mx_nm.mean());
  steady["mean_planned_my_B_nm"] = JsonNumber(m.planned_my_nm.mean());
  j["steady"] = steady;
  for (std::size_t k = 0; k < r.terrain_passes.size(); ++k) {
    const TerrainPass& p = r.terrain_passes[k];
    j["terrain_passes"].push_back({{"pass", k},
                                   {"samples", p.pitch_deg.count()},
                                   {"rms_pitch_deg", JsonNumber(p.pitch_deg.rms())},
                                   {"rms_attitude_deg", JsonNumber(std::sqrt(p.attitude_sq_deg2.mean()))}});
  }
  // over the whole run
  j["lateral_drift_m"] = std::abs(r.final_state.p_WB.y() - r.initial_state.p_WB.y());
  j["distance_x_m"] = r.final_state.p_WB.x() - r.initial_state.p_WB.x();
  j["mpc_failures"] = r.mpc_failures;
  j["safety"] = {{"norm_clamped_steps", r.safety.norm_clamped},
                 {"rate_limited_steps", r.safety.rate_limited},
                 {"non_finite_steps", r.safety.non_finite}};
  j.update(r.compensators);
  for (const auto& [key, responses] : {std::pair{"load_events", &r.load_responses}, {"push_events", &r.push_responses},
                                       {"motor_faults", &r.motor_fault_responses}}) {
    for (const LoadResponse& e : *responses) {
      j[key].push_back({{"t_s", e.t_s},
                        {"peak_abs_pitch_deg", e.peak_abs_pitch_deg},
                        {"peak_abs_roll_deg", e.peak_abs_roll_deg},
                        {"settle_s", JsonNumber(e.settle_s)},
                        {"rms_attitude_10s_deg", JsonNumber(e.rms_attitude_deg())}});
    }
  }
  j["wbic_failures"] = r.wbic_failures;
  return j;
}

}  // namespace mmc::experiment
