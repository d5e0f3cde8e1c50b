#include "model/robot_description.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <stdexcept>

#include "common/resources.h"
#include "model/mujoco_ptr.h"

namespace mmc::model {
namespace {

Mat3 RotationOf(const mjtNum* quat) { return Quat(quat[0], quat[1], quat[2], quat[3]).toRotationMatrix(); }

}  // namespace

RobotParams LoadRobotParams(const std::string& path) {
  RobotParams p = LoadParams<RobotParams>(LoadYamlFile(path), path);
  if (p.mjcf.empty()) throw ConfigError(path + ": field 'mjcf' must name the robot's MJCF file");
  const std::filesystem::path mjcf(p.mjcf);
  if (mjcf.is_relative()) p.mjcf = (std::filesystem::path(path).parent_path() / mjcf).string();
  p.mjcf = std::filesystem::absolute(p.mjcf).lexically_normal().string();
  return p;
}

std::string DefaultRobotPath() { return DataPath("models/mini_cheetah/robot.yaml"); }

LegChain::LegChain(const mjModel* m, int torso_body, int foot_site, const std::array<int, 3>& joints) {
  // the bodies from the foot's up to the torso's child, then walked torso outwards
  std::vector<int> path;
  for (int b = m->site_bodyid[foot_site]; b != torso_body; b = m->body_parentid[b]) {
    if (b == 0) throw std::runtime_error("the foot site is not on a body below the torso");
    path.push_back(b);
  }
  int jointed = 0;
  for (int b : path) {
    if (m->body_jntnum[b] > 1) throw std::runtime_error("a leg body has more than one joint");
    jointed += m->body_jntnum[b];
  }
  if (jointed != 3) throw std::runtime_error("a leg needs exactly three hinge joints");
  // fold the bodies without joints into the pose of the next link (or the foot)
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  std::size_t link = 0;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const int b = *it;
    const Mat3 R_b = RotationOf(m->body_quat + 4 * b);
    const Vec3 p_b(m->body_pos + 3 * b);
    p += R * p_b;
    R = R * R_b;
    if (m->body_jntnum[b] == 0) continue;
    const int j = m->body_jntadr[b];
    if (j != joints[link] || m->jnt_type[j] != mjJNT_HINGE) {
      throw std::runtime_error("the leg's joints are not the named hinges, torso outwards");
    }
    Link& l = links_[link++];
    l.R_parent = R;
    l.p_parent = p;
    l.anchor = Vec3(m->jnt_pos + 3 * j);
    l.axis = Vec3(m->jnt_axis + 3 * j).normalized();
    R.setIdentity();
    p.setZero();
  }
  // a site's orientation does not move its origin
  p_foot_ = p + R * Vec3(m->site_pos + 3 * foot_site);
  root_B_ = links_[0].p_parent + links_[0].R_parent * links_[0].anchor;
}

void LegChain::FootPositionAndJacobian(const Vec3& q, Vec3* p_BF, Mat3* J) const {
  // forward pass: each link's frame in B, and its joint's anchor and axis in B
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  std::array<Vec3, 3> anchor_B, axis_B;
  for (int k = 0; k < 3; ++k) {
    const Link& l = links_[k];
    p += R * l.p_parent;
    R = R * l.R_parent;
    anchor_B[k] = p + R * l.anchor;
    axis_B[k] = R * l.axis;
    // rotating about the anchor moves the frame's origin too
    const Mat3 Rq = Eigen::AngleAxisd(q[k], l.axis).toRotationMatrix();
    p += R * (l.anchor - Rq * l.anchor);
    R = R * Rq;
  }
  *p_BF = p + R * p_foot_;
  if (J) {
    for (int k = 0; k < 3; ++k) J->col(k) = axis_B[k].cross(*p_BF - anchor_B[k]);
  }
}

Vec3 LegChain::FootPosition(const Vec3& q) const {
  Vec3 p;
  FootPositionAndJacobian(q, &p, nullptr);
  return p;
}

LoadedRobot LoadRobot(const std::string& robot_yaml, const TerrainParams& terrain) {
  const RobotParams params = LoadRobotParams(robot_yaml);
  LoadedRobot r{LoadScene(params.mjcf, terrain), {}};
  r.robot = RobotDescription::Build(r.model.get(), params, robot_yaml);
  return r;
}

void WholeBodyInertia(const mjModel* m, const RobotIndex& index, const Vec3& leg_q, Vec3* com_B,
                      Mat3* inertia_B) {
  DataPtr d = MakeData(m);
  for (int k = 0; k < kNumJoints; ++k) d->qpos[index.qpos_adr[k]] = leg_q[k % kJointsPerLeg];
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  const int torso = index.body_id;
  const Vec3 p_W(d->xpos + 3 * torso);
  const Mat3 R_WB = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * torso);
  const Vec3 c_W(d->subtree_com + 3 * torso);
  *com_B = R_WB.transpose() * (c_W - p_W);
  // every body below the torso, its inertia moved to the common COM (parallel axis)
  Mat3 I_W = Mat3::Zero();
  for (int b = 1; b < m->nbody; ++b) {
    int a = b;
    while (a != 0 && a != torso) a = m->body_parentid[a];
    if (a != torso) continue;
    const Mat3 R_i = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b);
    const Vec3 r = Vec3(d->xipos + 3 * b) - c_W;
    const double mass = m->body_mass[b];
    I_W += R_i * Vec3(m->body_inertia + 3 * b).asDiagonal() * R_i.transpose() +
           mass * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  *inertia_B = R_WB.transpose() * I_W * R_WB;
}

RobotDescription RobotDescription::Build(const mjModel* m, const RobotParams& params,
                                         const std::string& source) {
  CheckParams(params, source);
  if (params.leg_names.size() != kNumLegs) {
    throw ConfigError(source + ": field 'leg_names' must list " + std::to_string(kNumLegs) + " legs");
  }
  if (params.joint_names.size() != kJointsPerLeg) {
    throw ConfigError(source + ": field 'joint_names' must list " + std::to_string(kJointsPerLeg) +
                      " joints per leg");
  }
  RobotDescription r;
  r.params = params;
  if (m->nv != 6 + kNumJoints) {
    throw ConfigError(source + " (" + params.mjcf + "): the model has " + std::to_string(m->nv) +
                      " degrees of freedom; a robot has a free torso and " +
                      std::to_string(kNumJoints) + " joints, " + std::to_string(6 + kNumJoints));
  }
  try {
    r.index = RobotIndex::Build(m, params.torso_body, params.root_joint, params.leg_names,
                                params.joint_names);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      std::array<int, 3> joints;
      for (int j = 0; j < kJointsPerLeg; ++j) joints[j] = r.index.joint_id[kJointsPerLeg * leg + j];
      r.legs[leg] = LegChain(m, r.index.body_id, r.index.foot_site[leg], joints);
    }
  } catch (const std::runtime_error& e) {
    throw ConfigError(source + " (" + params.mjcf + "): " + e.what());
  }
  // the leg order the gaits assume: FR, FL, HR, HL
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3& h = r.legs[leg].root_B();
    r.side[leg] = h.y() >= 0.0 ? 1.0 : -1.0;
    r.front[leg] = h.x() >= 0.0 ? 1.0 : -1.0;
    const double want_side = (leg == kFL || leg == kHL) ? 1.0 : -1.0;
    const double want_front = leg <= kFL ? 1.0 : -1.0;
    if (r.side[leg] != want_side || r.front[leg] != want_front) {
      throw ConfigError(source + ": field 'leg_names' must list the legs right front, left front, "
                        "right hind, left hind; leg '" + params.leg_names[leg] +
                        "' is not where that order puts it");
    }
  }
  r.foot_radius_m = m->geom_size[3 * r.index.foot_geom[0]];
  for (int b = 0; b < m->nbody; ++b) r.mass_kg += m->body_mass[b];
  WholeBodyInertia(m, r.index, r.StandPose(), &r.com_stand_B, &r.inertia_stand_B);
  r.mpc_mass_kg = params.mpc_mass_kg > 0.0 ? params.mpc_mass_kg : r.mass_kg;
  const Vec3 given(params.mpc_inertia_kg_m2[0], params.mpc_inertia_kg_m2[1], params.mpc_inertia_kg_m2[2]);
  r.mpc_inertia_B = given.minCoeff() > 0.0 ? given : Vec3(r.inertia_stand_B.diagonal());
  const double weight_n = r.mass_kg * kGravity;
  r.compensation_max_force_n = params.compensation_max_force_n > 0.0 ? params.compensation_max_force_n : weight_n;
  r.compensation_max_force_rate_n_per_s = params.compensation_max_force_rate_n_per_s > 0.0
                                              ? params.compensation_max_force_rate_n_per_s
                                              : weight_n / 0.001;
  return r;
}

}  // namespace mmc::model
