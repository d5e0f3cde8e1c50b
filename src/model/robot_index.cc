#include "model/robot_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mmc::model {
namespace {

// The id of the object `name` of `type`, or -1 with a problem.
int Id(const mjModel* m, mjtObj type, const std::string& name, const std::string& field,
       const std::string& source, Problems* problems) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    problems->Add(source + ": field '" + field + "': the model has no " + mju_type2Str(type) + " '" +
                  name + "'");
  }
  return id;
}

// The sensor of `type` on site `site`, or -1.
int SensorOnSite(const mjModel* m, mjtSensor type, int site) {
  for (int s = 0; s < m->nsensor; ++s) {
    if (m->sensor_type[s] == type && m->sensor_objtype[s] == mjOBJ_SITE && m->sensor_objid[s] == site) return s;
  }
  return -1;
}

const char* SensorTag(mjtSensor type) {
  switch (type) {
    case mjSENS_GYRO: return "gyro";
    case mjSENS_ACCELEROMETER: return "accelerometer";
    default: return "framequat";
  }
}

}  // namespace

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
  // the free joint, by its type
  int root = -1, free_joints = 0;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) root = j, ++free_joints;
  }
  if (free_joints != 1) {
    problems->Add(doc.path() + ": the model has " + std::to_string(free_joints) +
                  " free joints; a robot's torso has exactly one");
    return r;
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
    if (a < 0) continue;
    const char* an = mj_id2name(m, mjOBJ_ACTUATOR, a);
    const std::string where = an ? doc.Where("actuator", an) : doc.Where("joint", joints[k]);
    const std::string what = an ? std::string("actuator '") + an + "'" : "the actuator of joint '" + joints[k] + "'";
    const mjtNum* bias = m->actuator_biasprm + mjNBIAS * a;
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) {
      problems->Add(source + ": field 'actuators': " + what + " does not drive joint '" + joints[k] + "'");
    } else if (m->actuator_dyntype[a] != mjDYN_NONE || m->actuator_gaintype[a] != mjGAIN_FIXED ||
               (m->actuator_biastype[a] != mjBIAS_NONE &&
                std::any_of(bias, bias + mjNBIAS, [](mjtNum b) { return b != 0; }))) {
      problems->Add(where + ": " + what + " is not a torque source (it has activation dynamics, a "
                    "non-constant gain or a bias, as a servo has); the controller commands joint torques: "
                    "use <motor> or a <general> actuator with a fixed gain and no bias");
    } else if (ActuatorTorquePerControl(m, a) == 0.0) {
      problems->Add(where + ": " + what + " has gear x gain 0: it cannot move its joint");
    } else if (!std::isfinite(ActuatorTorqueLimit(m, a)) || ActuatorTorqueLimit(m, a) <= 0.0) {
      problems->Add(where + ": " + what + " has no torque limit: give it a ctrlrange (or a forcerange), "
                    "allowed range (0, inf) N m at the joint");
    }
  }

  const std::vector<std::string> feet = ExpandNames(p.foot_geoms, p, true, "foot_geoms", source, problems);
  const std::vector<std::string> sites =
      p.foot_sites.empty() ? std::vector<std::string>{} : ExpandNames(p.foot_sites, p, true, "foot_sites", source, problems);
  const std::vector<std::string> touches = p.touch_sensors.empty()
                                               ? std::vector<std::string>{}
                                               : ExpandNames(p.touch_sensors, p, true, "touch_sensors", source, problems);
  for (std::size_t leg = 0; leg < feet.size() && leg < kNumLegs; ++leg) {
    const int g = Id(m, mjOBJ_GEOM, feet[leg], "foot_geoms", source, problems);
    r.foot_geom[leg] = g;
    if (g >= 0 && m->geom_type[g] != mjGEOM_SPHERE) {
      problems->Add(doc.Where("geom", feet[leg]) + ": field 'foot_geoms' names it, but a foot must be a sphere");
      continue;
    }
    const std::string leg_name = p.leg_names[leg];
    if (!sites.empty()) {
      r.foot_site[leg] = Id(m, mjOBJ_SITE, sites[leg], "foot_sites", source, problems);
    } else if (g >= 0) {
      const std::string name = "mmc_" + leg_name + "_foot";
      r.foot_site[leg] = mj_name2id(m, mjOBJ_SITE, name.c_str());
      if (r.foot_site[leg] < 0 && add) {
        Additions::Site s{name, feet[leg], "", {m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]}, 0.005};
        add->sites.push_back(s);
      }
    }
    if (!touches.empty()) {
      const int t = Id(m, mjOBJ_SENSOR, touches[leg], "touch_sensors", source, problems);
      if (t >= 0 && m->sensor_type[t] != mjSENS_TOUCH) {
        problems->Add(doc.Where("touch", touches[leg]) + ": field 'touch_sensors' names a sensor that is not a touch sensor");
      }
      if (t >= 0) r.touch_adr[leg] = m->sensor_adr[t];
    } else if (g >= 0) {
      const std::string name = "mmc_" + leg_name + "_touch";
      const int t = mj_name2id(m, mjOBJ_SENSOR, name.c_str());
      if (t >= 0) {
        r.touch_adr[leg] = m->sensor_adr[t];
      } else if (add) {
        // a touch site must enclose the foot's contact point: a little larger than the foot
        Additions::Site s{name, feet[leg], "", {m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]},
                          1.25 * m->geom_size[3 * g]};
        add->sites.push_back(s);
        add->sensors.push_back({"touch", name, name});
      }
    }
  }

  // the IMU: a site on the torso with the torso's axes, and its sensors by type
  int imu = -1;
  const std::string imu_name = p.imu_site.empty() ? "mmc_imu" : p.imu_site;
  if (p.imu_site.empty()) {
    imu = mj_name2id(m, mjOBJ_SITE, imu_name.c_str());
    const char* torso = mj_id2name(m, mjOBJ_BODY, r.body_id);
    if (imu < 0 && add && torso) add->sites.push_back({imu_name, "", torso, {0, 0, 0}, 0.01});
    if (imu < 0 && !torso) problems->Add(doc.path() + ": the torso body has no name, so no IMU site can be added; name an imu_site");
  } else {
    imu = Id(m, mjOBJ_SITE, imu_name, "imu_site", source, problems);
    if (imu >= 0 && m->site_bodyid[imu] != r.body_id) {
      problems->Add(doc.Where("site", imu_name) + ": field 'imu_site' names it, but the IMU must be on the torso");
    }
    const mjtNum* q = m->site_quat + 4 * std::max(imu, 0);
    if (imu >= 0 && (std::abs(std::abs(q[0]) - 1.0) > 1e-9)) {
      problems->Add(doc.Where("site", imu_name) + ": the IMU site is rotated in the torso; the controller reads "
                    "the torso's orientation from it, so its axes must be the torso's");
    }
  }
  int* adr[3] = {&r.gyro_adr, &r.accel_adr, &r.quat_adr};
  const mjtSensor types[3] = {mjSENS_GYRO, mjSENS_ACCELEROMETER, mjSENS_FRAMEQUAT};
  for (int k = 0; k < 3; ++k) {
    const int s = imu >= 0 ? SensorOnSite(m, types[k], imu) : -1;
    if (s >= 0) {
      *adr[k] = m->sensor_adr[s];
    } else if (add) {
      add->sensors.push_back({SensorTag(types[k]), "mmc_imu_" + std::string(SensorTag(types[k])), imu_name});
    }
  }
  return r;
}

}  // namespace mmc::model
