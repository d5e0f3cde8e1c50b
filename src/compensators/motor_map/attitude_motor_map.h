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
// Each learning iteration gives the maps the gait's cycle phase, which their phase credit
// (map.phase_bins > 0) bins.
//
// Two named alternatives beside the paper's rule, both reading only the estimate and the
// stance flags (docs/ROCKING.md measures why): `stance_projection: own_axis` projects each
// map's forces, for the feet in stance, onto those whose moment about the COM has no
// component about the axes the map is not rewarded on (control/compensation/
// stance_projection.h: the pitch map's keep pitch, the roll map's roll, the joint map's
// both; yaw never), and `own_axis_sagittal` the same with no lateral force on a stance
// foot, so that the roll a diagonal pair's pitch forces make is cancelled by vertical and
// fore-aft forces rather than by lateral ones, which sway the robot; `stance_net_force:
// least` then keeps each map's moment and makes its forces' net force the least it can be
// (LeastNetForce), which the reward, seeing the attitude only, leaves free (`free`: as the
// projection leaves it);
// `output_filter_cycles` = n > 0 low-passes each deployed map's output with a time
// constant of n gait cycles, tau = n T (T = context.gait_period_s):
//   o_f <- o_f + (1 - e^(-dt / tau)) (o - o_f),   dt = deploy_period_s,
// before the projection (a learning map acts with its outputs as drawn, so that each
// action is credited as it was taken). Then each applied component is scaled by
// output_scale (f_x, f_y, f_z) and by output_legs (per leg): studies of which forces do
// what, and the safety stage's test.
//
// `guard_deg` > 0, a guard beside the paper's rule: when the attitude passes it about
// either axis, |phi - phi_ref| or |theta - theta_ref| > guard_deg (the references without
// their excursions), the map trips. It outputs zero and does not learn for guard_hold_s,
// so that the host controller catches the robot, and a learning map starts again from the
// state it began the run with (fresh, or its load_file), its exploration drawn anew: what it
// learned drove the robot there. A deployed map is kept as it is.
//
// Modes: off; learn (MotorMap::Learn every learn_period_s, the output held in between);
// deploy (a static lookup every deploy_period_s, up to every physics step); never_ending
// (learning that keeps a plasticity floor). `toggle_times_s` switches the map off and on
// at the given times (it starts `enabled`); while off it outputs zero and does not learn.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/robot_state.h"
#include "control/compensation/stance_projection.h"
#include "control/controller.h"
#include "motormap/motor_map.h"

namespace mmc::compensators {

using control::CompensatorContext;
using control::CompensatorOutput;

enum class MapMode { kOff, kLearn, kDeploy, kNeverEnding };
inline constexpr Names<MapMode, 4> kMapModeNames = {{{MapMode::kOff, "off"},
                                                     {MapMode::kLearn, "learn"},
                                                     {MapMode::kDeploy, "deploy"},
                                                     {MapMode::kNeverEnding, "never_ending"}}};
enum class MapAxes { kPitch, kRollPitch };
inline constexpr Names<MapAxes, 2> kMapAxesNames = {{{MapAxes::kPitch, "pitch"},
                                                     {MapAxes::kRollPitch, "roll_pitch"}}};
enum class MapStructure { kSplit, kJoint };
inline constexpr Names<MapStructure, 2> kMapStructureNames = {{{MapStructure::kSplit, "split"},
                                                               {MapStructure::kJoint, "joint"}}};
enum class MapOutput { kLegForces, kBodyTorque, kRollTorque };
inline constexpr Names<MapOutput, 3> kMapOutputNames = {{{MapOutput::kLegForces, "leg_forces"},
                                                         {MapOutput::kBodyTorque, "body_torque"},
                                                         {MapOutput::kRollTorque, "roll_torque"}}};
enum class StanceProjection { kNone, kOwnAxis, kOwnAxisSagittal };
inline constexpr Names<StanceProjection, 3> kStanceProjectionNames = {
    {{StanceProjection::kNone, "none"},
     {StanceProjection::kOwnAxis, "own_axis"},
     {StanceProjection::kOwnAxisSagittal, "own_axis_sagittal"}}};

enum class StanceNetForce { kFree, kLeast };
inline constexpr Names<StanceNetForce, 2> kStanceNetForceNames = {
    {{StanceNetForce::kFree, "free"}, {StanceNetForce::kLeast, "least"}}};

struct AttitudeMotorMapParams {
  MapMode mode = MapMode::kOff;
  MapAxes axes = MapAxes::kPitch;
  MapStructure structure = MapStructure::kSplit;  // how roll_pitch is learned
  MapOutput output = MapOutput::kLegForces;       // see above
  // this project's defaults (the tuned profile); the paper has none and 0
  StanceProjection stance_projection = StanceProjection::kOwnAxis;
  StanceNetForce stance_net_force = StanceNetForce::kFree;
  double output_filter_cycles = 1.0;  // tau of the deployed output's low-pass, gait cycles; 0 none
  std::array<double, 3> output_scale = {1.0, 1.0, 1.0};       // applied f_x, f_y, f_z
  std::array<double, kNumLegs> output_legs = {1.0, 1.0, 1.0, 1.0};  // applied per leg
  double torque_alpha_nm = 2.0;      // a torque map's exploration amplitude, N m
  double learn_period_s = 0.01;      // 100 Hz (Table 1)
  double deploy_period_s = 0.0001;   // 10 kHz; must be a multiple of the physics step
  double beta = 0.001;               // reward weight of the rate term
  double pitch_ref_deg = 0.0;
  double roll_ref_deg = 0.0;
  // Excursions of the map's reference while it learns, so that cells away from zero error
  // win and learn to push back: each reference moves to a value drawn uniformly within
  // +-excursion_deg, held for excursion_hold_s, until excursion_until_s (0 = none).
  double excursion_deg = 0.0;
  double excursion_hold_s = 1.0;
  double excursion_until_s = 0.0;
  double max_force_n = 60.0;         // safety clamp on each applied component
  double guard_deg = 0.0;            // see above; 0 = none (the paper)
  double guard_hold_s = 2.0;         // how long a tripped map stays off
  bool mirror_symmetric = true;      // each map in its left-right half (see above)
  bool enabled = true;               // at t = 0
  std::vector<double> toggle_times_s = {};
  std::string load_file;             // a saved map to start from ("" = fresh); split: + RollFile
  std::string save_file;             // where to save the map at the end ("" = nowhere)
  motormap::MotorMapParams map = RobotMapDefaults();

  // The library's defaults (Table 1), with the robot's dimensions and two choices
  // measured on this robot (docs/METHOD.md): the rate is scaled by 10 deg/s per degree in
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
    v("mode", mode, kMapModeNames);
    v("axes", axes, kMapAxesNames);
    v("structure", structure, kMapStructureNames);
    v("output", output, kMapOutputNames);
    v("stance_projection", stance_projection, kStanceProjectionNames);
    v("stance_net_force", stance_net_force, kStanceNetForceNames);
    v("output_filter_cycles", output_filter_cycles, Range{0.0, 1000.0}, kUnitless);
    v("output_scale", output_scale, Range{-100.0, 100.0}, kUnitless, Labels{"f_x", "f_y", "f_z"});
    v("output_legs", output_legs, Range{-100.0, 100.0}, kUnitless, Labels{"FR", "FL", "HR", "HL"});
    v("torque_alpha_nm", torque_alpha_nm, Range{0.0, 1e4}, kNewtonMeter);
    v("learn_period_s", learn_period_s, Range{1e-4, 1.0}, Fixed(kSecond, "the paper's 100 Hz"));
    v("deploy_period_s", deploy_period_s, Range{1e-5, 1.0}, Fixed(kSecond, "the paper's 10 kHz, whole physics steps"));
    v("beta", beta, Range{0.0, 100.0}, Fixed(kSecondSquared, "the paper's reward, in deg and deg/s"));
    v("pitch_ref_deg", pitch_ref_deg, Range{-45.0, 45.0}, kDegree);
    v("roll_ref_deg", roll_ref_deg, Range{-45.0, 45.0}, kDegree);
    v("excursion_deg", excursion_deg, Range{0.0, 45.0}, kDegree);
    v("excursion_hold_s", excursion_hold_s, Range{1e-3, 1e3}, kScheduleSecond);
    v("excursion_until_s", excursion_until_s, Range{0.0, 1e6}, kScheduleSecond);
    v("max_force_n", max_force_n, Range{0.0, 1e4}, kNewton);
    v("guard_deg", guard_deg, Range{0.0, 90.0}, kDegree);
    v("guard_hold_s", guard_hold_s, Range{0.0, 1e3}, kSecond);
    v("mirror_symmetric", mirror_symmetric);
    v("enabled", enabled);
    v("toggle_times_s", toggle_times_s, Range{0.0, 1e6}, kScheduleSecond);
    v("load_file", load_file);
    v("save_file", save_file);
    // the map's outputs are forces; its inputs are the paper's (deg, deg/s)
    v.Section("map", map, SectionUnits{Fixed(kUnitless, "the paper's input space, deg and deg/s"), kNewton});
  }
};

// Whether the map acts at time t_s: a mode other than off, `enabled` at 0, flipped at
// every toggle time passed.
bool MotorMapEnabledAt(const AttitudeMotorMapParams& p, double t_s);
// `enabled` at 0, flipped at every toggle time passed (whatever the mode).
bool ToggledOnAt(const AttitudeMotorMapParams& p, double t_s);
// The file of the split structure's roll map beside `file`: "dir/map.bin" -> "dir/map.roll.bin".
std::string RollFile(const std::string& file);

class AttitudeMotorMap final : public control::WithState<AttitudeMotorMap, control::Compensator> {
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
  std::unique_ptr<control::Compensator> Clone() const override {
    return std::make_unique<AttitudeMotorMap>(*this);
  }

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
  // Switched on and not held off by its guard.
  bool acting_at(double t_s) const { return enabled_at(t_s) && !(t_s < held_until_s_); }
  // What the map does at t_s, for displays: "off", "tripped", "deployed" or "learning".
  const char* state_at(double t_s) const {
    return !enabled_at(t_s) ? "off" : !acting_at(t_s) ? "tripped" : deployed() ? "deployed" : "learning";
  }
  // How often the guard tripped, and when first and last (s; NaN before the first).
  int guard_trips() const { return guard_trips_; }
  double first_trip_s() const { return first_trip_s_; }
  double last_trip_s() const { return last_trip_s_; }
  // The reward of the last update, summed over the axes the maps see.
  double last_reward() const { return reward_; }
  // The forces of the last update, as it output them (B, N, the foot on the ground).
  const LegVectors& last_forces() const { return f_B_; }
  // Their reactions' moment about the COM for the feet then in stance (B, N m).
  const Vec3& last_moment_B() const { return moment_B_; }
  // The sum of those the feet then in stance apply, the only ones that act (B, N).
  const Vec3& last_stance_force_B() const { return stance_force_B_; }
  // The forces map k alone applies for its output: its projection, then the clamp
  // (a torque map's: through the feet of the last update).
  LegVectors Applied(const Vector& output, int k = 0) const;
  // A torque map's G of the last update: column 0 takes tau_x, column 1 tau_y to f_z (1/m).
  const Eigen::Matrix<double, kNumLegs, 2>& torque_to_fz() const { return torque_to_fz_; }
  // Lookups and learning iterations so far, while on.
  std::int64_t updates() const { return updates_; }
  // Saves map 0 to `file` and a split roll map to RollFile(file). Throws std::runtime_error.
  void Save(const std::string& file) const;
  // Sets every map's provenance (motormap::MotorMap::provenance), saved with it.
  void set_provenance(const std::string& yaml) {
    for (Slot& m : maps_) m.map.set_provenance(yaml);
  }

  template <class A>
  void State(A& ar) {
    for (Slot& m : maps_) ar(m.map)(m.input)(m.output)(m.filtered)(m.reward);
    ar(reward_)(updates_)(was_enabled_)(override_)(torque_to_fz_)(f_B_)(moment_B_)(stance_force_B_)(filter_started_)
      (held_until_s_)(guard_trips_)(first_trip_s_)(last_trip_s_);
  }

 private:
  // kNone, kSymmetric, kAntisymmetric: 12 forces; the others: torques about B's axes
  enum class Projection { kNone, kSymmetric, kAntisymmetric, kPitchTorque, kRollTorque, kPitchRollTorque };
  struct Slot {
    motormap::MotorMap map;
    Projection projection;
    control::MomentAxes axes;  // the axes its reward sees
    Vector input, output;
    Vector filtered;  // the output's low-pass, with output_filter_cycles
    double reward = 0.0;
    motormap::MotorMap initial;  // as it began the run, for the guard
    std::uint64_t seed;          // its exploration's
  };
  // Whether the guard holds the map off at t_s; trips it if the errors from the
  // references (deg, without excursions) passed it.
  bool Guarded(double t_s, double e_p, double e_r);
  // The projected forces of one map's output, unclamped.
  LegVectors Project(const Vector& output, Projection projection) const;
  // G from the feet in `s`; kept as it was if the feet do not span a plane.
  void UpdateTorqueAllocation(const RobotState& s);

  // Applies output_scale and output_legs, then the clamp.
  void Finish(LegVectors* f_B) const;

  AttitudeMotorMapParams params_;
  bool deploy_ = false;  // params_.mode, decided once
  bool roll_ = false;    // axes roll_pitch
  bool joint_ = false;   // one map over both axes
  bool torque_ = false;  // some map outputs a torque
  // 1 - e^(-dt / tau) for the gait period it was computed for; 1 without a filter
  double filter_step_ = 1.0, filter_period_s_ = 0.0;
  std::vector<Slot> maps_;
  double reward_ = 0.0;
  LegVectors f_B_ = ZeroLegVectors();
  Vec3 moment_B_ = Vec3::Zero();
  Vec3 stance_force_B_ = Vec3::Zero();
  bool filter_started_ = false;
  std::int64_t updates_ = 0;
  bool was_enabled_ = false;
  std::optional<bool> override_;
  double held_until_s_ = -1.0;
  int guard_trips_ = 0;
  double first_trip_s_ = NAN, last_trip_s_ = NAN;
  Eigen::Matrix<double, kNumLegs, 2> torque_to_fz_ = Eigen::Matrix<double, kNumLegs, 2>::Zero();
};

}  // namespace mmc::compensators
