// The Motor Map Controller in the loop: attitude compensation for a quadruped, of pitch
// alone (the paper) or of roll and pitch together.
//
// Per axis a, the map sees the error and the rate, in deg and deg/s:
//   pitch: e_p = theta - theta_ref, edot_p = w_B,y        roll: e_r = phi - phi_ref, edot_r = w_B,x
// and is rewarded with the paper's eq. 2, R_a = -e_a^2 - beta edot_a^2 / (e_a^4 + 1).
// Outputs, `output: leg_forces` (the paper): 12 forces, (f_x, f_y, f_z) per leg in the body
// frame B, in the leg controller's convention: the force the foot applies to the ground, so
// tau_ff,i = J_i^T f_i (J_i = d p_BF / d q). A stance leg gets its force; a swing leg none.
// `output: body_torque`: each axis's map has one output, the torque it asks of the ground
// about that axis (tau_x for roll, tau_y for pitch, N m, in B), explored with the amplitude
// torque_alpha_nm; `roll_torque`: the pitch map's 12 forces and the roll map's torque. A
// torque goes to the feet as the least-norm vertical forces that sum to zero:
//   f_z = G tau,   G = A^T (A A^T)^-1 [first two columns],
//   A = [-y_i; x_i; 1] over the feet i (3 x 4),  p_BF,i = R_WB^T (p_WF,i - p_WB) (m)
// since a vertical reaction -f_z,i at p_BF,i has the moment (-y_i f_z,i, x_i f_z,i) about B.
// A map then searches only the one direction its reward sees, where 12 forces also drift
// in the directions it does not (opposite couples at the front and hind legs, a net force).
//
// axes pitch: one map over (e_p, edot_p), reward R_p.
// axes roll_pitch, structure split: the pitch map above plus a roll map over (e_r, edot_r)
//   with reward R_r; their forces add. The roll map takes `map` with seed + 1.
// axes roll_pitch, structure joint: one map over (e_p, edot_p, e_r, edot_r) with reward
//   R_p + R_r; `map` gives one axis's per-input values, repeated for roll.
//
// With mirror_symmetric, each map acts in its half of the left-right split of a pair's
// forces (M = diag(1, -1, 1) mirrors a force in the sagittal plane, P = diag(0, 1, 1)):
//   pitch map, symmetric:      f_L = a,  f_R = M a,    a = (O_L + M O_R) / 2
//   roll map,  antisymmetric:  f_L = d,  f_R = -M d,   d = P (O_L - M O_R) / 2
// so over a gait cycle the pitch map cannot roll the robot and the roll map cannot pitch
// it; the roll map drops the opposite fore-aft forces, which would only yaw it. The joint map
// needs all 12 outputs free, so it rejects mirror_symmetric; a torque map ignores it. The
// clamp at max_force_n limits each component of the sum that is applied.
//
// Each learning iteration gives the maps the gait's cycle phase (GaitPhase::CyclePhase),
// which their phase credit (map.phase_bins > 0) bins.
//
// Modes: off; learn (MotorMap::Learn every learn_period_s, the output held in between);
// deploy (a static lookup every deploy_period_s, up to every physics step); never_ending
// (learning that keeps a plasticity floor). `toggle_times_s` switches the map off and on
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

struct AttitudeMotorMapParams {
  std::string mode = "off";          // off | learn | deploy | never_ending
  std::string axes = "pitch";        // pitch | roll_pitch
  std::string structure = "split";   // split | joint: how roll_pitch is learned
  std::string output = "leg_forces"; // leg_forces | body_torque | roll_torque (see above)
  double torque_alpha_nm = 2.0;      // a torque map's exploration amplitude, N m
  double learn_period_s = 0.01;      // 100 Hz (Table 1)
  double deploy_period_s = 0.0001;   // 10 kHz; must be a multiple of the physics step
  double beta = 0.001;               // reward weight of the rate term
  double pitch_ref_deg = 0.0;
  double roll_ref_deg = 0.0;
  double max_force_n = 60.0;         // safety clamp on each applied component
  bool mirror_symmetric = true;      // each map in its left-right half (see above)
  bool enabled = true;               // at t = 0
  std::vector<double> toggle_times_s = {};
  std::string load_file;             // a saved map to start from ("" = fresh); split: + RollFile
  std::string save_file;             // where to save the map at the end ("" = nowhere)
  // how often a run with an output folder saves a checkpoint of everything it would need
  // to continue (cheetah-mmc run --resume DIR), s of simulated time; 0: only when a
  // signal stops it
  double checkpoint_period_s = 0.0;
  motormap::MotorMapParams map = RobotMapDefaults();

  // The library's defaults (Table 1), with the robot's dimensions and two choices
  // measured on this robot (README): the rate is scaled by 10 deg/s per degree in
  // the winner search, so that the trot's rate swings do not drown the error, and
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
    v("axes", axes, Choices{"pitch", "roll_pitch"});
    v("structure", structure, Choices{"split", "joint"});
    v("output", output, Choices{"leg_forces", "body_torque", "roll_torque"});
    v("torque_alpha_nm", torque_alpha_nm, Range{0.0, 100.0});
    v("learn_period_s", learn_period_s, Range{1e-4, 1.0});
    v("deploy_period_s", deploy_period_s, Range{1e-5, 1.0});
    v("beta", beta, Range{0.0, 100.0});
    v("pitch_ref_deg", pitch_ref_deg, Range{-45.0, 45.0});
    v("roll_ref_deg", roll_ref_deg, Range{-45.0, 45.0});
    v("max_force_n", max_force_n, Range{0.0, 500.0});
    v("mirror_symmetric", mirror_symmetric);
    v("enabled", enabled);
    v("toggle_times_s", toggle_times_s, Range{0.0, 1e6});
    v("load_file", load_file);
    v("save_file", save_file);
    v("checkpoint_period_s", checkpoint_period_s, Range{0.0, 1e6});
    v.Section("map", map);
  }
};

// Whether the map acts at time t_s: a mode other than off, `enabled` at 0, flipped at
// every toggle time passed.
bool MotorMapEnabledAt(const AttitudeMotorMapParams& p, double t_s);
// `enabled` at 0, flipped at every toggle time passed (whatever the mode).
bool ToggledOnAt(const AttitudeMotorMapParams& p, double t_s);
// The file of the split structure's roll map beside `file`: "dir/map.bin" -> "dir/map.roll.bin".
std::string RollFile(const std::string& file);

class AttitudeMotorMap final : public WithState<AttitudeMotorMap, Compensator> {
 public:
  static constexpr int kInputsPerAxis = 2;           // error, rate
  static constexpr int kNumOutputs = 3 * kNumLegs;   // a force per leg (leg_forces)
  using Vector = motormap::MotorMap::Vector;

  explicit AttitudeMotorMap(const AttitudeMotorMapParams& params);

  const char* name() const override { return "motor_map"; }
  // The maps' weights are their learned state: Reset keeps them.
  void Reset(const RobotState&) override;
  // learn_period_s when learning, deploy_period_s when deployed.
  double period_s() const override;
  // Reads the state, learns or looks up, and writes the forces.
  void Update(const RobotState& estimate, const CompensatorContext& context,
              CompensatorOutput* out) override;
  std::unique_ptr<Compensator> Clone() const override { return std::make_unique<AttitudeMotorMap>(*this); }

  bool enabled_at(double t_s) const {
    return override_ ? *override_ : ToggledOnAt(params_, t_s);
  }
  // Switches the map on or off from now on, whatever the toggle times say (the viewer).
  void SetEnabled(bool on) { override_ = on; }
  // 1, or 2 for the split structure: map 0 is the pitch (or joint) map, map 1 the roll map.
  int num_maps() const { return static_cast<int>(maps_.size()); }
  const motormap::MotorMap& map(int k = 0) const { return maps_[k].map; }
  motormap::MotorMap& map(int k = 0) { return maps_[k].map; }
  // The input of map k's last update (deg, deg/s; see above for the order).
  const Vector& input(int k = 0) const { return maps_[k].input; }
  const AttitudeMotorMapParams& params() const { return params_; }
  // A static lookup (mode deploy), rather than learning.
  bool deployed() const { return deploy_; }
  // What the map does at t_s, for displays: "off", "deployed" or "learning".
  const char* state_at(double t_s) const {
    return !enabled_at(t_s) ? "off" : deployed() ? "deployed" : "learning";
  }
  // The reward of the last update, summed over the axes the maps see.
  double last_reward() const { return reward_; }
  // The forces map k alone applies for its output: its projection, then the clamp
  // (a torque map's: through the feet of the last update).
  LegVectors Applied(const Vector& output, int k = 0) const;
  // A torque map's G of the last update: column 0 takes tau_x, column 1 tau_y to f_z (1/m).
  const Eigen::Matrix<double, kNumLegs, 2>& torque_to_fz() const { return torque_to_fz_; }
  // Lookups and learning iterations so far, while on.
  std::int64_t updates() const { return updates_; }
  // Saves map 0 to `file` and a split roll map to RollFile(file). Throws std::runtime_error.
  void Save(const std::string& file) const;

  template <class A>
  void State(A& ar) {
    for (Slot& m : maps_) ar(m.map)(m.input)(m.output)(m.reward);
    ar(reward_)(updates_)(was_enabled_)(override_)(torque_to_fz_);
  }

 private:
  // kNone, kSymmetric, kAntisymmetric: 12 forces; the others: torques about B's axes
  enum class Projection { kNone, kSymmetric, kAntisymmetric, kPitchTorque, kRollTorque, kPitchRollTorque };
  struct Slot {
    motormap::MotorMap map;
    Projection projection;
    Vector input, output;
    double reward = 0.0;
  };
  // The projected forces of one map's output, unclamped.
  LegVectors Project(const Vector& output, Projection projection) const;
  // G from the feet in `s`; kept as it was if the feet do not span a plane.
  void UpdateTorqueAllocation(const RobotState& s);

  AttitudeMotorMapParams params_;
  bool deploy_ = false;  // params_.mode, decided once
  bool roll_ = false;    // axes roll_pitch
  bool joint_ = false;   // one map over both axes
  bool torque_ = false;  // some map outputs a torque
  std::vector<Slot> maps_;
  double reward_ = 0.0;
  std::int64_t updates_ = 0;
  bool was_enabled_ = false;
  std::optional<bool> override_;
  Eigen::Matrix<double, kNumLegs, 2> torque_to_fz_ = Eigen::Matrix<double, kNumLegs, 2>::Zero();
};

}  // namespace mmc::control
