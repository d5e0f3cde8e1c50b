// The linear Kalman filter against the simulated robot standing still: started with a
// wrong velocity and height, it converges to the truth from the IMU and the leg
// kinematics. (Its horizontal position is relative to the feet it carries, so only the
// height, through the flat-ground measurement, and the velocity are observable.)
#include "control/estimator/kalman.h"

#include <gtest/gtest.h>

#include "sim/plant.h"
#include "support/robot.h"

namespace mmc::control {
namespace {

TEST(KalmanTest, ConvergesToTheTruthFromAWrongStart) {
  const support::LoadedRobot& mc = support::MiniCheetah();
  sim::PlantParams pp;
  pp.gyro_noise_rad_s = 0.01;
  pp.accel_noise_mps2 = 0.1;
  sim::Plant plant(mc.model.get(), mc.robot, {}, {}, pp, 7);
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
  const Vec3 q_stand = mc.robot.StandPose();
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
