#include "compensators/constant_force/constant_force.h"

namespace mmc::compensators {
namespace {

control::MomentAxes Kept(KeepAxes keep) {
  switch (keep) {
    case KeepAxes::kRoll:
      return control::MomentAxes::kRoll;
    case KeepAxes::kPitch:
      return control::MomentAxes::kPitch;
    case KeepAxes::kNone:
    case KeepAxes::kRollPitch:
      break;
  }
  return control::MomentAxes::kRollPitch;
}

}  // namespace

ConstantForce::ConstantForce(const ConstantForceParams& params) : params_(params) {
  CheckParams(params_, "constant_force");
  for (int leg = 0; leg < kNumLegs; ++leg) {
    f_B_[leg] = Vec3(params_.f_B_n[3 * leg], params_.f_B_n[3 * leg + 1], params_.f_B_n[3 * leg + 2]);
  }
}

void ConstantForce::Update(const RobotState& s, const control::CompensatorContext& context,
                           control::CompensatorOutput* out) {
  out->SetZero();
  out->f_B = f_B_;
  const Vec3 com_B = context.body ? context.body->com_B : Vec3::Zero();
  if (params_.keep != KeepAxes::kNone) {
    control::ProjectStanceMoment(s, com_B, context.stance, Kept(params_.keep), &out->f_B);
  }
  moment_B_ = control::StanceMoment(s, com_B, context.stance, out->f_B);
}

}  // namespace mmc::compensators
