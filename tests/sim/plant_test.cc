#include "sim/plant.h"

#include <gtest/gtest.h>

#include "model/load.h"
#include "model/scene.h"
#include "support/mini_cheetah_fk.h"
#include "support/robot.h"

namespace mmc::sim {
namespace {

class PlantTest : public testing::Test {
 protected:
  const mjModel* nominal_ = mmc::support::MiniCheetah().model.get();
  const model::RobotDescription& robot_ = mmc::support::MiniCheetah().robot;
};

TEST_F(PlantTest, StateIsConsistentAcrossFrames) {
  PlantParams pp;
  Plant plant(nominal_, robot_, {}, {}, pp);
  InitialPose pose;
  pose.p_WB_m = {0.3, -0.2, 0.6};
  pose.rpy_rad = {0.1, -0.2, 0.7};
  plant.Reset(pose);
  for (int i = 0; i < 200; ++i) plant.Step();  // falling and tumbling a little
  RobotState s;
  plant.ReadState(&s);
  EXPECT_NEAR(s.time_s, 0.1, 1e-9);
  EXPECT_LT((s.R_WB * s.v_B - s.v_WB).norm(), 1e-12);
  EXPECT_LT((s.R_WB * s.w_B - s.w_WB).norm(), 1e-12);
  // free fall for 0.1 s from rest
  EXPECT_NEAR(s.v_WB.z(), -9.81 * 0.1, 0.02);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 expected = s.p_WB + s.R_WB * mmc::support::FootPositionInBody(leg, s.q.segment<3>(3 * leg));
    EXPECT_LT((s.p_WF[leg] - expected).norm(), 1e-9);
    EXPECT_FALSE(s.contact[leg]);
  }
}

TEST_F(PlantTest, FeetReportContactWhenStanding) {
  Plant plant(nominal_, robot_, {}, {}, PlantParams{});
  InitialPose pose;
  pose.p_WB_m = {0, 0, 0.31};
  plant.Reset(pose);
  RobotState s;
  Vec12 tau;
  for (int i = 0; i < 600; ++i) {
    plant.ReadState(&s);
    for (int k = 0; k < kNumJoints; ++k) tau[k] = 80 * (robot_.StandPose()[k] - s.q[k]) - s.qd[k];
    plant.SetTorqueCommand(tau);
    plant.Step();
  }
  plant.ReadState(&s);
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_TRUE(s.contact[leg]) << leg;
  // standing still, the motors are far from their limits: the plant applied the command
  EXPECT_LT(tau.cwiseAbs().maxCoeff(), 17.0);
  EXPECT_LT((plant.applied_torque() - tau).norm(), 1e-9);
  // and the state reports what MuJoCo's motors applied
  for (int k = 0; k < kNumJoints; ++k) {
    EXPECT_EQ(s.tau[k], plant.data()->actuator_force[robot_.index.actuator_id[k]]) << k;
  }
}

TEST_F(PlantTest, PhysicsStepIsConfigurable) {
  PlantParams pp;
  pp.physics_dt_s = 0.0001;
  Plant plant(nominal_, robot_, {}, {}, pp);
  EXPECT_DOUBLE_EQ(plant.model()->opt.timestep, 0.0001);
  EXPECT_DOUBLE_EQ(nominal_->opt.timestep, 0.0005);  // the nominal model is untouched
  pp.physics_dt_s = 0.1;
  EXPECT_THROW(Plant(nominal_, robot_, {}, {}, pp), ConfigError);
}

}  // namespace
}  // namespace mmc::sim

namespace mmc::sim {
namespace {

TEST_F(PlantTest, LoadChangesAtRunTimeAndComesBack) {
  Plant plant(nominal_, robot_, {}, {}, PlantParams{});
  const model::RobotIndex& idx = plant.index();
  for (int i = 0; i < 100; ++i) plant.Step();
  const double z = plant.data()->qpos[2];
  model::LoadParams load;
  load.front_leg_mass_scale = 2.0;
  load.payload_kg = 1.0;
  plant.SetLoad(load);
  EXPECT_NEAR(model::LegLinkMass(plant.model(), idx, kFL), 2.476, 1e-12);
  EXPECT_NEAR(model::TotalMass(plant.model()), 8.912 + 1.238 * 2 + 1.0, 1e-12);
  EXPECT_EQ(plant.data()->qpos[2], z);  // the state is kept
  plant.SetLoad(model::LoadParams{});
  EXPECT_NEAR(model::TotalMass(plant.model()), 8.912, 1e-12);
  for (int b = 0; b < nominal_->nbody; ++b) {
    EXPECT_EQ(plant.model()->body_mass[b], nominal_->body_mass[b]);
    EXPECT_EQ(plant.model()->body_ipos[3 * b], nominal_->body_ipos[3 * b]);
  }
  EXPECT_NEAR(model::TotalMass(nominal_), 8.912, 1e-12);  // never touched
}

}  // namespace
}  // namespace mmc::sim
