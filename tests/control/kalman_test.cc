// The linear Kalman filter: one step against known answers, and against the simulated
// robot standing still, where started with a wrong velocity and height it converges to
// the truth from the IMU and the leg kinematics. (Its horizontal position is relative to
// the feet it carries, so only the height, through the flat-ground measurement, and the
// velocity are observable.)
#include "control/estimator/kalman.h"

#include <gtest/gtest.h>

#include "sim/mujoco_engine.h"
#include "support/robot.h"

namespace mmc::control {
namespace {

// One filter step from a known state, moving at v_WB with the IMU reading a_W, and the
// sensors a robot would give if the prediction were exact: each foot where the filter
// holds it, seen through the leg kinematics of the body turned by yaw 0.5.
struct OneStep {
  static constexpr double kDt = 0.002;
  RobotState start;
  SensorData sensors;
  Vec3 p_next, v_next;  // the prediction: p + v dt, v + a_W dt

  OneStep() {
    const model::RobotDescription& robot = support::MiniCheetah().robot;
    const Vec3 a_W(1.0, -0.5, 0.3);
    start.p_WB = Vec3(0.1, -0.2, 0.3);
    start.v_WB = Vec3(0.5, 0.2, -0.1);
    p_next = start.p_WB + start.v_WB * kDt;
    v_next = start.v_WB + a_W * kDt;
    const Mat3 R(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));
    sensors.q_WB = Quat(R);
    sensors.accel_B = R.transpose() * (a_W + Vec3(0, 0, kGravity));  // specific force
    const Vec3 q_stand = robot.StandPose().head<3>();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Vec3 p_BF;
      Mat3 J;
      robot.legs[leg].FootPositionAndJacobian(q_stand, &p_BF, &J);
      sensors.q.segment<3>(3 * leg) = q_stand;
      // a planted foot: the body's velocity is -R J qd
      sensors.qd.segment<3>(3 * leg) = -J.inverse() * R.transpose() * v_next;
      sensors.contact[leg] = true;
      start.p_WF[leg] = p_next + R * p_BF;  // held through the step
    }
  }
  RobotState Run(const std::array<bool, kNumLegs>& stance) const {
    KalmanEstimator kf(KalmanParams{}, support::MiniCheetah().robot);
    kf.Reset(start);
    RobotState out;
    kf.Update(sensors, stance, kDt, &out);
    return out;
  }
};

TEST(KalmanTest, MeasurementsThatAgreeWithThePredictionLeaveIt) {
  const OneStep step;
  const RobotState out = step.Run({true, true, true, true});
  EXPECT_LT((out.p_WB - step.p_next).norm(), 1e-12);
  EXPECT_LT((out.v_WB - step.v_next).norm(), 1e-12);
}

TEST(KalmanTest, AKinematicMeasurementPullsThePositionByItsWeight) {
  // every foot's kinematics say the body is 1 cm higher than the feet it holds
  OneStep step;
  for (int leg = 0; leg < kNumLegs; ++leg) step.start.p_WF[leg].z() += 0.01;
  const RobotState out = step.Run({true, true, true, true});
  const double dz = out.p_WB.z() - step.p_next.z();
  // the body takes most of it (measured 8.8 mm): the flat-ground measurement holds the
  // feet down as firmly as their prior does
  EXPECT_GT(dz, 0.006);
  EXPECT_LT(dz, 0.0098);
  EXPECT_LT((out.p_WB - step.p_next).head<2>().norm(), 1e-9);
}

// A foot that is not both scheduled in stance and sensing the ground is not trusted: its
// measurements, here saying the body is 5 cm off and moving at 1 m/s, barely move the
// estimate; trusted, they do.
TEST(KalmanTest, AnUntrustedFootsMeasurementsAreIgnored) {
  OneStep step;
  step.sensors.q[3 * kFR + 1] += 0.3;       // FR's hip: its kinematics are off by centimetres
  step.sensors.qd.segment<3>(3 * kFR) *= 50;  // and its rate says the body slides
  const RobotState trusted = step.Run({true, true, true, true});
  EXPECT_GT((trusted.p_WB - step.p_next).norm(), 1e-3);
  EXPECT_GT((trusted.v_WB - step.v_next).norm(), 1e-2);
  const RobotState in_swing = step.Run({false, true, true, true});
  EXPECT_LT((in_swing.p_WB - step.p_next).norm(), 1e-6);
  EXPECT_LT((in_swing.v_WB - step.v_next).norm(), 1e-5);
  step.sensors.contact[kFR] = false;  // scheduled in stance, but not touching
  const RobotState no_contact = step.Run({true, true, true, true});
  EXPECT_LT((no_contact.p_WB - step.p_next).norm(), 1e-6);
  EXPECT_LT((no_contact.v_WB - step.v_next).norm(), 1e-5);
}

TEST(KalmanTest, ConvergesToTheTruthFromAWrongStart) {
  const support::LoadedRobot& mc = support::MiniCheetah();
  sim::PlantParams pp;
  pp.gyro_noise_rad_s = 0.01;
  pp.accel_noise_mps2 = 0.1;
  sim::Plant plant = sim::MakeMujocoPlant(mc.model.get(), mc.robot, {}, {}, pp, 7);
  sim::InitialPose pose;
  pose.p_WB_m = {0.3, -0.2, 0.31};
  plant.Reset(pose);
  RobotState truth, estimate;
  plant.ReadState(&truth);
  RobotState wrong = truth;
  wrong.p_WB.z() += 0.03;
  wrong.v_WB = Vec3(0.2, 0.0, -0.1);
  KalmanEstimator kf(KalmanParams{}, mc.robot);
  kf.Reset(wrong);
  SensorData sensors;
  const Vec3 q_stand = mc.robot.StandPose().head<3>();
  double err_p = 0, err_v = 0, err_feet = 0;
  for (int i = 0; i < 4000; ++i) {  // 2 s
    Vec12 tau;
    for (int k = 0; k < kNumJoints; ++k) tau[k] = 80.0 * (q_stand[k % 3] - truth.q[k]) - truth.qd[k];
    plant.SetTorqueCommand(tau);
    plant.Step();
    plant.ReadState(&truth);
    plant.ReadSensors(&sensors);
    kf.Update(sensors, {true, true, true, true}, pp.physics_dt_s, &estimate);
    if (i >= 2000) {
      err_p = std::max(err_p, (estimate.p_WB - truth.p_WB).norm());
      err_v = std::max(err_v, (estimate.v_WB - truth.v_WB).norm());
      for (int leg = 0; leg < kNumLegs; ++leg) {
        err_feet = std::max(err_feet, (estimate.p_WF[leg] - truth.p_WF[leg]).norm());
      }
    }
  }
  // over the second second, from 3 cm and 22 cm/s off (measured 1.6 cm and 4.6 mm/s: the
  // height converges slowly, at the flat-ground measurement's 1 cm standard deviation)
  EXPECT_LT(err_p, 0.025);
  EXPECT_LT(err_v, 0.014);
  EXPECT_LT(err_feet, 0.025);
}

}  // namespace
}  // namespace mmc::control
