#include "model/robot_index.h"

#include <stdexcept>
#include <string>

namespace mmc::model {
namespace {

int Id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("model has no " + std::string(mju_type2Str(type)) + " '" + name + "'");
  return id;
}

}  // namespace

RobotIndex RobotIndex::Build(const mjModel* m, const std::string& torso_body,
                             const std::string& root_joint, const std::vector<std::string>& legs,
                             const std::vector<std::string>& joints) {
  RobotIndex r;
  r.body_id = Id(m, mjOBJ_BODY, torso_body);
  const int root = Id(m, mjOBJ_JOINT, root_joint);
  if (m->jnt_type[root] != mjJNT_FREE) throw std::runtime_error("joint '" + root_joint + "' is not free");
  r.root_qpos = m->jnt_qposadr[root];
  r.root_dof = m->jnt_dofadr[root];
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string& l = legs[leg];
    for (int j = 0; j < kJointsPerLeg; ++j) {
      const std::string name = l + "_" + joints[j];
      const int k = leg * kJointsPerLeg + j;
      r.joint_id[k] = Id(m, mjOBJ_JOINT, name);
      r.qpos_adr[k] = m->jnt_qposadr[r.joint_id[k]];
      r.dof_adr[k] = m->jnt_dofadr[r.joint_id[k]];
      r.actuator_id[k] = Id(m, mjOBJ_ACTUATOR, name);
      r.link_body[leg][j] = Id(m, mjOBJ_BODY, name);
    }
    r.foot_site[leg] = Id(m, mjOBJ_SITE, l + "_foot");
    r.foot_geom[leg] = Id(m, mjOBJ_GEOM, l + "_foot");
    r.touch_adr[leg] = m->sensor_adr[Id(m, mjOBJ_SENSOR, l + "_touch")];
  }
  r.gyro_adr = m->sensor_adr[Id(m, mjOBJ_SENSOR, "imu_gyro")];
  r.accel_adr = m->sensor_adr[Id(m, mjOBJ_SENSOR, "imu_accel")];
  r.quat_adr = m->sensor_adr[Id(m, mjOBJ_SENSOR, "imu_quat")];
  return r;
}

}  // namespace mmc::model
