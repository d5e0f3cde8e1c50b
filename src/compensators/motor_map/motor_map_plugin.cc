#include "compensators/motor_map/motor_map_plugin.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/stats_json.h"

namespace mmc::compensators {
namespace {

// The windows between the map's toggles.
std::vector<MotorMapPlugin::Window> MakeWindows(const AttitudeMotorMapParams& mm, const RunSetup& setup) {
  std::vector<double> edges = {setup.walking_from_s};
  for (double t : mm.toggle_times_s) {
    if (t > setup.walking_from_s && t < setup.duration_s) edges.push_back(t);
  }
  edges.push_back(setup.duration_s);
  std::vector<MotorMapPlugin::Window> w;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    MotorMapPlugin::Window win;
    win.from_s = edges[i];
    win.to_s = edges[i + 1];
    win.map_on = MotorMapEnabledAt(mm, 0.5 * (edges[i] + edges[i + 1]));
    win.attitude = AttitudeStats(setup.stride_s);
    const double measured = win.to_s - win.from_s - setup.window_settle_s;
    if (measured < setup.stride_s) {
      std::ostringstream e;
      e << setup.source << ": field 'motor_map.toggle_times_s': the window [" << win.from_s << ", "
        << win.to_s << ") s leaves " << measured << " s after log.window_settle_s (" << setup.window_settle_s
        << " s), shorter than one gait cycle (" << setup.stride_s
        << " s); allowed: windows of at least window_settle_s + one gait cycle";
      throw ConfigError(e.str());
    }
    w.push_back(win);
  }
  return w;
}

// What each neuron's output of map k applies, per leg (Fig. 6 shows applied forces, not
// weights).
void ExportAppliedForces(const AttitudeMotorMap& mm, int k, const model::RobotDescription& robot,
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

// The fields in which two loads differ, as "field a there, b here; ...", or "".
std::string LoadDifference(const model::LoadParams& there, const model::LoadParams& here) {
  std::string d;
  for (const FieldDifference& f : DiffParams(SaveParams(there), SaveParams(here))) {
    d += (d.empty() ? "" : "; ") + f.key + " " + f.a + " there, " + f.b + " here";
  }
  return d;
}

}  // namespace

void MotorMapPlugin::ResolvePaths(Params& p, const std::filesystem::path& dir) { ResolveBeside(dir, &p.load_file); }

MotorMapPlugin::MotorMapPlugin(const Params& p, const RunSetup& setup)
    : params_(p),
      setup_(setup),
      owned_(std::make_unique<AttitudeMotorMap>(p)),
      mm_(owned_.get()),
      windows_(MakeWindows(p, setup)) {
  iteration_at_start_ = mm_->map(0).iteration();
  const std::string& provenance = mm_->map(0).provenance();
  if (provenance.empty()) return;
  loaded_provenance_ = true;
  const std::string source = params_.load_file + ": the map's provenance";
  try {
    const YAML::Node record = ParseYaml(provenance, source);
    if (const YAML::Node s = record["learned_s"]) learned_before_s_ = s.as<double>();
    if (const YAML::Node load = record["load"]) {
      load_difference_ = LoadDifference(LoadParams<model::LoadParams>(load, source), setup.load);
    }
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": " + e.what());
  }
  if (params_.mode == MapMode::kDeploy && !load_difference_.empty()) {
    std::cerr << "warning: motor_map.load_file " << params_.load_file << " learned " << learned_before_s_
              << " s on another load (" << load_difference_ << "): deployed as a static lookup it can lean "
              << "the robot more than no map; motor_map.mode=never_ending follows the load\n";
  }
}

std::vector<Column> MotorMapPlugin::Columns() const {
  std::vector<Column> c;
  c.push_back({"mm_on", "1", [this](const RobotState& s) { return mm_->acting_at(s.time_s) ? 1.0 : 0.0; }});
  c.push_back({"mm_reward", "1", [this](const RobotState&) { return mm_->last_reward(); }});
  const char* kAxes[] = {"x", "y", "z"};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < 3; ++k) {
      c.push_back({std::string("mm_f") + kAxes[k] + "_" + setup_.robot->params.leg_names[leg], "N",
                   [this, leg, k](const RobotState&) { return mm_->last_forces()[leg][k]; }});
    }
  }
  for (int k = 0; k < 3; ++k) {
    c.push_back({std::string("mm_m") + kAxes[k] + "_B", "N m", [this, k](const RobotState&) { return mm_->last_moment_B()[k]; }});
  }
  return c;
}

void MotorMapPlugin::Observe(const StepView& v) {
  const RobotState& s = v.truth;
  end_s_ = s.time_s;
  if (v.steady) {
    reward_.Add(mm_->last_reward());
    for (int leg = 0; leg < kNumLegs; ++leg) {
      for (int k = 0; k < 3; ++k) force_n_[3 * leg + k].Add(mm_->last_forces()[leg][k]);
    }
    for (int k = 0; k < 3; ++k) moment_nm_[k].Add(mm_->last_moment_B()[k]);
    for (int k = 0; k < 3; ++k) stance_force_n_[k].Add(mm_->last_stance_force_B()[k]);
    // each input the map acted on, once: between updates it holds the same one
    if (mm_->updates() != measured_updates_) {
      measured_updates_ = mm_->updates();
      mm_->map().Measure(mm_->input(), &coverage_);
    }
  }
  for (Window& w : windows_) {
    if (s.time_s >= w.from_s + setup_.window_settle_s && s.time_s < w.to_s) {
      w.attitude.Add(s.time_s, s.rpy.x() * kDegPerRad, s.rpy.y() * kDegPerRad);
      w.vx_mps.Add(s.v_WB.x());
    }
  }
}

void MotorMapPlugin::Summarize(nlohmann::json* j) const {
  nlohmann::json& m = (*j)["motor_map"];
  m = {{"mode", NameOf(params_.mode, kMapModeNames)},
       {"axes", NameOf(params_.axes, kMapAxesNames)},
       // what drew the exploration: motor_map.map.seed (a split roll map's is one more),
       // for a fresh map and for one loaded from a file alike
       {"exploration_seed", params_.map.seed},
       {"mean_reward", JsonNumber(reward_.mean())},
       {"coverage", JsonNumber(coverage_.inputs ? coverage_.fraction() : NAN)},
       {"quantisation_error", JsonNumber(coverage_.inputs ? coverage_.mean_quantisation() : NAN)}};
  if (params_.axes == MapAxes::kRollPitch) m["structure"] = NameOf(params_.structure, kMapStructureNames);
  if (params_.guard_deg > 0.0) {
    m["guard"] = {{"trips", mm_->guard_trips()}, {"first_s", JsonNumber(mm_->first_trip_s())},
                  {"last_s", JsonNumber(mm_->last_trip_s())}};
  }
  if (loaded_provenance_) {
    m["loaded_map"] = {{"learned_s", learned_before_s_}, {"load_difference", load_difference_}};
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    m["mean_f_B_n"][setup_.robot->params.leg_names[leg]] = {
        JsonNumber(force_n_[3 * leg].mean()), JsonNumber(force_n_[3 * leg + 1].mean()), JsonNumber(force_n_[3 * leg + 2].mean())};
  }
  m["mean_moment_B_nm"] = {JsonNumber(moment_nm_[0].mean()), JsonNumber(moment_nm_[1].mean()), JsonNumber(moment_nm_[2].mean())};
  // what the map pushes the robot with: the net force on its stance feet (the others do not act)
  m["mean_stance_force_B_n"] = {JsonNumber(stance_force_n_[0].mean()), JsonNumber(stance_force_n_[1].mean()),
                                JsonNumber(stance_force_n_[2].mean())};
  // where map 0's input layer lies: the 2nd to 98th percentile of each input weight
  const auto& w_in = mm_->map(0).input_weights();
  for (int j = 0; j < w_in.cols(); ++j) {
    std::vector<double> v(w_in.rows());
    for (int i = 0; i < w_in.rows(); ++i) v[i] = w_in(i, j);
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return v[static_cast<std::size_t>(q * (v.size() - 1))]; };
    m["input_span"].push_back({at(0.02), at(0.98)});
  }
  for (const Window& w : windows_) {
    nlohmann::json e = {{"from_s", w.from_s}, {"to_s", w.to_s}, {"map_on", w.map_on}};
    AddAttitudeJson(w.attitude, &e);
    e["mean_vx_mps"] = JsonNumber(w.vx_mps.mean());
    (*j)["windows"].push_back(e);
  }
}

void MotorMapPlugin::Export(const std::string& out_dir) const {
  std::string save = params_.save_file;
  if (!save.empty() && std::filesystem::path(save).is_relative() && !out_dir.empty()) {
    save = out_dir + "/" + save;
  }
  if (!save.empty()) {
    YAML::Node record(YAML::NodeType::Map);
    record["load"] = SaveParams(setup_.LoadAt(end_s_));
    record["learned_s"] =
        learned_before_s_ + static_cast<double>(mm_->map(0).iteration() - iteration_at_start_) * params_.learn_period_s;
    mm_->set_provenance(YAML::Dump(record) + "\n");
    mm_->Save(save);
  }
  if (out_dir.empty()) return;
  // a split structure's roll map beside its pitch map
  for (int k = 0; k < mm_->num_maps(); ++k) {
    auto file = [&](const std::string& name) { return out_dir + "/" + (k ? RollFile(name) : name); };
    mm_->map(k).ExportCsv(file("map_weights.csv"));
    ExportAppliedForces(*mm_, k, *setup_.robot, file("map_applied.csv"));
  }
}

std::string MotorMapPlugin::Status(double t_s) const {
  return std::string(mm_->state_at(t_s)) + ", " + std::to_string(mm_->updates()) + " updates";
}

nlohmann::json MotorMapPlugin::Snapshot(double t_s) const {
  return {{"on", mm_->enabled_at(t_s)}, {"state", mm_->state_at(t_s)}, {"updates", mm_->updates()}};
}

bool MotorMapPlugin::SetEnabled(bool on) {
  mm_->SetEnabled(on);
  return true;
}

}  // namespace mmc::compensators
