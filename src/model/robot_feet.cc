// The feet and the IMU of a robot's compiled model: found where the robot YAML leaves
// them out, with the sites and sensors the model lacks.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "model/mujoco_ptr.h"
#include "model/robot_index_parts.h"

namespace mmc::model {
namespace {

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

bool IsFootShape(int type) {
  return type == mjGEOM_SPHERE || type == mjGEOM_CAPSULE || type == mjGEOM_BOX || type == mjGEOM_ELLIPSOID ||
         type == mjGEOM_CYLINDER || type == mjGEOM_MESH;
}

// Whether `body` is `top` or below it.
bool Below(const mjModel* m, int body, int top) {
  for (int b = body; b > 0; b = m->body_parentid[b]) {
    if (b == top) return true;
  }
  return false;
}

// "file:line: <geom ...>" of a named geom; else the geom's number and its body.
std::string GeomWhere(const mjModel* m, const MjcfDocument& doc, int g) {
  if (const char* name = mj_id2name(m, mjOBJ_GEOM, g)) return doc.Where("geom", name);
  const char* body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  return doc.path() + ": the unnamed geom " + std::to_string(g) + " of body '" + (body ? body : "?") + "'";
}

// The world positions at qpos0 of every geom and joint anchor of `m`.
struct AtQpos0 {
  explicit AtQpos0(const mjModel* m) : d(MakeData(m)) { mj_kinematics(m, d.get()); }
  DataPtr d;
};

// The contact geom (it collides with something) on `joint`'s body or below it whose centre
// is farthest from the joint's anchor at qpos0; -1 if there is none.
int DistalContactGeom(const mjModel* m, const AtQpos0& at, int joint) {
  const Vec3 anchor(at.d->xanchor + 3 * joint);
  int best = -1;
  double farthest = -1.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if ((m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) || !Below(m, m->geom_bodyid[g], m->jnt_bodyid[joint])) {
      continue;
    }
    const double d = (Vec3(at.d->geom_xpos + 3 * g) - anchor).norm();
    if (d > farthest) farthest = d, best = g;
  }
  return best;
}

// The MJCF word for a geom type.
const char* GeomTypeName(int type) {
  switch (type) {
    case mjGEOM_SPHERE: return "sphere";
    case mjGEOM_CAPSULE: return "capsule";
    case mjGEOM_BOX: return "box";
    case mjGEOM_ELLIPSOID: return "ellipsoid";
    case mjGEOM_CYLINDER: return "cylinder";
    case mjGEOM_MESH: return "mesh";
    default: return "other";
  }
}

}  // namespace

FootContact FindFootContact(const mjModel* m, int g, int joint) {
  FootContact c;
  c.shape = GeomTypeName(m->geom_type[g]);
  const mjtNum* size = m->geom_size + 3 * g;
  const Vec3 p_g(m->geom_pos + 3 * g);
  const Mat3 R_g = Quat(m->geom_quat[4 * g], m->geom_quat[4 * g + 1], m->geom_quat[4 * g + 2],
                        m->geom_quat[4 * g + 3]).toRotationMatrix();
  if (m->geom_type[g] == mjGEOM_SPHERE) {
    c.p_body = p_g;
    c.radius_m = size[0];
    c.touch_radius_m = 1.25 * c.radius_m;
    return c;
  }
  // the joint's anchor in the geom's body frame, at qpos0; the way from it to the geom
  const AtQpos0 at(m);
  const int b = m->geom_bodyid[g];
  const Mat3 R_WB = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(at.d->xmat + 9 * b);
  const Vec3 anchor = R_WB.transpose() * (Vec3(at.d->xanchor + 3 * joint) - Vec3(at.d->xpos + 3 * b));
  const Vec3 out = (p_g - anchor).normalized();
  const Vec3 out_g = R_g.transpose() * out;  // in the geom's frame
  Vec3 support_g = Vec3::Zero();
  switch (m->geom_type[g]) {
    case mjGEOM_CAPSULE: {
      const double end = out_g.z() >= 0.0 ? size[1] : -size[1];
      c.p_body = p_g + R_g * Vec3(0.0, 0.0, end);
      c.radius_m = size[0];
      c.touch_radius_m = 1.25 * c.radius_m;
      return c;
    }
    case mjGEOM_BOX:
      support_g = out_g.cwiseSign().cwiseProduct(Vec3(size[0], size[1], size[2]));
      c.radius_m = std::min({size[0], size[1], size[2]});
      break;
    case mjGEOM_ELLIPSOID: {
      const Vec3 s(size[0], size[1], size[2]);
      support_g = s.cwiseProduct(s).cwiseProduct(out_g) / s.cwiseProduct(out_g).norm();
      c.radius_m = s.minCoeff();
      break;
    }
    case mjGEOM_CYLINDER: {
      const Vec3 radial(out_g.x(), out_g.y(), 0.0);
      support_g = (radial.norm() > 1e-12 ? Vec3(size[0] * radial.normalized()) : Vec3::Zero()) +
                  Vec3(0.0, 0.0, out_g.z() >= 0.0 ? size[1] : -size[1]);
      c.radius_m = std::min(size[0], size[1]);
      break;
    }
    default: {  // a mesh: its vertices are in the geom's frame
      const int mesh = m->geom_dataid[g];
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      double best = -std::numeric_limits<double>::infinity();
      for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
        const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
        const Vec3 x(p[0], p[1], p[2]);
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
        if (x.dot(out_g) > best) best = x.dot(out_g), support_g = x;
      }
      c.radius_m = 0.5 * (hi - lo).minCoeff();
      break;
    }
  }
  c.p_body = p_g + R_g * support_g - c.radius_m * out;
  c.touch_radius_m = 1.25 * (m->geom_rbound[g] + (c.p_body - p_g).norm());
  return c;
}

bool ResolveFeet(const mjModel* m, const RobotParams& p, const MjcfDocument& doc,
                 const std::vector<std::string>& joints, const std::string& source, Problems* problems,
                 Additions* add, RobotIndex* index) {
  RobotIndex& r = *index;
  const bool find_feet = p.foot_geoms.empty();
  const std::vector<std::string> feet =
      find_feet ? std::vector<std::string>{} : ExpandNames(p.foot_geoms, p, true, "foot_geoms", source, problems);
  const std::vector<std::string> sites =
      p.foot_sites.empty() ? std::vector<std::string>{} : ExpandNames(p.foot_sites, p, true, "foot_sites", source, problems);
  const std::vector<std::string> touches = p.touch_sensors.empty()
                                               ? std::vector<std::string>{}
                                               : ExpandNames(p.touch_sensors, p, true, "touch_sensors", source, problems);
  const bool joints_known = std::none_of(r.joint_id.begin(), r.joint_id.end(), [](int j) { return j < 0; }) &&
                            joints.size() == kNumJoints;
  if (find_feet && !joints_known) return false;
  const std::optional<AtQpos0> at = find_feet ? std::optional<AtQpos0>(std::in_place, m) : std::nullopt;
  for (int leg = 0; leg < kNumLegs && (find_feet || leg < static_cast<int>(feet.size())); ++leg) {
    const int knee = r.joint_id[kJointsPerLeg * leg + 2];
    const int g = find_feet ? DistalContactGeom(m, *at, knee) : Id(m, mjOBJ_GEOM, feet[leg], "foot_geoms", source, problems);
    const std::string leg_name = p.leg_names[leg];
    if (g < 0 && find_feet) {
      problems->Add(doc.Where("joint", joints[kJointsPerLeg * leg + 2]) + ": leg '" + leg_name + "' has no contact "
                    "geom at or below its last joint; name its foot in foot_geoms");
    }
    r.foot_geom[leg] = g;
    if (g < 0 || knee < 0) continue;
    if (!IsFootShape(m->geom_type[g]) || !Below(m, m->geom_bodyid[g], m->jnt_bodyid[knee])) {
      problems->Add(GeomWhere(m, doc, g) + ": it is leg '" + leg_name + "''s foot, but a foot must be a sphere, "
                    "capsule, box, ellipsoid, cylinder or mesh on a body below the leg's last joint");
      continue;
    }
    const FootContact c = FindFootContact(m, g, knee);
    r.foot_radius[leg] = c.radius_m;
    const char* geom_name = mj_id2name(m, mjOBJ_GEOM, g);
    const char* body_name = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
    // a site added for the foot: beside the geom by its name, else in its body by the body's
    auto site_at_foot = [&](const std::string& name, double size) {
      if (!geom_name && !body_name) {
        problems->Add(GeomWhere(m, doc, g) + ": leg '" + leg_name + "''s foot and its body have no name, so no site "
                      "can be added there; name foot_sites and touch_sensors");
        return;
      }
      add->sites.push_back({name, geom_name ? geom_name : "", geom_name ? "" : body_name,
                            {c.p_body.x(), c.p_body.y(), c.p_body.z()}, size});
    };
    if (!sites.empty()) {
      r.foot_site[leg] = Id(m, mjOBJ_SITE, sites[leg], "foot_sites", source, problems);
    } else {
      const std::string name = "mmc_" + leg_name + "_foot";
      r.foot_site[leg] = mj_name2id(m, mjOBJ_SITE, name.c_str());
      if (r.foot_site[leg] < 0 && add) site_at_foot(name, 0.005);
    }
    if (!touches.empty()) {
      const int t = Id(m, mjOBJ_SENSOR, touches[leg], "touch_sensors", source, problems);
      if (t >= 0 && m->sensor_type[t] != mjSENS_TOUCH) {
        problems->Add(doc.Where("touch", touches[leg]) + ": field 'touch_sensors' names a sensor that is not a touch sensor");
      }
      if (t >= 0) r.touch_adr[leg] = m->sensor_adr[t];
    } else {
      const std::string name = "mmc_" + leg_name + "_touch";
      const int t = mj_name2id(m, mjOBJ_SENSOR, name.c_str());
      if (t >= 0) {
        r.touch_adr[leg] = m->sensor_adr[t];
      } else if (add) {
        site_at_foot(name, c.touch_radius_m);
        add->sensors.push_back({"touch", name, name});
      }
    }
  }
  return true;
}

void ResolveImu(const mjModel* m, const RobotParams& p, const MjcfDocument& doc, const std::string& source,
                Problems* problems, Additions* add, RobotIndex* index) {
  RobotIndex& r = *index;
  // the IMU: a site on the torso with the torso's axes, and its sensors by type
  int imu = -1;
  std::string imu_name = p.imu_site;
  if (imu_name.empty()) {
    // the torso's site that a gyro reads, else its site named "imu", else one at its origin
    for (int s = 0; s < m->nsensor && imu < 0; ++s) {
      const int site = m->sensor_objid[s];
      if (m->sensor_type[s] == mjSENS_GYRO && m->site_bodyid[site] == r.body_id) imu = site;
    }
    const int named = mj_name2id(m, mjOBJ_SITE, "imu");
    if (imu < 0 && named >= 0 && m->site_bodyid[named] == r.body_id) imu = named;
    const char* found = imu >= 0 ? mj_id2name(m, mjOBJ_SITE, imu) : nullptr;
    imu_name = found ? found : "mmc_imu";
    if (!found) imu = mj_name2id(m, mjOBJ_SITE, imu_name.c_str());
  } else {
    imu = Id(m, mjOBJ_SITE, imu_name, "imu_site", source, problems);
    if (imu >= 0 && m->site_bodyid[imu] != r.body_id) {
      problems->Add(doc.Where("site", imu_name) + ": field 'imu_site' names it, but the IMU must be on the torso");
      imu = -1;
    }
  }
  const char* torso = mj_id2name(m, mjOBJ_BODY, r.body_id);
  if (imu >= 0 && std::abs(std::abs(m->site_quat[4 * imu]) - 1.0) > 1e-9) {
    // the controller reads the torso's orientation: a site beside it with the torso's axes
    doc.NoteOnce(doc.Where("site", imu_name), "the IMU site is rotated in the torso: the controller reads a site "
                                               "'mmc_imu' at its place with the torso's axes");
    const mjtNum* pos = m->site_pos + 3 * imu;
    imu_name = "mmc_imu";
    imu = mj_name2id(m, mjOBJ_SITE, imu_name.c_str());
    if (imu < 0 && add && torso) add->sites.push_back({imu_name, "", torso, {pos[0], pos[1], pos[2]}, 0.01});
  } else if (imu < 0 && imu_name == "mmc_imu" && add && torso) {
    add->sites.push_back({imu_name, "", torso, {0, 0, 0}, 0.01});
  }
  if (imu < 0 && imu_name == "mmc_imu" && !torso) {
    problems->Add(doc.path() + ": the torso body has no name, so no IMU site can be added; name an imu_site");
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
}

}  // namespace mmc::model
