#include "model/robot_description.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "common/resources.h"
#include "model/mujoco_ptr.h"

namespace mmc::model {
namespace {

Mat3 RotationOf(const mjtNum* quat) { return Quat(quat[0], quat[1], quat[2], quat[3]).toRotationMatrix(); }

// `value` with every "${VAR}" replaced by the environment variable VAR; an unset one is
// a ConfigError naming the field.
std::string ExpandEnv(const std::string& value, const std::string& source, const std::string& field) {
  std::string out = value;
  for (std::size_t at; (at = out.find("${")) != std::string::npos;) {
    const std::size_t end = out.find('}', at);
    if (end == std::string::npos) throw ConfigError(source + ": field '" + field + "': unclosed '${' in '" + value + "'");
    const std::string var = out.substr(at + 2, end - at - 2);
    const char* v = std::getenv(var.c_str());
    if (!v || !*v) {
      throw ConfigError(source + ": field '" + field + "' names the environment variable " + var +
                        ", which is not set; set it to the folder it stands for");
    }
    out.replace(at, end - at + 1, v);
  }
  return out;
}

std::string Resolve(const std::string& path, const std::string& yaml) {
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(yaml).parent_path() / p;
  return std::filesystem::absolute(p).lexically_normal().string();
}

}  // namespace

RobotParams LoadRobotParams(const std::string& path) {
  RobotParams p = LoadParams<RobotParams>(LoadYamlFile(path), path);
  if (p.mjcf.empty()) throw ConfigError(path + ": field 'mjcf' must name the robot's MJCF file");
  p.mjcf = Resolve(ExpandEnv(p.mjcf, path, "mjcf"), path);
  if (!p.scale_from.empty()) p.scale_from = Resolve(ExpandEnv(p.scale_from, path, "scale_from"), path);
  for (auto [field, q] : {std::pair{"stand_q_rad", &p.stand_q_rad}, std::pair{"folded_q_rad", &p.folded_q_rad}}) {
    if (q->size() != 0 && q->size() != kJointsPerLeg && q->size() != kNumJoints) {
      throw ConfigError(path + ": field '" + field + "' must list 3 angles (every leg), 12 (legs in the "
                        "controller's order), or none");
    }
  }
  if (p.folded_q_rad.empty() != (p.folded_height_m == 0.0)) {
    throw ConfigError(path + ": fields 'folded_q_rad' and 'folded_height_m' go together: give both or neither");
  }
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

void LegChain::Forward(const Vec3& q, Vec3* p_BF, std::array<Vec3, 3>* anchor_B,
                       std::array<Vec3, 3>* axis_B) const {
  // each link's frame in B, and its joint's anchor and axis in B
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    const Link& l = links_[k];
    p += R * l.p_parent;
    R = R * l.R_parent;
    (*anchor_B)[k] = p + R * l.anchor;
    (*axis_B)[k] = R * l.axis;
    // rotating about the anchor moves the frame's origin too
    const Mat3 Rq = Eigen::AngleAxisd(q[k], l.axis).toRotationMatrix();
    p += R * (l.anchor - Rq * l.anchor);
    R = R * Rq;
  }
  *p_BF = p + R * p_foot_;
}

void LegChain::FootPositionAndJacobian(const Vec3& q, Vec3* p_BF, Mat3* J) const {
  std::array<Vec3, 3> anchor_B, axis_B;
  Forward(q, p_BF, &anchor_B, &axis_B);
  if (J) {
    for (int k = 0; k < 3; ++k) J->col(k) = axis_B[k].cross(*p_BF - anchor_B[k]);
  }
}

void LegChain::Joints(const Vec3& q, std::array<Vec3, 3>* anchor_B, std::array<Vec3, 3>* axis_B) const {
  Vec3 p;
  Forward(q, &p, anchor_B, axis_B);
}

Vec3 LegChain::FootPosition(const Vec3& q) const {
  Vec3 p;
  FootPositionAndJacobian(q, &p, nullptr);
  return p;
}

LoadedRobot LoadRobot(const std::string& robot_yaml, const TerrainParams& terrain) {
  CheckParams(terrain, "terrain");
  const RobotParams params = LoadRobotParams(robot_yaml);
  Problems problems;
  std::unique_ptr<MjcfDocument> doc = MjcfDocument::Load(params.mjcf, &problems);
  problems.ThrowIfAny(robot_yaml);
  LoadedRobot r{doc->Compile(terrain), {}};
  Additions add;
  RobotIndex index = ResolveRobot(r.model.get(), params, *doc, robot_yaml, &problems, &add);
  problems.ThrowIfAny(robot_yaml);
  MakeTorqueSources(r.model.get(), params, index, *doc, robot_yaml, &problems);
  problems.ThrowIfAny(robot_yaml);
  if (!add.empty()) {
    // what the controller needs and the MJCF lacks, added in memory; then compiled again
    for (const Additions::Site& s : add.sites) {
      const bool ok = s.geom.empty() ? doc->AddSiteToBody(s.body, s.name, s.pos, s.size)
                                     : doc->AddSiteBesideGeom(s.geom, s.name, s.pos, s.size);
      if (!ok) problems.Add(doc->path() + ": cannot add site '" + s.name + "': its body or geom has no element");
    }
    for (const Additions::Sensor& s : add.sensors) doc->AddSensor(s.type, s.name, s.site);
    problems.ThrowIfAny(robot_yaml);
    r.model = doc->Compile(terrain);
    index = ResolveRobot(r.model.get(), params, *doc, robot_yaml, &problems, nullptr);
    MakeTorqueSources(r.model.get(), params, index, *doc, robot_yaml, &problems);
    problems.ThrowIfAny(robot_yaml);
  }
  r.robot = RobotDescription::Build(r.model.get(), params, index, robot_yaml, &problems);
  problems.ThrowIfAny(robot_yaml);
  return r;
}

void WholeBodyInertia(const mjModel* m, const RobotIndex& index, const Vec12& q, Vec3* com_B,
                      Mat3* inertia_B) {
  DataPtr d = MakeData(m);
  for (int k = 0; k < kNumJoints; ++k) d->qpos[index.qpos_adr[k]] = q[k];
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

Vec12 StaticStandTorques(const mjModel* m, const RobotDescription& r) {
  DataPtr d = MakeData(m);
  for (int k = 0; k < kNumJoints; ++k) d->qpos[r.index.qpos_adr[k]] = r.stand_q[k];
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());
  std::vector<mjtNum> bias(m->nv);
  mj_rne(m, d.get(), 0, bias.data());
  Vec3 com_B;
  Mat3 inertia_B;
  WholeBodyInertia(m, r.index, r.stand_q, &com_B, &inertia_B);
  const double mass = m->body_subtreemass[r.index.body_id];
  // shares: rows sum, moment about y (x f), moment about x (y f)
  Eigen::Matrix<double, 3, kNumLegs> A;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 p_CF = r.legs[leg].FootPosition(r.stand_q.segment<3>(kJointsPerLeg * leg)) - com_B;
    A.col(leg) = Vec3(1.0, p_CF.x(), p_CF.y());
  }
  const Vec4 f = A.transpose() * (A * A.transpose()).ldlt().solve(Vec3(mass * kGravity, 0.0, 0.0));
  Vec12 tau;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int k = kJointsPerLeg * leg;
    Vec3 p;
    Mat3 J;
    r.legs[leg].FootPositionAndJacobian(r.stand_q.segment<3>(k), &p, &J);
    const Vec3 t = -J.transpose() * Vec3(0.0, 0.0, f[leg]);
    for (int j = 0; j < kJointsPerLeg; ++j) tau[k + j] = bias[r.index.dof_adr[k + j]] + t[j];
  }
  return tau;
}

StandLoad WorstStandShare(const Vec12& tau, const RobotDescription& r) {
  const Vec12 share = tau.cwiseAbs().cwiseQuotient(r.torque_limit_nm);
  StandLoad worst;
  worst.share = share.maxCoeff(&worst.joint);
  return worst;
}

StandLoad WorstStandShare(const mjModel* m, const RobotDescription& r) {
  return WorstStandShare(StaticStandTorques(m, r), r);
}

double StandLegExtensionThatHolds(const mjModel* nominal, const mjModel* plant, const RobotDescription& robot,
                                  double share_max) {
  RobotParams p = robot.params;
  p.stand_q_rad.clear();
  p.body_height_m = 0.0;
  p.stand_keyframe.clear();
  for (int step = 0; step <= 6; ++step) {
    p.stand_leg_extension = 0.65 + 0.05 * step;
    Problems problems;
    // the description's legs are in the controller's order already: Build keeps them so
    RobotDescription r = RobotDescription::Build(nominal, p, robot.index, p.name, &problems);
    if (problems.empty() && WorstStandShare(plant, r).share <= share_max) return p.stand_leg_extension;
  }
  return 0.0;
}

}  // namespace mmc::model
