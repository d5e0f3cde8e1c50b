// A scenario tuned on one robot, run on another: every number that carries a unit of
// mass, length or time is scaled by dynamic similarity (equal Froude number v^2 / (g l)):
//   mass    s_m = m / m_ref                (whole robot)
//   length  s_l = l / l_ref                (leg reach: hip pitch axis to foot, knee straight)
//   time    s_t = sqrt(s_l)
//   joint inertia s_I,j = H_jj / H_jj,ref  (the joint-space inertia's diagonal at the stand pose)
// so a number whose unit (declared beside it in its struct's Visit, common/units.h) is
// [M^a L^b T^c I^d] is multiplied by s_m^a s_l^b s_t^c s_I,j^d: a gait period by s_t, a swing
// height by s_l, a force by s_m, a Cartesian stiffness by s_m / s_t^2, a joint stiffness by
// s_I,j / s_t^2 and a cost weight by the inverse square of its error's scale. A Fixed unit
// keeps its number, for the reason it gives: the commands, the loads, the world and the
// run's clock are the user's; a sensor's specification and the implementation's rates are
// not the robot's size.
#pragma once

#include "common/types.h"
#include "common/units.h"
#include "model/robot_description.h"

namespace mmc::experiment {

struct Scenario;

struct Similarity {
  double mass = 1.0;
  double length = 1.0;
  double time = 1.0;
  Vec3 joint_inertia = Vec3::Ones();  // per joint of a leg, torso outwards
};

// The scales that take `reference` (the robot the numbers were tuned on) to `robot`.
Similarity SimilarityBetween(const model::RobotDescription& reference, const model::RobotDescription& robot);

// Scales every number of the scenario by its unit's factor under `k`; the MPC's period
// then stays a whole number of control periods (locomotion.wbic.period_s).
void ScaleScenario(const Similarity& k, Scenario* s);

// The factor by which a number of unit `u` scales under `k`; `joint` (0..2, torso
// outwards) for a unit with a joint's inertia. 1 for a Fixed unit.
double UnitFactor(const Similarity& k, const Unit& u, int joint = 0);

}  // namespace mmc::experiment
