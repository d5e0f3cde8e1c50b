#include "model/load.h"

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "common/types.h"

namespace mmc::model {
namespace {

void ScaleBody(mjModel* m, int body, double scale) {
  m->body_mass[body] *= scale;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * body + k] *= scale;
}

// Adds a point mass at p_B (in the body frame) to `body`.
void AddPointMass(mjModel* m, int body, double mass, const Vec3& p_B) {
  const double m0 = m->body_mass[body];
  const Vec3 c0(m->body_ipos + 3 * body);
  const Quat q0(m->body_iquat[4 * body], m->body_iquat[4 * body + 1],
                m->body_iquat[4 * body + 2], m->body_iquat[4 * body + 3]);
  const Mat3 R0 = q0.toRotationMatrix();
  const Mat3 I0 = R0 * Vec3(m->body_inertia + 3 * body).asDiagonal() * R0.transpose();

  // combined COM, and each part's inertia moved there (parallel axis)
  const double m1 = m0 + mass;
  const Vec3 c1 = (m0 * c0 + mass * p_B) / m1;
  auto shift = [](double mi, const Vec3& d) {
    return Mat3(mi * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  const Mat3 I1 = I0 + shift(m0, c0 - c1) + shift(mass, p_B - c1);

  // MuJoCo stores a diagonal inertia in the frame body_iquat
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I1);
  Mat3 axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1.0;
  const Quat q1(axes);
  m->body_mass[body] = m1;
  for (int k = 0; k < 3; ++k) {
    m->body_ipos[3 * body + k] = c1[k];
    m->body_inertia[3 * body + k] = eig.eigenvalues()[k];
  }
  m->body_iquat[4 * body] = q1.w();
  m->body_iquat[4 * body + 1] = q1.x();
  m->body_iquat[4 * body + 2] = q1.y();
  m->body_iquat[4 * body + 3] = q1.z();
  // the inertial frame has left the body frame: drop the compiler's shortcuts that
  // assumed they coincide
  m->body_sameframe[body] = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == body && m->geom_sameframe[g] == 2) m->geom_sameframe[g] = 0;
  }
  for (int s = 0; s < m->nsite; ++s) {
    if (m->site_bodyid[s] == body && m->site_sameframe[s] == 2) m->site_sameframe[s] = 0;
  }
}

}  // namespace

void ApplyLoad(const LoadParams& load, const RobotDescription& robot, mjModel* plant,
               mjData* scratch) {
  CheckParams(load, "load");
  const RobotIndex& index = robot.index;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double scale = LegScale(load, robot, leg);
    for (int body : index.link_body[leg]) ScaleBody(plant, body, scale);
  }
  if (load.payload_kg > 0) {
    AddPointMass(plant, index.body_id, load.payload_kg,
                 Vec3(load.payload_pos_m[0], load.payload_pos_m[1], load.payload_pos_m[2]));
  }
  // derived constants (subtree masses, dof_M0, ...) follow the edited masses
  DataPtr own;
  if (!scratch) {
    own = MakeData(plant);
    scratch = own.get();
  }
  mj_setConst(plant, scratch);
}

double LegScale(const LoadParams& load, const RobotDescription& robot, int leg) {
  return (robot.front[leg] > 0 ? load.front_leg_mass_scale : load.rear_leg_mass_scale) * load.leg_mass_scale[leg];
}

void ReapplyLoad(const LoadParams& load, const RobotDescription& robot, const mjModel* u, mjModel* m,
                 mjData* scratch) {
  // every inertial quantity ApplyLoad may change; the model's layout is unchanged
  std::copy(u->body_mass, u->body_mass + m->nbody, m->body_mass);
  std::copy(u->body_inertia, u->body_inertia + 3 * m->nbody, m->body_inertia);
  std::copy(u->body_ipos, u->body_ipos + 3 * m->nbody, m->body_ipos);
  std::copy(u->body_iquat, u->body_iquat + 4 * m->nbody, m->body_iquat);
  std::copy(u->body_sameframe, u->body_sameframe + m->nbody, m->body_sameframe);
  std::copy(u->geom_sameframe, u->geom_sameframe + m->ngeom, m->geom_sameframe);
  std::copy(u->site_sameframe, u->site_sameframe + m->nsite, m->site_sameframe);
  ApplyLoad(load, robot, m, scratch);
}

double LegLinkMass(const mjModel* m, const RobotIndex& index, int leg) {
  double sum = 0;
  for (int body : index.link_body[leg]) sum += m->body_mass[body];
  return sum;
}

double TotalMass(const mjModel* m) {
  double sum = 0;
  for (int b = 0; b < m->nbody; ++b) sum += m->body_mass[b];
  return sum;
}

}  // namespace mmc::model
