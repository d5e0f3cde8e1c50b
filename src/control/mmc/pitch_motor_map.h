// The Motor Map Controller in the loop: pitch attitude compensation for a quadruped.
//
// Inputs (deg, deg/s): the pitch error e = theta - theta_ref and the pitch-rate error
// edot = w_B,y - 0 (the body's pitch rate). Outputs: 12 forces, (f_x, f_y, f_z) per leg in
// the body frame B, in the leg controller's convention: the force the foot applies to the
// ground, so tau_ff,i = J_i^T f_i (J_i = d p_BF / d q). A stance leg gets its force; a
// swing leg gets none. Reward: the paper's eq. 2, R = -e^2 - beta edot^2 / (e^4 + 1).
//
// Modes: off; learn (MotorMap::Learn every learn_period_s, the output held in between);
// deploy (a static lookup every deploy_period_s, up to every physics step); never_ending
// (learning that keeps a plasticity floor). With mirror_symmetric, the forces applied to
// a left and a right leg of the same pair are the mirror images of their mean,
//   f_R = (a_x, -a_y, a_z),  f_L = (a_x, a_y, a_z),  a = ((O_R + O_L)_x, (O_L - O_R)_y, (O_R + O_L)_z) / 2,
// so the map acts in the sagittal plane only: a pitch-only reward says nothing about roll,
// and left-right differences would otherwise wander and tip the robot over. The clamp
// at max_force_n limits each applied component, after that projection.
// `toggle_times_s` switches the map off and on
// at the given times (it starts `enabled`); while off it outputs zero and does not learn.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/robot_state.h"
#include "control/controller.h"
#include "motormap/motor_map.h"

namespace mmc::control {

struct PitchMotorMapParams {
  std::string mode = "off";          // off | learn | deploy | never_ending
  double learn_period_s = 0.01;      // 100 Hz (Table 1)
  double deploy_period_s = 0.0001;   // 10 kHz; must be a multiple of the physics step
  double beta = 0.001;               // reward weight of the rate term
  double pitch_ref_deg = 0.0;
  double max_force_n = 60.0;         // safety clamp on each output component
  bool mirror_symmetric = true;      // apply left-right mirrored forces (sagittal plane)
  bool enabled = true;               // at t = 0
  std::vector<double> toggle_times_s = {};
  std::string load_file;             // a saved map to start from ("" = fresh)
  std::string save_file;             // where to save the map at the end ("" = nowhere)
  motormap::MotorMapParams map = RobotMapDefaults();

  // The library's defaults (Table 1), with the robot's dimensions and two choices
  // measured on this robot (README): the pitch rate is scaled by 10 deg/s per degree in
  // the winner search, so that the trot's rate swings do not drown the pitch error, and
  // the exploration amplitudes are (2, 0, 10) N rather than (1, 1, 5): no lateral force,
  // which cannot help the pitch.
  static motormap::MotorMapParams RobotMapDefaults() {
    motormap::MotorMapParams p;
    p.n_in = 2;
    p.n_out = 12;
    p.input_scale = {1.0, 10.0};
    p.input_init_lo = {-10.0, -40.0};
    p.input_init_hi = {10.0, 40.0};
    p.alpha = {2.0, 0.0, 10.0};
    return p;
  }

  template <class V>
  void Visit(V& v) {
    v("mode", mode, Choices{"off", "learn", "deploy", "never_ending"});
    v("learn_period_s", learn_period_s, Range{1e-4, 1.0});
    v("deploy_period_s", deploy_period_s, Range{1e-5, 1.0});
    v("beta", beta, Range{0.0, 100.0});
    v("pitch_ref_deg", pitch_ref_deg, Range{-45.0, 45.0});
    v("max_force_n", max_force_n, Range{0.0, 500.0});
    v("mirror_symmetric", mirror_symmetric);
    v("enabled", enabled);
    v("toggle_times_s", toggle_times_s, Range{0.0, 1e6});
    v("load_file", load_file);
    v("save_file", save_file);
    v.Section("map", map);
  }
};

// Whether the map acts at time t_s: a mode other than off, `enabled` at 0, flipped at
// every toggle time passed.
bool MotorMapEnabledAt(const PitchMotorMapParams& p, double t_s);
// `enabled` at 0, flipped at every toggle time passed (whatever the mode).
bool ToggledOnAt(const PitchMotorMapParams& p, double t_s);

class PitchMotorMap final : public Compensator {
 public:
  static constexpr int kNumInputs = 2;               // pitch error, pitch-rate error
  static constexpr int kNumOutputs = 3 * kNumLegs;   // a force per leg

  explicit PitchMotorMap(const PitchMotorMapParams& params);

  const char* name() const override { return "motor_map"; }
  // The map's weights are its learned state: Reset keeps them.
  void Reset(const RobotState&) override { map_.ClearPending(); }
  // learn_period_s when learning, deploy_period_s when deployed.
  double period_s() const override;
  // Reads the state, learns or looks up, and writes the forces.
  void Update(const RobotState& estimate, const CompensatorContext& context,
              CompensatorOutput* out) override;
  std::unique_ptr<Compensator> Clone() const override { return std::make_unique<PitchMotorMap>(*this); }

  bool enabled_at(double t_s) const {
    return override_ ? *override_ : ToggledOnAt(params_, t_s);
  }
  // Switches the map on or off from now on, whatever the toggle times say (the viewer).
  void SetEnabled(bool on) { override_ = on; }
  const motormap::MotorMap& map() const { return map_; }
  motormap::MotorMap& map() { return map_; }
  const PitchMotorMapParams& params() const { return params_; }
  // A static lookup (mode deploy), rather than learning.
  bool deployed() const { return deploy_; }
  double last_reward() const { return reward_; }
  // The forces applied for a map output: the mirror projection, then the clamp.
  LegVectors Applied(const motormap::MotorMap::Vector& output) const;
  // The input of the last update: (pitch error deg, pitch rate deg/s).
  const motormap::MotorMap::Vector& input() const { return input_; }
  // Lookups and learning iterations so far, while on.
  std::int64_t updates() const { return updates_; }

 private:
  PitchMotorMapParams params_;
  bool deploy_ = false;  // params_.mode, decided once
  motormap::MotorMap map_;
  motormap::MotorMap::Vector input_, output_;
  double reward_ = 0.0;
  std::int64_t updates_ = 0;
  bool was_enabled_ = false;
  std::optional<bool> override_;
};

}  // namespace mmc::control
