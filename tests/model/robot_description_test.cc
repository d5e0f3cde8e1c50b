// The robot description read from an MJCF and a robot YAML: what it finds, and the
// errors for a robot that is not what its YAML says.
#include "model/robot_description.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "model/scene.h"
#include "support/robot.h"
#include "support/test_dir.h"

namespace mmc::model {
namespace {

TEST(RobotDescriptionTest, TheMiniCheetahsFactsComeFromItsFiles) {
  const RobotDescription& r = mmc::support::MiniCheetah().robot;
  EXPECT_NEAR(r.mass_kg, 8.912, 1e-12);
  // MIT's MPC body from the YAML, the whole-body values from the MJCF
  EXPECT_EQ(r.mpc_mass_kg, 9.0);
  EXPECT_EQ(r.mpc_inertia_B, Vec3(0.07, 0.26, 0.242));
  EXPECT_EQ(Vec3(r.StandPose().head<3>()), Vec3(0.0, -0.8, 1.6));
  EXPECT_EQ(r.StandPose().tail<3>(), r.StandPose().head<3>());
  EXPECT_EQ(r.foot_radius_m, 0.015);
  // the hips (first joints) where the MJCF puts the ab/ad joints, sides and ends from them
  EXPECT_LT((r.legs[kFR].root_B() - Vec3(0.19, -0.049, 0.0)).norm(), 1e-12);
  EXPECT_LT((r.legs[kHL].root_B() - Vec3(-0.19, 0.049, 0.0)).norm(), 1e-12);
  EXPECT_EQ(r.side[kFL], 1.0);
  EXPECT_EQ(r.front[kHR], -1.0);
  // symmetric left-right: the COM on the centre line; 9.4 mm below the torso (legs hang)
  EXPECT_LT(std::abs(r.com_stand_B.y()), 1e-12);
  EXPECT_NEAR(r.com_stand_B.z(), -0.0094, 0.001);
}

TEST(RobotDescriptionTest, WholeBodyInertiaMatchesMujocosCompositeInertia) {
  const auto& mc = mmc::support::MiniCheetah();
  const RobotDescription& r = mc.robot;
  // MuJoCo's composite rigid body of the torso's subtree, at the stand pose and level
  DataPtr d = MakeData(mc.model.get());
  for (int k = 0; k < kNumJoints; ++k) d->qpos[r.index.qpos_adr[k]] = r.StandPose()[k];
  mj_forward(mc.model.get(), d.get());
  const mjtNum* c = d->crb + 10 * r.index.body_id;  // about the subtree COM, world axes
  Mat3 I;
  I << c[0], c[3], c[4], c[3], c[1], c[5], c[4], c[5], c[2];
  EXPECT_NEAR(c[9], 8.912, 1e-9);
  EXPECT_LT((I - r.inertia_stand_B).norm(), 1e-9 * I.norm());
  EXPECT_GT(r.inertia_stand_B(1, 1), r.inertia_stand_B(0, 0));  // long body: pitch > roll
}

class BadRobotTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& yaml) {
    const std::string src = LoadRobotParams(DefaultRobotPath()).mjcf;
    std::filesystem::copy_file(src, dir_ / "robot.xml", std::filesystem::copy_options::overwrite_existing);
    std::ofstream(dir_ / "robot.yaml") << "mjcf: robot.xml\n" << yaml;
    return dir_ / "robot.yaml";
  }
  std::string Error(const std::string& yaml) {
    const std::string path = Write(yaml);
    try {
      LoadRobot(path, {});
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  const mmc::testing::TestDir dir_;
};

TEST_F(BadRobotTest, ErrorsNameTheFileAndWhatIsWrong) {
  std::string e = Error("torso_body: trunk\n");
  EXPECT_NE(e.find("robot.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("'trunk'"), std::string::npos) << e;
  e = Error("leg_names: [FR, FL, HR]\n");
  EXPECT_NE(e.find("must list 4 legs"), std::string::npos) << e;
  e = Error("joint_names: [abad, hip, hip]\n");
  EXPECT_NE(e.find("repeats 'hip'"), std::string::npos) << e;
  e = Error("body_height_m: -1\n");
  EXPECT_NE(e.find("body_height_m"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 2]"), std::string::npos) << e;
  e = Error("joint_names: [abad, knee, hip]\n");
  EXPECT_NE(e.find("torso outwards"), std::string::npos) << e;
  EXPECT_EQ(Error("name: fine\n"), "");
}

TEST_F(BadRobotTest, TheLegOrderComesFromTheHips) {
  const LoadedRobot& mc = support::MiniCheetah();
  const LoadedRobot r = LoadRobot(Write("leg_names: [HL, FL, HR, FR]\n"), {});
  EXPECT_EQ(r.robot.params.leg_names, (std::vector<std::string>{"FR", "FL", "HR", "HL"}));
  EXPECT_EQ(r.robot.index.joint_id, mc.robot.index.joint_id);
  EXPECT_EQ(r.robot.index.foot_geom, mc.robot.index.foot_geom);
}

TEST_F(BadRobotTest, TheStandPoseIsComputedWhereTheYamlGivesNone) {
  // the Mini Cheetah without its stand pose and height: the feet under the hips at 0.65
  // of the legs' reach, knees bent as the joint limits and the knee-behind rule choose
  const LoadedRobot r = LoadRobot(Write("name: computed\n"), {});
  EXPECT_NEAR(r.robot.leg_reach_m, 0.209 + 0.195, 1e-3);
  EXPECT_NEAR(r.robot.body_height_m, 0.65 * r.robot.leg_reach_m + r.robot.foot_radius_m, 1e-9);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 q = r.robot.stand_q.segment<3>(3 * leg);
    const Vec3 p = r.robot.legs[leg].FootPosition(q);
    EXPECT_NEAR(p.x(), r.robot.legs[leg].root_B().x(), 1e-6) << leg;
    EXPECT_NEAR(p.z(), r.robot.foot_radius_m - r.robot.body_height_m, 1e-6) << leg;
    EXPECT_NEAR(q[0], 0.0, 1e-6) << leg;
    // the Mini Cheetah's own posture has this sign pattern: hip negative, knee positive
    EXPECT_LT(q[1], 0.0) << leg;
    EXPECT_GT(q[2], 0.5) << leg;
  }
}

}  // namespace
}  // namespace mmc::model
