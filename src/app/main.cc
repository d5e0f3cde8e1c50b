// cheetah-mmc: the command-line front end.
//   cheetah-mmc info [--set key=value]...
//   cheetah-mmc run SCENARIO.yaml [--set key=value]... [--out DIR] [--quiet]
//   cheetah-mmc run --resume DIR [--quiet]
//   cheetah-mmc view SCENARIO.yaml [--set key=value]...
//   cheetah-mmc render SCENARIO.yaml [--video out.mp4] [--snapshot t1,t2,...] [--camera side|track|free]
// Exit codes: 0 success, 1 the run failed (the robot fell, or the simulation diverged),
// 2 bad input, 3 rendering unavailable (no OpenGL context, no ffmpeg), 128 + N stopped by
// signal N (SIGINT 130, SIGTERM 143) after writing its results with status interrupted.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "app/render.h"
#include "app/viewer.h"
#include "experiment/robot_report.h"
#include "experiment/runner.h"
#include "experiment/scenario.h"
#include "model/load.h"
#include "model/robot_description.h"
#include "model/scene.h"

namespace {

using mmc::experiment::Scenario;

struct RenderOptions {
  std::string video;
  std::vector<double> snapshots;
  std::string out_dir = "out/render";
  double fps = 30.0;
  mmc::app::RenderParams params;
};

// The render parameters with the cameras tracking the robot's torso.
mmc::app::RenderParams Tracking(mmc::app::RenderParams p, const mmc::experiment::ClosedLoop& sim) {
  p.body = sim.robot().index.body_id;
  return p;
}

// Writes a frame every 1/fps s to the video and a PNG at each snapshot time
// (out_dir/snapshot_<t>s.png), as an observer of the run.
class RenderObserver final : public mmc::experiment::Observer {
 public:
  // `sim` must outlive the observer: its plant's data is what is drawn.
  RenderObserver(mmc::experiment::ClosedLoop& sim, const RenderOptions& o)
      : o_(o), plant_(&sim.plant()), renderer_(sim.plant().model(), Tracking(o.params, sim)), shots_(o.snapshots) {
    if (!o.video.empty()) {
      video_ = std::make_unique<mmc::app::FfmpegWriter>(o.video, renderer_.width(), renderer_.height(), o.fps);
    }
    std::filesystem::create_directories(o.out_dir);
    std::sort(shots_.begin(), shots_.end());
    frames_ = std::llround(sim.scenario().duration_s * o.fps);
    dt_ = sim.scenario().plant.physics_dt_s;
  }

  void OnStart(const mmc::experiment::ClosedLoop& sim) override { Draw(sim); }
  void OnStep(const mmc::experiment::ClosedLoop& sim, const mmc::experiment::RunResult&) override { Draw(sim); }
  void OnEnd(const mmc::experiment::ClosedLoop&, const mmc::experiment::RunResult&) override {
    if (!video_) return;
    video_->Close();
    std::cout << "wrote " << o_.video << " (" << frame_ << " frames)\n";
  }

 private:
  void Draw(const mmc::experiment::ClosedLoop& sim) {
    mjData* d = plant_->data_for_rendering();
    const double t = sim.truth().time_s;
    if (video_ && frame_ < frames_ && t + 0.5 * dt_ >= frame_ / o_.fps) {
      renderer_.Render(d, &rgb_);
      video_->Write(rgb_);
      ++frame_;
    }
    while (shot_ < shots_.size() && t + 0.5 * dt_ >= shots_[shot_]) {
      renderer_.Render(d, &rgb_);
      std::ostringstream name;
      name << o_.out_dir << "/snapshot_" << shots_[shot_] << "s.png";
      mmc::app::WritePng(name.str(), renderer_.width(), renderer_.height(), rgb_);
      std::cout << "wrote " << name.str() << "\n";
      ++shot_;
    }
  }

  RenderOptions o_;
  mmc::sim::Plant* plant_;
  mmc::app::OffscreenRenderer renderer_;
  std::unique_ptr<mmc::app::FfmpegWriter> video_;
  std::vector<double> shots_;
  std::vector<unsigned char> rgb_;
  long frames_ = 0, frame_ = 0;
  std::size_t shot_ = 0;
  double dt_ = 0.0;
};

// One line on the terminal, rewritten a few times a second of wall time: simulated time,
// real-time factor, attitude and the motor map's state. Erased when the run ends.
class ProgressObserver final : public mmc::experiment::Observer {
 public:
  void OnStep(const mmc::experiment::ClosedLoop& sim, const mmc::experiment::RunResult&) override {
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return;
    next_ = now + std::chrono::milliseconds(250);
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double t = sim.time_s();
    const auto& rpy = sim.truth().rpy;
    char line[160];
    std::snprintf(line, sizeof line, "\r t %.1f / %.1f s  %.1fx real time  pitch %+.2f deg  roll %+.2f deg",
                          t, sim.scenario().duration_s, t / std::max(wall, 1e-9),
                          rpy.y() * mmc::kDegPerRad, rpy.x() * mmc::kDegPerRad);
    std::cout << line;
    for (const auto& p : sim.plugins()) {
      if (const std::string status = p->Status(t); !status.empty()) std::cout << "  " << p->name() << " " << status;
    }
    std::cout << "\033[K" << std::flush;
    shown_ = true;
  }
  void OnEnd(const mmc::experiment::ClosedLoop&, const mmc::experiment::RunResult&) override {
    if (shown_) std::cout << "\r\033[K" << std::flush;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(),
                                        next_ = start_ + std::chrono::milliseconds(250);
  bool shown_ = false;
};

// The progress line's observers: none unless stdout is a terminal and not --quiet.
std::vector<mmc::experiment::Observer*> Progress(bool quiet, ProgressObserver* progress) {
  if (quiet || !isatty(STDOUT_FILENO)) return {};
  return {progress};
}

// SIGINT and SIGTERM end the run at its next step; its results are written as usual.
void StopOnSignals() {
  for (int sig : {SIGINT, SIGTERM}) std::signal(sig, [](int s) { mmc::experiment::RequestStop(s); });
}

// Says on stderr why a run did not complete, and gives the exit code.
int ExitCode(const mmc::experiment::RunResult& r) {
  using mmc::experiment::RunStatus;
  switch (r.status) {
    case RunStatus::kCompleted:
      return 0;
    case RunStatus::kFell:
      std::cerr << "the robot fell: " << r.fall_reason << "\n";
      return 1;
    case RunStatus::kDiverged:
      std::cerr << "error: the simulation diverged: a NaN or infinity in the " << r.diverged_component
                << " at t = " << r.diverged_at_s << " s\n";
      return 1;
    case RunStatus::kInterrupted:
      std::cerr << "interrupted by signal " << r.signal << " at t = " << r.end_time_s << " s\n";
      return 128 + r.signal;
  }
  return 1;
}

int Render(const Scenario& s, const RenderOptions& o) {
  mmc::experiment::RunDriver driver(s);
  RenderObserver render(driver.sim(), o);
  driver.AddObserver(&render);
  return ExitCode(driver.Run());
}

// The robot report as JSON; exit 2 if the robot cannot hold its stand pose, nominal or loaded.
int Info(const Scenario& s) {
  const nlohmann::json j = mmc::experiment::RobotReport(s);
  std::cout << j.dump(2) << "\n";
  const double worst = j["stand_torque_of_limit_max"];
  if (worst > 1.0) {
    std::cerr << "error: " << s.robot << ": the robot cannot stand: holding its stand pose needs "
              << mmc::FormatNumber(100.0 * worst) << " % of the torque limit of joint '"
              << j["stand_torque_worst_joint"].get<std::string>()
              << "' (allowed range [0, 100] %); give a stand pose or body height it can hold, or "
                 "stronger motors\n";
    return 2;
  }
  const double loaded = j["stand_torque_loaded_of_limit_max"], share_max = j["stand_torque_share_max"];
  if (loaded > share_max) {
    std::string load;
    for (const mmc::FieldDifference& f : mmc::DiffParams(mmc::SaveParams(mmc::model::LoadParams{}), mmc::SaveParams(s.load))) {
      load += (load.empty() ? "" : ", ") + f.key + " " + f.b;
    }
    const double extension = j["stand_leg_extension_that_holds"];
    std::cerr << "error: " << s.robot << ": with the load " << (load.empty() ? "none" : load)
              << ", holding the stand pose needs " << mmc::FormatNumber(100.0 * loaded)
              << " % of the torque limit of joint '" << j["stand_torque_loaded_worst_joint"].get<std::string>()
              << "' (allowed range [0, " << mmc::FormatNumber(100.0 * share_max)
              << "] %, the robot YAML's stand_torque_share_max); "
              << (extension > 0.0 ? "the computed pose at stand_leg_extension " + mmc::FormatNumber(extension) +
                                        " (with no stand_q_rad, body_height_m or stand_keyframe) keeps every "
                                        "joint within it"
                                  : std::string("no stand_leg_extension up to 0.95 does: give a stand pose it "
                                                "can hold, or stronger motors"))
              << "\n";
    return 2;
  }
  return 0;
}

// A first word that is no option and no subcommand is said so, with the list.
bool KnownSubcommand(CLI::App& app, const std::string& word) {
  if (word.empty() || word[0] == '-') return true;
  std::string names;
  bool known = false;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known = known || sub->get_name() == word;
  }
  if (!known) {
    std::cerr << "error: unknown subcommand '" << word << "'; the subcommands are " << names
              << " (cheetah-mmc --help)\n";
  }
  return known;
}

// --snapshot's list of times, s.
std::vector<double> SnapshotTimes(const std::string& text) {
  std::vector<double> times;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    try {
      times.push_back(std::stod(item));
    } catch (const std::exception&) {
      throw mmc::ConfigError("--snapshot: '" + item + "' is not a time in seconds");
    }
  }
  return times;
}

// Runs s into out_dir (resume: continues the run there from its checkpoint), printing the
// summary; the exit code of its end.
int Run(const Scenario& s, const std::string& out_dir, bool quiet, bool resume = false) {
  StopOnSignals();
  ProgressObserver progress;
  const auto r = resume ? mmc::experiment::ResumeScenario(s, out_dir, Progress(quiet, &progress))
                        : mmc::experiment::RunScenario(s, out_dir, Progress(quiet, &progress));
  std::cout << mmc::experiment::SummaryJson(s, r).dump(2) << "\nwrote " << std::filesystem::absolute(out_dir).string()
            << "\n";
  return ExitCode(r);
}

int RenderCommand(const Scenario& s, RenderOptions o, const std::string& snapshot_list) {
  o.snapshots = SnapshotTimes(snapshot_list);
  if (o.video.empty() && o.snapshots.empty()) throw mmc::ConfigError("render: give --video, --snapshot or both");
  StopOnSignals();
  return Render(s, o);
}

// The render subcommand, writing its options into the pointed-to values.
CLI::App* AddRender(CLI::App& app, std::string* scenario_path, std::vector<std::string>* overrides, RenderOptions* o,
                    std::string* snapshot_list) {
  CLI::App* render = app.add_subcommand("render", "Render a scenario offscreen to MP4 and PNG snapshots "
                                                   "(no display needed: run under xvfb-run -a)");
  render->add_option("scenario", *scenario_path, "Scenario YAML file")->required();
  render->add_option("--set", *overrides, "Override a scenario field (repeatable)")
      ->type_name("KEY=VALUE");
  render->add_option("--video", o->video, "MP4 file to write");
  render->add_option("--snapshot", *snapshot_list, "Times in s for PNG snapshots, e.g. 1,2.5");
  render->add_option("--camera", o->params.camera, "Camera: side, front, track or free")
      ->check(CLI::IsMember({"side", "front", "track", "free"}));
  render->add_option("--fps", o->fps, "Video frame rate")->check(CLI::Range(1.0, 240.0));
  render->add_option("--width", o->params.width, "Frame width")->check(CLI::Range(16, 1280));
  render->add_option("--height", o->params.height, "Frame height")->check(CLI::Range(16, 720));
  render->add_option("--out", o->out_dir, "Folder for snapshots (default out/render)");
  return render;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cheetah-mmc: Mini Cheetah attitude control with MPC, WBIC and a motor map"};
  app.require_subcommand(1);

  std::vector<std::string> overrides;
  std::string info_scenario;
  auto* info = app.add_subcommand("info", "Print the robot's description and masses as JSON (nominal and plant)");
  info->add_option("scenario", info_scenario, "A scenario file (default: the defaults)");
  info->add_option("--set", overrides, "Override a scenario field, e.g. load.front_leg_mass_scale=2")
      ->type_name("KEY=VALUE");

  std::string scenario_path, out_dir, resume_dir;
  auto* run = app.add_subcommand("run", "Run a scenario and write its results");
  run->add_option("scenario", scenario_path, "Scenario YAML file");
  run->add_option("--resume", resume_dir,
                  "Continue the run in this folder from its last checkpoint "
                  "(checkpoint_period_s), exactly as if it had never stopped");
  run->add_option("--set", overrides, "Override a scenario field (repeatable)")
      ->type_name("KEY=VALUE");
  run->add_option("--out", out_dir, "Output folder (default: out/<scenario name>)");
  bool quiet = false;
  run->add_flag("--quiet,-q", quiet, "No progress line (there is none when stdout is not a terminal)");

  auto* view = app.add_subcommand("view", "Watch a scenario in an interactive window. Keys:\n" +
                                              mmc::app::ViewerKeyHelp());
  view->add_option("scenario", scenario_path, "Scenario YAML file")->required();
  view->add_option("--set", overrides, "Override a scenario field (repeatable)")
      ->type_name("KEY=VALUE");

  RenderOptions render_opt;
  std::string snapshot_list;
  CLI::App* render = AddRender(app, &scenario_path, &overrides, &render_opt, &snapshot_list);

  if (argc > 1 && !KnownSubcommand(app, argv[1])) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (*info) {
      return Info(info_scenario.empty() ? mmc::experiment::DefaultScenario(overrides)
                                        : mmc::experiment::LoadScenario(info_scenario, overrides));
    }
    if (*run && !resume_dir.empty()) {
      if (!scenario_path.empty() || !overrides.empty() || !out_dir.empty()) {
        throw mmc::ConfigError("--resume continues a run as it was: give no scenario, --set or --out");
      }
      return Run(mmc::experiment::LoadScenario(resume_dir + "/scenario.resolved.yaml", {}), resume_dir, quiet,
                 true);
    }
    if (*run && scenario_path.empty()) throw mmc::ConfigError("run: give a scenario file, or --resume DIR");
    if (run->count("--out") > 0 && out_dir.empty()) {
      throw mmc::ConfigError("--out: the folder name is empty; give a folder, or leave --out out for out/<scenario name>");
    }
    const Scenario s = mmc::experiment::LoadScenario(scenario_path, overrides);
    if (*view) return mmc::app::RunViewer(s);
    if (*render) return RenderCommand(s, render_opt, snapshot_list);
    return Run(s, out_dir.empty() ? "out/" + s.name : out_dir, quiet);
  } catch (const mmc::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const mmc::app::RenderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
