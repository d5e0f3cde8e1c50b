#include "sim/mujoco_engine.h"

#include <algorithm>
#include <memory>

#include "common/rotation.h"

namespace mmc::sim {

MujocoEngine::MujocoEngine(const mjModel* nominal, const model::RobotDescription& robot,
                           const model::LoadParams& load, const ActuatorParams& actuator, double physics_dt_s,
                           double contact_threshold_n)
    : robot_(&robot),
      index_(robot.index),
      model_(model::CopyModel(nominal)),
      unloaded_(model::CopyModel(nominal)),
      actuator_(actuator, robot.params.motor, robot.torque_limit_nm),
      physics_dt_s_(physics_dt_s),
      contact_threshold_n_(contact_threshold_n) {
  model::ApplyLoad(load, robot, model_.get());
  model_->opt.timestep = physics_dt_s_;
  data_ = model::MakeData(model_.get());
  load_data_ = model::MakeData(model_.get());
  qpos_step1_in_.resize(model_->nq);
}

void MujocoEngine::SetLoad(const model::LoadParams& load) {
  model::ReapplyLoad(load, *robot_, unloaded_.get(), model_.get(), load_data_.get());
  model_->opt.timestep = physics_dt_s_;
}

namespace {

// MuJoCo's arrays of the state, in the checkpoint's order; qpos as step1 received it.
template <class Data, class Num, class F>
void ForEachStateArray(const mjModel* m, Data* d, Num* qpos_step1_in, F f) {
  f(qpos_step1_in, m->nq);
  f(d->qvel, m->nv);
  f(d->act, m->na);
  f(d->ctrl, m->nu);
  f(d->qacc_warmstart, m->nv);
  f(d->qfrc_applied, m->nv);
  f(d->xfrc_applied, 6 * m->nbody);
}

}  // namespace

void MujocoEngine::SaveState(StateWriter& w) const {
  w(data_->time);
  const mjData* d = data_.get();
  ForEachStateArray(model_.get(), d, qpos_step1_in_.data(), [&](const mjtNum* a, int n) {
    w(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(a, n)));
  });
  w(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(data_->sensordata, model_->nsensordata)));
  w(tau_applied_)(ground_force_W_)(ground_moment_W_);
}

void MujocoEngine::RestoreState(StateReader& r) {
  r(data_->time);
  ForEachStateArray(model_.get(), data_.get(), qpos_step1_in_.data(), [&](mjtNum* a, int n) {
    Eigen::VectorXd v;
    r(v);
    if (v.size() != n) r.Fail("the checkpoint's MuJoCo state has other sizes than the model's");
    Eigen::Map<Eigen::VectorXd>(a, n) = v;
  });
  Eigen::VectorXd sensors;
  r(sensors);
  if (sensors.size() != model_->nsensordata) r.Fail("the checkpoint's sensors do not fit the model");
  r(tau_applied_)(ground_force_W_)(ground_moment_W_);
  std::copy(qpos_step1_in_.data(), qpos_step1_in_.data() + model_->nq, data_->qpos);
  // positions, velocities and collisions as after the step that was saved; then the
  // sensors exactly as they were (step1 recomputes only their position and velocity stages)
  Step1();
  Eigen::Map<Eigen::VectorXd>(data_->sensordata, model_->nsensordata) = sensors;
}

void MujocoEngine::Reset(const Vec3& p_WB, const Quat& q_WB, const Vec12& q) {
  mj_resetData(model_.get(), data_.get());
  index_.WritePose(p_WB, q_WB, q, data_->qpos);
  tau_applied_.setZero();
  ground_force_W_.setZero();
  ground_moment_W_.setZero();
  SetPush(Vec3::Zero());
  // step1 computes positions, velocities and collisions for the current state
  Step1();
}

void MujocoEngine::SetPush(const Vec3& f_W) {
  for (int k = 0; k < 3; ++k) data_->xfrc_applied[6 * index_.body_id + k] = f_W[k];
}

void MujocoEngine::Step(const Vec12& tau_cmd, const Vec12& torque_fraction) {
  for (int k = 0; k < kNumJoints; ++k) {
    const double qd = data_->qvel[index_.dof_adr[k]];
    tau_applied_[k] = actuator_.Torque(k, tau_cmd[k], qd) * torque_fraction[k];
    // the MJCF's actuator turns control into joint torque by its gear and gain
    data_->ctrl[index_.actuator_id[k]] = tau_applied_[k] / robot_->torque_per_control[k];
  }
  mj_step2(model_.get(), data_.get());
  SumGroundWrench();
  Step1();
}

void MujocoEngine::Step1() {
  std::copy(data_->qpos, data_->qpos + model_->nq, qpos_step1_in_.data());
  mj_step1(model_.get(), data_.get());
}

void MujocoEngine::SumGroundWrench() {
  // between step2 and the next step1, the contacts and their forces belong together
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  const Vec3 p_com(d->subtree_com + 3 * index_.body_id);
  ground_force_W_.setZero();
  ground_moment_W_.setZero();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    mjtNum f_C[6];
    mj_contactForce(m, d, c, f_C);
    // the contact frame's rows are its axes in W; the force acts on geom2's body
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_CW(con.frame);
    Vec3 f_W = R_CW.transpose() * Vec3(f_C[0], f_C[1], f_C[2]);
    if (m->geom_bodyid[con.geom2] == 0) f_W = -f_W;
    ground_force_W_ += f_W;
    ground_moment_W_ += (Vec3(con.pos) - p_com).cross(f_W);
  }
}

void MujocoEngine::ReadState(RobotState* s) const {
  const mjData* d = data_.get();
  const double* qpos = d->qpos + index_.root_qpos;
  const double* qvel = d->qvel + index_.root_dof;
  s->p_WB = Vec3(qpos[0], qpos[1], qpos[2]);
  s->q_WB = Quat(qpos[3], qpos[4], qpos[5], qpos[6]).normalized();
  s->R_WB = s->q_WB.toRotationMatrix();
  s->rpy = RpyFromRotation(s->R_WB);
  // a free joint's linear velocity is in W, its angular velocity in B
  s->v_WB = Vec3(qvel[0], qvel[1], qvel[2]);
  s->w_B = Vec3(qvel[3], qvel[4], qvel[5]);
  s->v_B = s->R_WB.transpose() * s->v_WB;
  s->w_WB = s->R_WB * s->w_B;
  for (int k = 0; k < kNumJoints; ++k) {
    s->q[k] = d->qpos[index_.qpos_adr[k]];
    s->qd[k] = d->qvel[index_.dof_adr[k]];
  }
  s->tau = tau_applied_;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    s->p_WF[leg] = Vec3(d->site_xpos + 3 * index_.foot_site[leg]);
    s->contact[leg] = d->sensordata[index_.touch_adr[leg]] > contact_threshold_n_;
  }
}

RawSensors MujocoEngine::Raw() const {
  const mjData* d = data_.get();
  const double* q = d->sensordata + index_.quat_adr;
  const double* gyro = d->sensordata + index_.gyro_adr;
  const double* accel = d->sensordata + index_.accel_adr;
  RawSensors r;
  r.q_WB = Quat(q[0], q[1], q[2], q[3]);
  r.gyro = Vec3(gyro[0], gyro[1], gyro[2]);
  r.accel = Vec3(accel[0], accel[1], accel[2]);
  for (int k = 0; k < kNumJoints; ++k) {
    r.q[k] = d->qpos[index_.qpos_adr[k]];
    r.qd[k] = d->qvel[index_.dof_adr[k]];
  }
  r.tau = tau_applied_;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    r.contact[leg] = d->sensordata[index_.touch_adr[leg]] > contact_threshold_n_;
  }
  return r;
}

Plant MakeMujocoPlant(const mjModel* nominal, const model::RobotDescription& robot, const model::LoadParams& load,
                      const ActuatorParams& actuator, const PlantParams& params, std::uint64_t seed) {
  return Plant(std::make_unique<MujocoEngine>(nominal, robot, load, actuator, params.physics_dt_s,
                                              params.contact_threshold_n),
               robot, load, params, seed);
}

}  // namespace mmc::sim
