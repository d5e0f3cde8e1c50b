#include "model/robot_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "model/robot_index_parts.h"

namespace mmc::model {

int Id(const mjModel* m, mjtObj type, const std::string& name, const std::string& field,
       const std::string& source, Problems* problems) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    problems->Add(source + ": field '" + field + "': the model has no " + mju_type2Str(type) + " '" +
                  name + "'");
  }
  return id;
}

std::vector<std::string> ExpandNames(const std::vector<std::string>& names, const RobotParams& p, bool per_leg,
                                     const std::string& field, const std::string& source, Problems* problems) {
  const std::size_t want = per_leg ? p.leg_names.size() : p.leg_names.size() * p.joint_names.size();
  if (names.size() == want) return names;
  if (names.size() != 1 || names[0].find("{leg}") == std::string::npos) {
    problems->Add(source + ": field '" + field + "' must be one pattern with {leg}" +
                  (per_leg ? "" : " (and {joint})") + ", or a list of " + std::to_string(want) + " names");
    return {};
  }
  auto replace = [](std::string s, const std::string& key, const std::string& value) {
    for (std::size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
    return s;
  };
  std::vector<std::string> out;
  for (const std::string& leg : p.leg_names) {
    const std::string with_leg = replace(names[0], "{leg}", leg);
    if (per_leg) {
      out.push_back(with_leg);
      continue;
    }
    for (const std::string& joint : p.joint_names) out.push_back(replace(with_leg, "{joint}", joint));
  }
  return out;
}

RobotIndex RobotIndex::Reordered(const std::array<int, kNumLegs>& order) const {
  RobotIndex r = *this;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int from = order[leg];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const int k = kJointsPerLeg * leg + j, f = kJointsPerLeg * from + j;
      r.joint_id[k] = joint_id[f];
      r.qpos_adr[k] = qpos_adr[f];
      r.dof_adr[k] = dof_adr[f];
      r.actuator_id[k] = actuator_id[f];
    }
    r.link_body[leg] = link_body[from];
    r.foot_site[leg] = foot_site[from];
    r.foot_geom[leg] = foot_geom[from];
    r.touch_adr[leg] = touch_adr[from];
  }
  return r;
}

double ActuatorTorquePerControl(const mjModel* m, int a) {
  return m->actuator_gear[6 * a] * m->actuator_gainprm[mjNGAIN * a];
}

double ActuatorTorqueLimit(const mjModel* m, int a) {
  // force = gain ctrl, clamped to forcerange; joint torque = gear force
  double force = std::numeric_limits<double>::infinity();
  const double gain = std::abs(m->actuator_gainprm[mjNGAIN * a]);
  if (m->actuator_ctrllimited[a]) {
    force = gain * std::min(std::abs(m->actuator_ctrlrange[2 * a]), std::abs(m->actuator_ctrlrange[2 * a + 1]));
  }
  if (m->actuator_forcelimited[a]) {
    force = std::min(force, std::min(std::abs(m->actuator_forcerange[2 * a]),
                                     std::abs(m->actuator_forcerange[2 * a + 1])));
  }
  return std::abs(m->actuator_gear[6 * a]) * force;
}

void RobotIndex::WritePose(const Vec3& p_WB, const Quat& q_WB, const Vec12& q, double* qpos) const {
  double* root = qpos + root_qpos;
  for (int k = 0; k < 3; ++k) root[k] = p_WB[k];
  root[3] = q_WB.w();
  root[4] = q_WB.x();
  root[5] = q_WB.y();
  root[6] = q_WB.z();
  for (int k = 0; k < kNumJoints; ++k) qpos[qpos_adr[k]] = q[k];
}

namespace {

// The free joint and the torso; false if the model has no single free joint.
bool ResolveRoot(const mjModel* m, const RobotParams& p, const MjcfDocument& doc, const std::string& source,
                 Problems* problems, RobotIndex* index) {
  RobotIndex& r = *index;
  // the free joint, by its type
  int root = -1, free_joints = 0;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) root = j, ++free_joints;
  }
  if (free_joints != 1) {
    problems->Add(doc.path() + ": the model has " + std::to_string(free_joints) +
                  " free joints; a robot's torso has exactly one");
    return false;
  }
  if (!p.root_joint.empty()) {
    const int named = Id(m, mjOBJ_JOINT, p.root_joint, "root_joint", source, problems);
    if (named >= 0 && named != root) {
      problems->Add(source + ": field 'root_joint': joint '" + p.root_joint + "' is not the free joint");
    }
  }
  r.root_qpos = m->jnt_qposadr[root];
  r.root_dof = m->jnt_dofadr[root];
  r.body_id = m->jnt_bodyid[root];
  if (!p.torso_body.empty()) {
    const int torso = Id(m, mjOBJ_BODY, p.torso_body, "torso_body", source, problems);
    if (torso >= 0 && torso != r.body_id) {
      problems->Add(source + ": field 'torso_body': body '" + p.torso_body + "' does not hold the free joint");
    }
  }
  if (m->nv != 6 + kNumJoints) {
    problems->Add(doc.path() + ": the model has " + std::to_string(m->nv) + " degrees of freedom; a robot has "
                  "a free torso and " + std::to_string(kNumJoints) + " joints, " + std::to_string(6 + kNumJoints));
  }
  return true;
}

// The leg joints and their actuators; the joints' names.
std::vector<std::string> ResolveJoints(const mjModel* m, const RobotParams& p, const MjcfDocument& doc,
                                       const std::string& source, Problems* problems, RobotIndex* index) {
  RobotIndex& r = *index;
  const std::vector<std::string> joints = ExpandNames(p.joints, p, false, "joints", source, problems);
  const std::vector<std::string> actuators =
      p.actuators.empty() ? std::vector<std::string>{} : ExpandNames(p.actuators, p, false, "actuators", source, problems);
  for (std::size_t k = 0; k < joints.size() && k < kNumJoints; ++k) {
    const int j = Id(m, mjOBJ_JOINT, joints[k], "joints", source, problems);
    r.joint_id[k] = j;
    if (j < 0) continue;
    if (m->jnt_type[j] != mjJNT_HINGE) {
      problems->Add(doc.Where("joint", joints[k]) + ": field 'joints' names it, but a leg joint must be a hinge");
      continue;
    }
    r.qpos_adr[k] = m->jnt_qposadr[j];
    r.dof_adr[k] = m->jnt_dofadr[j];
    r.link_body[k / kJointsPerLeg][k % kJointsPerLeg] = m->jnt_bodyid[j];
    // its actuator: named, or the one whose transmission is this joint
    int a = -1;
    if (!actuators.empty()) {
      a = Id(m, mjOBJ_ACTUATOR, actuators[k], "actuators", source, problems);
    } else {
      int found = 0;
      for (int u = 0; u < m->nu; ++u) {
        if (m->actuator_trntype[u] == mjTRN_JOINT && m->actuator_trnid[2 * u] == j) a = u, ++found;
      }
      if (found != 1) {
        problems->Add(doc.Where("joint", joints[k]) + ": " + std::to_string(found) +
                      " actuators drive this joint; the controller needs exactly one");
        a = -1;
      }
    }
    r.actuator_id[k] = a;
    if (a >= 0 && (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j)) {
      problems->Add(source + ": field 'actuators': actuator '" + actuators[k] + "' does not drive joint '" +
                    joints[k] + "'");
    }
  }
  return joints;
}

}  // namespace

RobotIndex ResolveRobot(const mjModel* m, const RobotParams& p, const MjcfDocument& doc,
                        const std::string& source, Problems* problems, Additions* add) {
  RobotIndex r;
  if (p.leg_names.size() != kNumLegs) {
    problems->Add(source + ": field 'leg_names' must list " + std::to_string(kNumLegs) + " legs");
    return r;
  }
  if (p.joint_names.size() != kJointsPerLeg) {
    problems->Add(source + ": field 'joint_names' must list " + std::to_string(kJointsPerLeg) +
                  " joints per leg");
    return r;
  }
  if (!ResolveRoot(m, p, doc, source, problems, &r)) return r;
  const std::vector<std::string> joints = ResolveJoints(m, p, doc, source, problems, &r);
  if (!ResolveFeet(m, p, doc, joints, source, problems, add, &r)) return r;
  ResolveImu(m, p, doc, source, problems, add, &r);
  return r;
}

void MakeTorqueSources(mjModel* m, const RobotParams& p, const RobotIndex& r, const MjcfDocument& doc,
                       const std::string& source, Problems* problems) {
  const std::vector<double>& given = p.torque_limit_nm;
  if (!given.empty() && given.size() != kJointsPerLeg && given.size() != kNumJoints) {
    problems->Add(source + ": field 'torque_limit_nm' must list 3 torques (every leg), 12 (legs in the order of "
                  "leg_names), or none");
    return;
  }
  for (int k = 0; k < kNumJoints; ++k) {
    const int j = r.joint_id[k], a = r.actuator_id[k];
    if (j < 0 || a < 0) continue;
    const char* joint = mj_id2name(m, mjOBJ_JOINT, j);
    const char* an = mj_id2name(m, mjOBJ_ACTUATOR, a);
    const std::string where = an ? doc.Where("actuator", an) : doc.Where("joint", joint);
    const std::string what = an ? std::string("actuator '") + an + "'" : std::string("the actuator of joint '") + joint + "'";
    mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
    const bool biased = m->actuator_biastype[a] != mjBIAS_NONE && std::any_of(bias, bias + mjNBIAS, [](mjtNum b) { return b != 0; });
    const bool servo = biased && m->actuator_biastype[a] == mjBIAS_AFFINE && m->actuator_gaintype[a] == mjGAIN_FIXED &&
                       m->actuator_dyntype[a] == mjDYN_NONE;
    if (servo && p.position_actuators == PositionActuators::kRefuse) {
      problems->Add(where + ": " + what + " is a servo (a position actuator); the controller commands joint torques: "
                    "declare <motor> actuators, or set position_actuators: as_motors in the robot YAML");
      continue;
    }
    if (!servo && (m->actuator_dyntype[a] != mjDYN_NONE || m->actuator_gaintype[a] != mjGAIN_FIXED || biased)) {
      problems->Add(where + ": " + what + " is not a torque source (it has activation dynamics, a non-constant "
                    "gain or a bias); the controller commands joint torques: use <motor> or a <general> actuator "
                    "with a fixed gain and no bias");
      continue;
    }
    const double gear = std::abs(m->actuator_gear[6 * a]);
    if (servo) {
      // a torque motor: force = ctrl, within the force range alone
      mjtNum* gain = m->actuator_gainprm + mjNGAIN * a;
      std::fill(gain, gain + mjNGAIN, 0.0);
      gain[0] = 1.0;
      std::fill(bias, bias + mjNBIAS, 0.0);
      m->actuator_biastype[a] = mjBIAS_NONE;
      m->actuator_ctrllimited[a] = 0;
      doc.NoteOnce(where, "servos run as torque motors limited by their forcerange (position_actuators: as_motors); "
                          "a servo's ctrlrange is an angle, not a torque limit");
    }
    if (ActuatorTorquePerControl(m, a) == 0.0) {
      problems->Add(where + ": " + what + " has gear x gain 0: it cannot move its joint");
      continue;
    }
    // the smallest limit that applies, written as the actuator's force range where it is not its own
    double limit = ActuatorTorqueLimit(m, a);
    const auto joint_range = doc.joint_force_ranges().find(joint ? joint : "");
    if (joint_range != doc.joint_force_ranges().end()) {
      limit = std::min(limit, std::min(-joint_range->second[0], joint_range->second[1]));
    }
    if (!given.empty()) limit = std::min(limit, given[given.size() == kNumJoints ? k : k % kJointsPerLeg]);
    if (!std::isfinite(limit) || limit <= 0.0) {
      problems->Add(where + ": " + what + " has no torque limit (no ctrlrange of a motor, forcerange, or joint "
                    "actuatorfrcrange): give torque_limit_nm in the robot YAML, allowed range [0.001, 1e5] N m "
                    "at the joint, 3 values or 12");
      continue;
    }
    if (limit < ActuatorTorqueLimit(m, a)) {
      m->actuator_forcelimited[a] = 1;
      m->actuator_forcerange[2 * a] = -limit / gear;
      m->actuator_forcerange[2 * a + 1] = limit / gear;
    }
  }
}

}  // namespace mmc::model
