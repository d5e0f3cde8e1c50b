// Per-leg forces that turn the body about chosen axes only.
//
// A stance foot i that applies f_i to the ground (B, N) gets the reaction -f_i, whose
// moment about the body's centre of mass is
//   M = sum_i r_i x (-f_i),   r_i = p_BF,i - c_B,   p_BF,i = R_WB^T (p_WF,i - p_WB)   (m, B)
// so M = C f for the stacked stance forces f. For the rows C_d of the axes d to remove,
//   f <- f - C_d^T (C_d C_d^T)^+ C_d f
// is the nearest set of forces (least squares) whose moment has no component about those
// axes; the moment about the kept axes is what that leaves. On a trot's diagonal stance
// pair a fore-aft difference of vertical force is a pitch and a roll moment at once; its
// projection for `kPitch` cancels the roll with lateral forces. With `lateral` false the
// projection is onto the forces that also have no lateral component on any stance foot
// (C_d's lateral columns zeroed and f_y set to 0 first: the nearest such forces), so that
// the roll is cancelled with vertical and fore-aft forces alone. Swing feet are untouched.
//
// The stance forces' net force is F = S f (S sums the feet). Of the forces with the same
// moment, LeastNetForce keeps the nearest of those with the least |F|:
//   f <- f - P S^T (S P S^T)^+ S f,   P = I - C^T (C C^T)^+ C
// (C the full 3-row moment map, P the projector onto the patterns with no moment; the same
// restriction to sagittal forces with `lateral` false). On a trot's diagonal pair with no
// lateral force, the forces that keep a pitch moment and cancel its roll and yaw still hold
// an equal vertical force on both feet, which turns the body hardly at all and pushes it up
// or down: this removes it, leaving the fore-aft forces that make the pitch.
#pragma once

#include <array>

#include "common/robot_state.h"
#include "common/types.h"

namespace mmc::control {

// The body axes a force pattern is allowed to turn the robot about.
enum class MomentAxes { kRoll, kPitch, kRollPitch };

// Projects the stance feet's forces in f_B (see above). `com_B`: c_B, m.
void ProjectStanceMoment(const RobotState& s, const Vec3& com_B, const std::array<bool, kNumLegs>& stance,
                         MomentAxes keep, LegVectors* f_B, bool lateral = true);

// Keeps the moment of the stance feet's forces in f_B and makes their net force the least
// it can be (see above).
void LeastNetForce(const RobotState& s, const Vec3& com_B, const std::array<bool, kNumLegs>& stance,
                   LegVectors* f_B, bool lateral = true);

// The moment about the COM, in B (N m), of the reactions to the stance feet's forces.
Vec3 StanceMoment(const RobotState& s, const Vec3& com_B, const std::array<bool, kNumLegs>& stance,
                  const LegVectors& f_B);

// The net force of the stance feet's forces, F = S f, in B (N).
Vec3 StanceForce(const std::array<bool, kNumLegs>& stance, const LegVectors& f_B);

}  // namespace mmc::control
