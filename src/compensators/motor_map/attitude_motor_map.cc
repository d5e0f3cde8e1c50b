#include "compensators/motor_map/attitude_motor_map.h"

#include <cmath>
#include <cstdint>
#include <filesystem>

namespace mmc::compensators {
namespace {

// The COM the stance projection turns about: the planner's belief, or the body origin.
Vec3 Com(const CompensatorContext& c) { return c.body ? c.body->com_B : Vec3::Zero(); }

motormap::MotorMap MakeMap(const motormap::MotorMapParams& params, const std::string& file) {
  if (file.empty()) return motormap::MotorMap(params);
  try {
    motormap::MotorMap m(params);
    m.LoadInto(file);
    // the run's seed draws its exploration, not the run that saved the map
    m.Reseed(params.seed);
    return m;
  } catch (const std::runtime_error& e) {
    throw ConfigError(std::string("motor_map.load_file: ") + e.what());
  }
}

// A torque map's parameters: `map`'s with one output explored at torque_alpha_nm.
motormap::MotorMapParams TorqueParams(motormap::MotorMapParams p, double alpha_nm) {
  p.n_out = 1;
  p.alpha = {alpha_nm};
  return p;
}

// One axis's map parameters over both axes: (pitch error, pitch rate, roll error, roll rate),
// with n_out outputs: the 12 forces, or a torque map's (tau_y, tau_x).
motormap::MotorMapParams JointParams(motormap::MotorMapParams p, int n_out) {
  p.n_in = 2 * AttitudeMotorMap::kInputsPerAxis;
  p.n_out = n_out;
  for (std::vector<double>* v : {&p.input_scale, &p.input_init_lo, &p.input_init_hi}) {
    if (v->size() != 1) v->insert(v->end(), v->begin(), v->end());
  }
  return p;
}

motormap::Mode ToMode(MapMode mode) {
  switch (mode) {
    case MapMode::kLearn:
      return motormap::Mode::kLearn;
    case MapMode::kNeverEnding:
      return motormap::Mode::kNeverEnding;
    case MapMode::kOff:
    case MapMode::kDeploy:
      break;
  }
  return motormap::Mode::kDeploy;
}

void Check(const AttitudeMotorMapParams& p) {
  CheckParams(p, "motor_map");
  if (p.map.n_in != AttitudeMotorMap::kInputsPerAxis || p.map.n_out != AttitudeMotorMap::kNumOutputs) {
    throw ConfigError("motor_map.map: the attitude controller needs n_in " +
                      std::to_string(AttitudeMotorMap::kInputsPerAxis) + " (one axis's error and rate) and n_out " +
                      std::to_string(AttitudeMotorMap::kNumOutputs) + " (a force per leg; a torque map takes one)");
  }
  if (p.output == MapOutput::kRollTorque &&
      !(p.axes == MapAxes::kRollPitch && p.structure == MapStructure::kSplit)) {
    throw ConfigError("motor_map: field 'output' is 'roll_torque', which needs axes: roll_pitch and structure: split");
  }
  if (p.axes == MapAxes::kPitch && p.structure == MapStructure::kJoint) {
    throw ConfigError("motor_map: field 'structure' is 'joint', which needs axes: roll_pitch");
  }
  if (p.axes == MapAxes::kRollPitch && p.structure == MapStructure::kJoint && p.mirror_symmetric) {
    throw ConfigError("motor_map: field 'mirror_symmetric' must be false with structure: joint "
                      "(one map over both axes needs all 12 outputs)");
  }
  for (std::size_t i = 1; i < p.toggle_times_s.size(); ++i) {
    if (p.toggle_times_s[i] <= p.toggle_times_s[i - 1]) {
      throw ConfigError("motor_map: field 'toggle_times_s' must be increasing");
    }
  }
}

// The excursion of reference `axis` (0 pitch, 1 roll) at t_s, deg: uniform in
// [-excursion_deg, excursion_deg], a hash (SplitMix64's finaliser) of the seed, the hold's
// index and the axis, so that a checkpoint needs nothing of it and nothing is allocated.
double Excursion(const AttitudeMotorMapParams& p, int axis, double t_s) {
  if (p.excursion_deg <= 0.0 || t_s >= p.excursion_until_s) return 0.0;
  const auto hold = static_cast<std::uint64_t>(std::floor(t_s / p.excursion_hold_s));
  std::uint64_t z = p.map.seed * 0x9E3779B97F4A7C15ull + (2 * hold + static_cast<std::uint64_t>(axis) + 1) *
                                                              0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const double u = static_cast<double>(z >> 11) * 0x1.0p-53;  // [0, 1)
  return p.excursion_deg * (2.0 * u - 1.0);
}

}  // namespace

std::string RollFile(const std::string& file) {
  std::filesystem::path p(file);
  return (p.parent_path() / (p.stem().string() + ".roll" + p.extension().string())).string();
}

AttitudeMotorMap::AttitudeMotorMap(const AttitudeMotorMapParams& params)
    : params_(params), deploy_(params.mode == MapMode::kDeploy) {
  Check(params_);
  roll_ = params_.axes == MapAxes::kRollPitch;
  joint_ = roll_ && params_.structure == MapStructure::kJoint;
  torque_ = params_.output != MapOutput::kLegForces;
  const bool pitch_torque = params_.output == MapOutput::kBodyTorque;

  const motormap::MotorMapParams torque_map = TorqueParams(params_.map, params_.torque_alpha_nm);
  using control::MomentAxes;
  auto add = [this](const motormap::MotorMapParams& p, const std::string& file, Projection projection,
                    MomentAxes axes) {
    motormap::MotorMap map = MakeMap(p, file);
    map.set_mode(ToMode(params_.mode));
    maps_.push_back(Slot{map, projection, axes, Vector::Zero(p.n_in), Vector::Zero(p.n_out), Vector::Zero(p.n_out),
                         0.0, map, p.seed});
  };
  const bool mirror = params_.mirror_symmetric;
  if (joint_) {
    add(pitch_torque ? JointParams(torque_map, 2) : JointParams(params_.map, kNumOutputs), params_.load_file,
        pitch_torque ? Projection::kPitchRollTorque : Projection::kNone, MomentAxes::kRollPitch);
    return;
  }
  if (pitch_torque) {
    add(torque_map, params_.load_file, Projection::kPitchTorque, MomentAxes::kPitch);
  } else {
    add(params_.map, params_.load_file, mirror ? Projection::kSymmetric : Projection::kNone, MomentAxes::kPitch);
  }
  if (roll_) {
    motormap::MotorMapParams roll = torque_ ? torque_map : params_.map;
    ++roll.seed;
    // a split map is two files; the user named the first
    const std::string roll_file = params_.load_file.empty() ? "" : RollFile(params_.load_file);
    if (!roll_file.empty() && !std::filesystem::exists(roll_file)) {
      throw ConfigError("motor_map.load_file: " + params_.load_file + " has no roll map beside it (" + roll_file +
                        "), which axes roll_pitch with structure split needs; was it learned with axes pitch?");
    }
    add(roll, roll_file,
        torque_ ? Projection::kRollTorque : mirror ? Projection::kAntisymmetric : Projection::kNone,
        MomentAxes::kRoll);
  }
}

void AttitudeMotorMap::Reset(const RobotState&) {
  for (Slot& m : maps_) m.map.ClearPending();
  filter_started_ = false;
}

double AttitudeMotorMap::period_s() const {
  return deploy_ ? params_.deploy_period_s : params_.learn_period_s;
}

bool MotorMapEnabledAt(const AttitudeMotorMapParams& p, double t_s) {
  return p.mode != MapMode::kOff && ToggledOnAt(p, t_s);
}

bool ToggledOnAt(const AttitudeMotorMapParams& p, double t_s) {
  bool on = p.enabled;
  for (double t : p.toggle_times_s) {
    if (t_s >= t) on = !on;
  }
  return on;
}

void AttitudeMotorMap::Update(const RobotState& s, const CompensatorContext& context,
                              CompensatorOutput* out) {
  // the errors from the references, then from the references moved by their excursions
  const double ref_e_p = s.rpy.y() * kDegPerRad - params_.pitch_ref_deg;
  const double ref_e_r = s.rpy.x() * kDegPerRad - params_.roll_ref_deg;
  const double e_p = ref_e_p - (deploy_ ? 0.0 : Excursion(params_, 0, s.time_s)), edot_p = s.w_B.y() * kDegPerRad;
  const double e_r = ref_e_r - (deploy_ ? 0.0 : Excursion(params_, 1, s.time_s)), edot_r = s.w_B.x() * kDegPerRad;
  const double r_p = motormap::PaperReward(e_p, edot_p, params_.beta);
  const double r_r = motormap::PaperReward(e_r, edot_r, params_.beta);
  Slot& first = maps_[0];
  if (joint_) {
    first.input << e_p, edot_p, e_r, edot_r;
    first.reward = r_p + r_r;
  } else {
    first.input << e_p, edot_p;
    first.reward = r_p;
    if (maps_.size() > 1) {
      maps_[1].input << e_r, edot_r;
      maps_[1].reward = r_r;
    }
  }
  reward_ = roll_ ? r_p + r_r : r_p;

  LegVectors& f_B = out->f_B;
  const bool on = enabled_at(s.time_s) && !Guarded(s.time_s, ref_e_p, ref_e_r);
  for (auto& f : f_B) f.setZero();
  if (!on) {
    // a pause breaks the reward chain: the next action is not credited with it
    if (was_enabled_) Reset(s);
    was_enabled_ = false;
    f_B_ = f_B;
    moment_B_.setZero();
    stance_force_B_.setZero();
    return;
  }
  was_enabled_ = true;
  if (torque_) UpdateTorqueAllocation(s);
  const bool filtered = deploy_ && params_.output_filter_cycles > 0.0 && context.gait_period_s > 0.0;
  if (filtered && context.gait_period_s != filter_period_s_) {
    filter_period_s_ = context.gait_period_s;
    filter_step_ = 1.0 - std::exp(-params_.deploy_period_s / (params_.output_filter_cycles * filter_period_s_));
  }
  const bool lateral = params_.stance_projection != StanceProjection::kOwnAxisSagittal;
  for (Slot& m : maps_) {
    if (deploy_) {
      m.map.Lookup(m.input, m.output);
    } else {
      m.map.Learn(m.input, m.reward, m.output, context.cycle_phase);
    }
    // the deployed output's low-pass starts from the first lookup after a pause
    if (filter_started_) {
      m.filtered += filter_step_ * (m.output - m.filtered);
    } else {
      m.filtered = m.output;
    }
    LegVectors f = Project(filtered ? m.filtered : m.output, m.projection);
    if (params_.stance_projection != StanceProjection::kNone) {
      control::ProjectStanceMoment(s, Com(context), context.stance, m.axes, &f, lateral);
    }
    if (params_.stance_net_force == StanceNetForce::kLeast) {
      control::LeastNetForce(s, Com(context), context.stance, &f, lateral);
    }
    for (int leg = 0; leg < kNumLegs; ++leg) f_B[leg] += f[leg];
  }
  filter_started_ = true;
  ++updates_;
  Finish(&f_B);
  f_B_ = f_B;
  moment_B_ = control::StanceMoment(s, Com(context), context.stance, f_B);
  stance_force_B_ = control::StanceForce(context.stance, f_B);
}

bool AttitudeMotorMap::Guarded(double t_s, double e_p, double e_r) {
  if (params_.guard_deg <= 0.0) return false;
  if (t_s < held_until_s_) return true;
  if (std::abs(e_p) <= params_.guard_deg && std::abs(e_r) <= params_.guard_deg) return false;
  ++guard_trips_;
  if (guard_trips_ == 1) first_trip_s_ = t_s;
  last_trip_s_ = t_s;
  held_until_s_ = t_s + params_.guard_hold_s;
  if (!deploy_) {
    for (Slot& m : maps_) {
      m.map = m.initial;
      // each trip draws new exploration; the split maps' seeds differ by one
      m.map.Reseed(m.seed + 2 * static_cast<std::uint64_t>(guard_trips_));
    }
  }
  return true;
}

void AttitudeMotorMap::Finish(LegVectors* f_B) const {
  const Vec3 scale(params_.output_scale[0], params_.output_scale[1], params_.output_scale[2]);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3& f = (*f_B)[leg];
    f = (params_.output_legs[leg] * f.cwiseProduct(scale)).cwiseMax(-params_.max_force_n).cwiseMin(params_.max_force_n);
  }
}

void AttitudeMotorMap::UpdateTorqueAllocation(const RobotState& s) {
  Eigen::Matrix<double, 3, kNumLegs> a;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 p_BF = s.R_WB.transpose() * (s.p_WF[leg] - s.p_WB);
    a.col(leg) << -p_BF.y(), p_BF.x(), 1.0;
  }
  const Mat3 aat = a * a.transpose();
  // feet on a line (or not yet known) cannot hold both torques: keep the last allocation
  if (!(std::abs(aat.determinant()) > 1e-9)) return;
  torque_to_fz_ = (a.transpose() * aat.inverse()).leftCols<2>();
}

LegVectors AttitudeMotorMap::Project(const Vector& output, Projection projection) const {
  LegVectors f_B;
  if (projection == Projection::kPitchTorque || projection == Projection::kRollTorque ||
      projection == Projection::kPitchRollTorque) {
    Eigen::Vector2d tau_B = Eigen::Vector2d::Zero();  // (tau_x, tau_y)
    if (projection == Projection::kRollTorque) tau_B.x() = output[0];
    if (projection != Projection::kRollTorque) tau_B.y() = output[0];
    if (projection == Projection::kPitchRollTorque) tau_B.x() = output[1];
    const Eigen::Matrix<double, kNumLegs, 1> f_z = torque_to_fz_ * tau_B;
    for (int leg = 0; leg < kNumLegs; ++leg) f_B[leg] = Vec3(0.0, 0.0, f_z[leg]);
    return f_B;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) f_B[leg] = output.segment<3>(3 * leg);
  if (projection == Projection::kNone) return f_B;
  const Vec3 mirror(1.0, -1.0, 1.0);
  const double sign = projection == Projection::kSymmetric ? 1.0 : -1.0;
  for (const auto& [right, left] : {std::pair{kFR, kFL}, std::pair{kHR, kHL}}) {
    Vec3 half = 0.5 * (f_B[left] + sign * f_B[right].cwiseProduct(mirror));
    // opposite fore-aft forces only yaw the robot, which the roll map is not rewarded on
    if (projection == Projection::kAntisymmetric) half.x() = 0.0;
    f_B[left] = half;
    f_B[right] = sign * half.cwiseProduct(mirror);
  }
  return f_B;
}

LegVectors AttitudeMotorMap::Applied(const Vector& output, int k) const {
  LegVectors f_B = Project(output, maps_[k].projection);
  Finish(&f_B);
  return f_B;
}

void AttitudeMotorMap::Save(const std::string& file) const {
  maps_[0].map.Save(file);
  if (maps_.size() > 1) maps_[1].map.Save(RollFile(file));
}

}  // namespace mmc::compensators
