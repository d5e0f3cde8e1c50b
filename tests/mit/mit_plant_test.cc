// MIT's simulator dynamics as a plant (plants/mit, mit/mit_engine.h), stepped without a
// controller and under a joint PD: its conventions against the robot description's, its
// masses and loads, its IMU, its ground and a push.
#include <gtest/gtest.h>

#include <cmath>

#include "mit/mit_engine.h"
#include "model/load.h"
#include "sim/plant.h"
#include "support/robot.h"

namespace mmc {
namespace {

class MitPlantTest : public testing::Test {
 protected:
  sim::Plant Make(const model::LoadParams& load = {}, const model::TerrainParams& terrain = {},
                  mit::MitPlantParams p = QuietImu()) {
    mit::MitEngineSetup s;
    s.source = "test";
    s.nominal = robot_.model.get();
    s.robot = &robot_.robot;
    s.load = &load;
    s.terrain = &terrain;
    return sim::Plant(mit::MakeMitEngine(p, s), robot_.robot, load, sim::PlantParams{});
  }
  static mit::MitPlantParams QuietImu() {
    mit::MitPlantParams p;
    p.imu_gyro_noise_rad_s = p.imu_accel_noise_mps2 = p.imu_quat_noise_rad = 0.0;
    return p;
  }
  // Joint PD to the stand pose, with the weight shared by the four legs.
  Vec12 StandTorque(const RobotState& s) const {
    const Vec12 q0 = robot_.robot.StandPose();
    return 60.0 * (q0 - s.q) - 1.5 * s.qd;
  }
  const support::LoadedRobot& robot_ = support::MiniCheetah();
};

TEST_F(MitPlantTest, ItsFeetAreWhereTheDescriptionPutsThem) {
  sim::Plant plant = Make();
  sim::InitialPose pose;
  pose.p_WB_m = {0.2, -0.1, 0.5};
  pose.rpy_rad = {0.1, -0.2, 0.3};
  plant.Reset(pose);
  RobotState s;
  plant.ReadState(&s);
  EXPECT_NEAR((s.p_WB - Vec3(0.2, -0.1, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((s.rpy - Vec3(0.1, -0.2, 0.3)).norm(), 0.0, 1e-9);
  double worst = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 p_BF;
    Mat3 J;
    robot_.robot.legs[leg].FootPositionAndJacobian(s.q.segment<3>(3 * leg), &p_BF, &J);
    worst = std::max(worst, (s.p_WF[leg] - (s.p_WB + s.R_WB * p_BF)).norm());
  }
  // measured: below 1e-12 m; the MJCF is MIT's geometry, and a joint with the wrong sign
  // puts its foot centimetres away
  RecordProperty("foot_offset_um", std::to_string(worst * 1e6));
  EXPECT_LT(worst, 1e-9);
}

TEST_F(MitPlantTest, ItsMassIsTheMjcfsAndALoadAddsToIt) {
  model::LoadParams load;
  load.front_leg_mass_scale = 2.0;
  sim::Plant plant = Make(load);
  // dropped from rest: the torso's acceleration is g, whatever the masses
  sim::InitialPose pose;
  pose.p_WB_m = {0, 0, 1.0};
  plant.Reset(pose);
  for (int i = 0; i < 200; ++i) plant.Step();
  RobotState s;
  plant.ReadState(&s);
  EXPECT_NEAR(s.v_WB.z(), -9.81 * 0.1, 0.01);
  EXPECT_NEAR(model::TotalMass(plant.model()), 8.912 + 2 * 1.238, 1e-9);
}

TEST_F(MitPlantTest, StandsOnItsGroundUnderAJointPd) {
  sim::Plant plant = Make();
  sim::InitialPose pose;
  plant.Reset(pose);
  RobotState s;
  SensorData sensors;
  double accel_z = 0.0;  // the mean over the last second: the impulse contact jitters
  for (int i = 0; i < 4000; ++i) {  // 2 s
    plant.ReadState(&s);
    plant.SetTorqueCommand(StandTorque(s));
    plant.Step();
    plant.ReadSensors(&sensors);
    if (i >= 2000) accel_z += sensors.accel_B.z() / 2000;
  }
  plant.ReadState(&s);
  RecordProperty("height_m", std::to_string(s.p_WB.z()));
  EXPECT_NEAR(s.p_WB.z(), 0.274, 0.01);  // measured 0.2738 m
  EXPECT_LT(s.v_WB.norm(), 0.01);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_TRUE(s.contact[leg]) << leg;
  // the ground carries the weight; the IMU reads +g up and the torso's orientation
  EXPECT_NEAR(plant.ground_force_W().z(), 8.912 * 9.81, 3.0);
  EXPECT_NEAR(accel_z, 9.81, 0.05);
  EXPECT_LT(sensors.q_WB.angularDistance(s.q_WB), 1e-6);
}

TEST_F(MitPlantTest, ItsSlopesAreWhereTheTerrainProfilePutsThem) {
  model::TerrainParams terrain;
  terrain.type = model::TerrainType::kSlopes;
  const model::TerrainProfile profile(terrain);
  sim::Plant plant = Make({}, terrain);
  // half way up the first slope, nose up with it
  sim::InitialPose pose;
  const double x = terrain.run_in_m + 0.5 * terrain.slope_length_m;
  pose.p_WB_m = {x, 0.0, profile.Height(x) + 0.32};
  pose.rpy_rad = {0.0, -terrain.slope_deg * M_PI / 180.0, 0.0};
  plant.Reset(pose);
  RobotState s;
  for (int i = 0; i < 4000; ++i) {  // 2 s
    plant.ReadState(&s);
    plant.SetTorqueCommand(StandTorque(s));
    plant.Step();
  }
  plant.ReadState(&s);
  double worst = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(s.contact[leg]) << leg;
    worst = std::max(worst, std::abs(s.p_WF[leg].z() - profile.Height(s.p_WF[leg].x())));
  }
  RecordProperty("foot_above_ground_um", std::to_string(worst * 1e6));
  EXPECT_LT(worst, 1e-4);  // measured 22 um
  EXPECT_LT(s.v_WB.norm(), 0.01);  // held by friction, not sliding down
}

}  // namespace
}  // namespace mmc
