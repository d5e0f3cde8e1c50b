// RobotDescription::Build: the description of a robot from its compiled nominal model.
#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/mujoco_ptr.h"
#include "model/robot_description.h"

namespace mmc::model {
namespace {

// Joint angles within [lo, hi] that put the foot at p_target (in B), by damped least
// squares from several starts; of the solutions, the one with the smallest first joint
// angle, then with the knee behind the hip. False if none reaches it.
bool SolveFoot(const LegChain& c, const Vec3& p_target, const Vec3& lo, const Vec3& hi, Vec3* q_out) {
  bool found = false;
  double best = 0.0;
  for (double hip : {-1.5, -0.75, 0.0, 0.75, 1.5}) {
    for (double knee : {-2.0, -1.0, 1.0, 2.0}) {
      Vec3 q = Vec3(0.0, hip, knee).cwiseMax(lo).cwiseMin(hi);
      Vec3 p;
      Mat3 J;
      for (int it = 0; it < 200; ++it) {
        c.FootPositionAndJacobian(q, &p, &J);
        const Vec3 e = p_target - p;
        if (e.norm() < 1e-9) break;
        const Mat3 A = J * J.transpose() + 1e-4 * Mat3::Identity();
        q = (q + J.transpose() * A.ldlt().solve(e)).cwiseMax(lo).cwiseMin(hi);
      }
      c.FootPositionAndJacobian(q, &p, nullptr);
      if ((p_target - p).norm() > 1e-6) continue;
      std::array<Vec3, 3> anchor, axis;
      c.Joints(q, &anchor, &axis);
      // smaller is better: the first joint's angle, then a knee in front of the hip
      const double score = std::abs(q[0]) + (anchor[2].x() > anchor[1].x() ? 1.0 : 0.0);
      if (!found || score < best - 1e-9) {
        found = true;
        best = score;
        *q_out = q;
      }
    }
  }
  return found;
}

// Distance of b from a, across `axis` (the part of b - a normal to it).
double Across(const Vec3& a, const Vec3& b, const Vec3& axis) {
  const Vec3 d = b - a;
  return (d - d.dot(axis) * axis).norm();
}

// The legs' chains, in the controller's order by their hips (FR, FL, HR, HL), with their
// sides; false with a problem if a chain is broken or two hips share a side and an end.
bool OrderLegs(const mjModel* m, const RobotParams& params, const RobotIndex& yaml_index, const std::string& source,
               Problems* problems, RobotDescription* out) {
  RobotDescription& r = *out;
  // the chains in the YAML's leg order, then the controller's order from the hips
  std::array<LegChain, kNumLegs> chains;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    std::array<int, 3> joints;
    for (int j = 0; j < kJointsPerLeg; ++j) joints[j] = yaml_index.joint_id[kJointsPerLeg * leg + j];
    try {
      chains[leg] = LegChain(m, yaml_index.body_id, yaml_index.foot_site[leg], joints);
    } catch (const std::runtime_error& e) {
      problems->Add(source + " (" + params.mjcf + "): leg '" + params.leg_names[leg] + "': " + e.what());
    }
  }
  if (!problems->empty()) return false;
  std::array<int, kNumLegs> order;
  order.fill(-1);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& h = chains[leg].root_B();
    const int at = (h.x() >= 0.0 ? 0 : 2) + (h.y() >= 0.0 ? 1 : 0);  // FR, FL, HR, HL
    if (order[at] >= 0) {
      problems->Add(source + ": field 'leg_names': legs '" + params.leg_names[order[at]] + "' and '" +
                    params.leg_names[leg] + "' have their hips on the same side and end of the torso");
      return false;
    }
    order[at] = leg;
  }
  r.index = yaml_index.Reordered(order);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    r.legs[leg] = chains[order[leg]];
    r.params.leg_names[leg] = params.leg_names[order[leg]];
    const Vec3& h = r.legs[leg].root_B();
    r.side[leg] = h.y() >= 0.0 ? 1.0 : -1.0;
    r.front[leg] = h.x() >= 0.0 ? 1.0 : -1.0;
  }
  return true;
}

// The joints' ranges and the actuators' torque limits, and the feet's radius.
void ReadLimits(const mjModel* m, RobotDescription* out) {
  RobotDescription& r = *out;
  r.foot_radius_m = r.index.foot_radius[0];
  for (int k = 0; k < kNumJoints; ++k) {
    const int j = r.index.joint_id[k], a = r.index.actuator_id[k];
    const bool limited = m->jnt_limited[j];
    r.q_min[k] = limited ? m->jnt_range[2 * j] : -std::numeric_limits<double>::infinity();
    r.q_max[k] = limited ? m->jnt_range[2 * j + 1] : std::numeric_limits<double>::infinity();
    r.torque_limit_nm[k] = ActuatorTorqueLimit(m, a);
    r.torque_per_control[k] = ActuatorTorquePerControl(m, a);
  }
}

// The legs' reach, the stand pose (given, the keyframe's, or solved for the feet under the
// hips at the trotting height), the folded posture and the joints' axes at the stand pose.
void SolveStandPose(const mjModel* m, const RobotParams& params, const std::string& source, Problems* problems,
                    RobotDescription* out) {
  RobotDescription& r = *out;
  // the legs' reach: hip pitch axis to knee, knee to foot, across the joint axes
  for (int leg = 0; leg < kNumLegs; ++leg) {
    std::array<Vec3, 3> anchor, axis;
    r.legs[leg].Joints(Vec3::Zero(), &anchor, &axis);
    const Vec3 foot = r.legs[leg].FootPosition(Vec3::Zero());
    r.leg_reach_m += (Across(anchor[1], anchor[2], axis[1]) + Across(anchor[2], foot, axis[2])) / kNumLegs;
  }
  // the stand pose: given, the keyframe's, or the feet under the hips at the trotting height
  const std::vector<double>& given = params.stand_q_rad;
  for (int k = 0; k < kNumJoints && !given.empty(); ++k) {
    r.stand_q[k] = given.size() == kNumJoints ? given[k] : given[k % kJointsPerLeg];
  }
  const int key = given.empty() && params.body_height_m == 0.0 && !params.stand_keyframe.empty()
                      ? mj_name2id(m, mjOBJ_KEY, params.stand_keyframe.c_str())
                      : -1;
  for (int k = 0; k < kNumJoints && key >= 0; ++k) r.stand_q[k] = m->key_qpos[m->nq * key + r.index.qpos_adr[k]];
  const bool posed = !given.empty() || key >= 0;
  r.has_folded = !params.folded_q_rad.empty();
  for (int k = 0; k < kNumJoints && r.has_folded; ++k) {
    const std::vector<double>& f = params.folded_q_rad;
    r.folded_q[k] = f.size() == kNumJoints ? f[k] : f[k % kJointsPerLeg];
  }
  r.folded_height_m = params.folded_height_m;
  double hip_z = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) hip_z += r.legs[leg].root_B().z() / kNumLegs;
  if (params.body_height_m > 0.0) {
    r.body_height_m = params.body_height_m;
  } else if (posed) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 q = r.stand_q.segment<3>(kJointsPerLeg * leg);
      r.body_height_m += (r.foot_radius_m - r.legs[leg].FootPosition(q).z()) / kNumLegs;
    }
  } else {
    r.body_height_m = params.stand_leg_extension * r.leg_reach_m - hip_z + r.foot_radius_m;
  }
  if (!posed) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const LegChain& c = r.legs[leg];
      const Vec3 target(c.root_B().x(), c.FootPosition(Vec3::Zero()).y(), r.foot_radius_m - r.body_height_m);
      const int k = kJointsPerLeg * leg;
      Vec3 q = Vec3::Zero();
      if (!SolveFoot(c, target, r.q_min.segment<3>(k), r.q_max.segment<3>(k), &q)) {
        problems->Add(source + ": leg '" + r.params.leg_names[leg] + "' cannot put its foot under its hip " +
                      FormatNumber(r.body_height_m) + " m below the torso within its joint limits; give "
                      "stand_q_rad, or a body_height_m or stand_leg_extension it can reach");
        continue;
      }
      // an unlimited joint's angle is reported within one turn of zero
      for (int j = 0; j < kJointsPerLeg; ++j) {
        if (!std::isfinite(r.q_min[k + j]) && !std::isfinite(r.q_max[k + j])) q[j] = std::remainder(q[j], 2.0 * M_PI);
      }
      r.stand_q.segment<3>(k) = q;
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    std::array<Vec3, 3> anchor;
    r.legs[leg].Joints(r.stand_q.segment<3>(kJointsPerLeg * leg), &anchor, &r.joint_axis_B[leg]);
  }
}

// The whole robot's mass, COM and inertia at the stand pose, each joint's inertia there,
// and what the MPC and the compensators' safety stage take from them.
void MassProperties(const mjModel* m, const RobotParams& params, RobotDescription* out) {
  RobotDescription& r = *out;
  for (int b = 0; b < m->nbody; ++b) r.mass_kg += m->body_mass[b];
  WholeBodyInertia(m, r.index, r.StandPose(), &r.com_stand_B, &r.inertia_stand_B);
  {
    DataPtr d = MakeData(m);
    for (int k = 0; k < kNumJoints; ++k) d->qpos[r.index.qpos_adr[k]] = r.stand_q[k];
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    mj_crb(m, d.get());
    for (int k = 0; k < kNumJoints; ++k) {
      const int dof = r.index.dof_adr[k];
      r.joint_inertia_stand[k % kJointsPerLeg] += d->qM[m->dof_Madr[dof]] / kNumLegs;
    }
  }
  r.mpc_mass_kg = params.mpc_mass_kg > 0.0 ? params.mpc_mass_kg : r.mass_kg;
  const Vec3 given_inertia(params.mpc_inertia_kg_m2[0], params.mpc_inertia_kg_m2[1], params.mpc_inertia_kg_m2[2]);
  r.mpc_inertia_B = given_inertia.minCoeff() > 0.0 ? given_inertia : Vec3(r.inertia_stand_B.diagonal());
  const double weight_n = r.mass_kg * kGravity;
  r.compensation_max_force_n = params.compensation_max_force_n > 0.0 ? params.compensation_max_force_n : weight_n;
  r.compensation_max_force_rate_n_per_s = params.compensation_max_force_rate_n_per_s > 0.0
                                              ? params.compensation_max_force_rate_n_per_s
                                              : weight_n / 0.001;
}

}  // namespace

RobotDescription RobotDescription::Build(const mjModel* m, const RobotParams& params, const RobotIndex& yaml_index,
                                         const std::string& source, Problems* problems) {
  RobotDescription r;
  r.params = params;
  if (!OrderLegs(m, params, yaml_index, source, problems, &r)) return r;
  ReadLimits(m, &r);
  SolveStandPose(m, params, source, problems, &r);
  MassProperties(m, params, &r);
  return r;
}

}  // namespace mmc::model
