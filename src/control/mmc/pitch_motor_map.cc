#include "control/mmc/pitch_motor_map.h"

namespace mmc::control {
namespace {

motormap::MotorMap MakeMap(const PitchMotorMapParams& p) {
  if (p.map.n_in != PitchMotorMap::kNumInputs || p.map.n_out != PitchMotorMap::kNumOutputs) {
    throw ConfigError("motor_map.map: the pitch controller needs n_in " +
                      std::to_string(PitchMotorMap::kNumInputs) + " and n_out " +
                      std::to_string(PitchMotorMap::kNumOutputs));
  }
  if (p.load_file.empty()) return motormap::MotorMap(p.map);
  try {
    motormap::MotorMap m(p.map);
    m.LoadInto(p.load_file);
    return m;
  } catch (const std::runtime_error& e) {
    throw ConfigError(std::string("motor_map.load_file: ") + e.what());
  }
}

motormap::Mode ToMode(const std::string& mode) {
  if (mode == "learn") return motormap::Mode::kLearn;
  if (mode == "never_ending") return motormap::Mode::kNeverEnding;
  return motormap::Mode::kDeploy;
}

}  // namespace

PitchMotorMap::PitchMotorMap(const PitchMotorMapParams& params)
    : params_(params),
      deploy_(params.mode == "deploy"),
      map_(MakeMap(params)),
      input_(kNumInputs),
      output_(kNumOutputs) {
  CheckParams(params_, "motor_map");
  for (std::size_t i = 1; i < params_.toggle_times_s.size(); ++i) {
    if (params_.toggle_times_s[i] <= params_.toggle_times_s[i - 1]) {
      throw ConfigError("motor_map: field 'toggle_times_s' must be increasing");
    }
  }
  map_.set_mode(ToMode(params_.mode));
  input_.setZero();
  output_.setZero();
}

double PitchMotorMap::period_s() const {
  return deploy_ ? params_.deploy_period_s : params_.learn_period_s;
}

bool MotorMapEnabledAt(const PitchMotorMapParams& p, double t_s) {
  return p.mode != "off" && ToggledOnAt(p, t_s);
}

bool ToggledOnAt(const PitchMotorMapParams& p, double t_s) {
  bool on = p.enabled;
  for (double t : p.toggle_times_s) {
    if (t_s >= t) on = !on;
  }
  return on;
}

void PitchMotorMap::Update(const RobotState& s, const CompensatorContext&, CompensatorOutput* out) {
  LegVectors* f_B = &out->f_B;
  input_ << s.rpy.y() * kDegPerRad - params_.pitch_ref_deg, s.w_B.y() * kDegPerRad;
  reward_ = motormap::PaperReward(input_[0], input_[1], params_.beta);
  const bool on = enabled_at(s.time_s);
  if (!on) {
    // a pause breaks the reward chain: the next action is not credited with it
    if (was_enabled_) map_.ClearPending();
    was_enabled_ = false;
    for (auto& f : *f_B) f.setZero();
    return;
  }
  was_enabled_ = true;
  if (deploy_) {
    map_.Lookup(input_, output_);
  } else {
    map_.Learn(input_, reward_, output_);
  }
  ++updates_;
  *f_B = Applied(output_);
}

LegVectors PitchMotorMap::Applied(const motormap::MotorMap::Vector& output) const {
  LegVectors f_B;
  for (int leg = 0; leg < kNumLegs; ++leg) f_B[leg] = output.segment<3>(3 * leg);
  if (params_.mirror_symmetric) {
    for (const auto& [right, left] : {std::pair{kFR, kFL}, std::pair{kHR, kHL}}) {
      Vec3& r = f_B[right];
      Vec3& l = f_B[left];
      const Vec3 a(0.5 * (r.x() + l.x()), 0.5 * (l.y() - r.y()), 0.5 * (r.z() + l.z()));
      l = a;
      r = Vec3(a.x(), -a.y(), a.z());
    }
  }
  // the clamp limits what is applied, after the projection
  for (Vec3& f : f_B) f = f.cwiseMax(-params_.max_force_n).cwiseMin(params_.max_force_n);
  return f_B;
}

}  // namespace mmc::control
