// The motor map as a plug-in of a run:
//   windows   the spans between its toggles, from when the controller walks, each with
//             the whole attitude (mean, sd, RMS, peak, stride mean, ripple of roll and
//             pitch; the RMS attitude error) and the forward speed, over
//             [from + log.window_settle_s, to)
//   steady    its reward, its forces per leg and their moment about the COM (means), and
//             the Kohonen layer's coverage of map 0's inputs (each input it acted on, once)
//             while it is on; at the end, the span of map 0's input weights (2nd to 98th
//             percentile per input)
//   log       mm_on, mm_reward, mm_f{x,y,z}_LEG (its own forces, B, N, as it output them)
//             and mm_m{x,y,z}_B (their reactions' moment about the COM for the stance feet)
//   files     the saved map (save_file), map_weights.csv and map_applied.csv (each neuron's
//             applied force per leg), and map.roll.* for a split structure's roll map
//   summary   "motor_map" (with "loaded_map": the loaded file's learned_s and
//             load_difference, where it records them) and "windows"
// The saved map records where it learned (its provenance, YAML):
//   load        the plant's load when the run ended (model::LoadParams)
//   learned_s   seconds of learning, those of the map it started from included
// (nothing of the run's files: a resumed run must save the same bytes as one never stopped)
// A map deployed as a static lookup on a plant whose load at t = 0 differs from the one
// its file records gets a one-line warning on stderr: a fixed map on another load can lean
// the robot more than no map.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "common/stats.h"
#include "compensators/motor_map/attitude_motor_map.h"
#include "compensators/plugin.h"

namespace mmc::compensators {

class MotorMapPlugin final : public PluginWithState<MotorMapPlugin> {
 public:
  using Params = AttitudeMotorMapParams;
  static constexpr const char* kSection = "motor_map";
  static constexpr const char* kSwitch = "motor_map.mode";
  static bool Enabled(const Params& p) { return p.mode != MapMode::kOff; }
  static std::uint32_t UsesOf(const Params&) { return control::kUsesNothingElse; }
  // A map file to start from is named relative to the scenario's folder.
  static void ResolvePaths(Params& p, const std::filesystem::path& dir);

  // Throws ConfigError naming the field if a window is shorter than one stride.
  MotorMapPlugin(const Params& p, const RunSetup& setup);

  const char* name() const override { return kSection; }
  std::unique_ptr<control::Compensator> TakeCompensator() override { return std::move(owned_); }
  std::vector<Column> Columns() const override;
  void Observe(const StepView& v) override;
  void Summarize(nlohmann::json* j) const override;
  void Export(const std::string& out_dir) const override;
  std::string Status(double t_s) const override;
  nlohmann::json Snapshot(double t_s) const override;
  bool SetEnabled(bool on) override;

  const AttitudeMotorMap& map() const { return *mm_; }

  struct Window {
    double from_s = 0.0, to_s = 0.0;
    bool map_on = false;
    AttitudeStats attitude;
    RunningStat vx_mps;
    template <class A>
    void State(A& ar) {
      ar(from_s)(to_s)(map_on)(attitude)(vx_mps);
    }
  };
  const std::vector<Window>& windows() const { return windows_; }

  template <class A>
  void State(A& ar) {
    ar(windows_)(reward_)(force_n_)(moment_nm_)(stance_force_n_)(coverage_)(measured_updates_)(end_s_);
  }

 private:
  Params params_;
  RunSetup setup_;
  std::unique_ptr<AttitudeMotorMap> owned_;
  AttitudeMotorMap* mm_;
  std::vector<Window> windows_;
  RunningStat reward_;               // over the steady window
  std::array<RunningStat, 3 * kNumLegs> force_n_;  // its forces, (x, y, z) per leg
  std::array<RunningStat, 3> moment_nm_;
  std::array<RunningStat, 3> stance_force_n_;
  motormap::Coverage coverage_;      // of map 0's inputs, over the steady window while on
  std::int64_t measured_updates_ = 0;  // the updates whose input coverage has counted
  // what the loaded map's file recorded: its seconds of learning, and how its load
  // differs from this run's at t = 0 ("" if it does not, or the file records none)
  bool loaded_provenance_ = false;
  double learned_before_s_ = 0.0;
  std::string load_difference_;
  std::int64_t iteration_at_start_ = 0;  // map 0's learning iterations when the run began
  double end_s_ = 0.0;                   // the last step observed
};

}  // namespace mmc::compensators
