#include "sim/mujoco_engine.h"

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
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, pp);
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
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, PlantParams{});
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
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, pp);
  EXPECT_DOUBLE_EQ(plant.model()->opt.timestep, 0.0001);
  EXPECT_DOUBLE_EQ(nominal_->opt.timestep, 0.0005);  // the nominal model is untouched
  pp.physics_dt_s = 0.1;
  EXPECT_THROW(MakeMujocoPlant(nominal_, robot_, {}, {}, pp), ConfigError);
}

}  // namespace
}  // namespace mmc::sim

namespace mmc::sim {
namespace {

TEST_F(PlantTest, LoadChangesAtRunTimeAndComesBack) {
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, PlantParams{});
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

// A robot held in the air (2 m up, no contact), its joints driven by `tau` for `steps`
// physics steps; each step's true state and sensor reading.
struct Flight {
  std::vector<RobotState> truth;
  std::vector<SensorData> read;
  std::vector<Vec12> applied;
};
Flight Fly(Plant& plant, int steps, const Vec12& tau) {
  InitialPose pose;
  pose.p_WB_m = {0.0, 0.0, 2.0};
  pose.rpy_rad = {0.1, -0.05, 0.3};
  plant.Reset(pose);
  Flight f;
  for (int i = 0; i < steps; ++i) {
    RobotState s;
    SensorData d;
    plant.ReadState(&s);
    plant.ReadSensors(&d);
    f.truth.push_back(s);
    f.read.push_back(d);
    // a command that changes every step, so that its delay shows
    plant.SetTorqueCommand(tau * std::sin(0.05 * i));
    plant.Step();
    f.applied.push_back(plant.applied_torque());
  }
  return f;
}

class PlantFaultTest : public PlantTest {
 protected:
  const Vec12 tau_ = Vec12::Constant(2.0);
};

TEST_F(PlantFaultTest, ASensorDelayReadsTheStateThatManyStepsAgo) {
  PlantParams p;
  p.sensor_delay_steps = 3;
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, p);
  const Flight f = Fly(plant, 50, tau_);
  for (int i = 3; i < 50; ++i) {
    EXPECT_EQ(f.read[i].q, f.truth[i - 3].q) << i;
    EXPECT_EQ(f.read[i].qd, f.truth[i - 3].qd) << i;
  }
  // the joints move: an undelayed reading would differ
  EXPECT_GT((f.read[49].q - f.truth[49].q).norm(), 1e-4);
}

TEST_F(PlantFaultTest, AnActuationDelayAppliesEachCommandThatManyStepsLate) {
  PlantParams p;
  p.actuation_delay_steps = 4;
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, p);
  Plant prompt = MakeMujocoPlant(nominal_, robot_, {}, {}, PlantParams{});
  const Flight late = Fly(plant, 40, tau_), now = Fly(prompt, 40, tau_);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(late.applied[i], Vec12::Zero()) << i;
  // the motor model's back-EMF differs with the state, so the torques agree within it
  for (int i = 4; i < 40; ++i) EXPECT_LT((late.applied[i] - now.applied[i - 4]).norm(), 0.05) << i;
}

TEST_F(PlantFaultTest, AMountingErrorTurnsWhatTheImuReads) {
  PlantParams p;
  p.imu_mount_rpy_rad = {0.0, 0.05, 0.0};  // pitched 0.05 rad on the torso
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, p);
  const Flight f = Fly(plant, 20, tau_);
  for (int i = 0; i < 20; ++i) {
    const Mat3 R_BI = f.truth[i].R_WB.transpose() * f.read[i].q_WB.toRotationMatrix();
    EXPECT_NEAR(Eigen::AngleAxisd(R_BI).angle(), 0.05, 1e-9) << i;
    EXPECT_NEAR(R_BI(0, 2), std::sin(0.05), 1e-9) << i;  // about the torso's y axis
    // the rate in the IMU's axes
    EXPECT_LT((R_BI * f.read[i].gyro_B - f.truth[i].w_B).norm(), 1e-9) << i;
  }
}

TEST_F(PlantFaultTest, TheGyroBiasAndItsRandomWalkAddToTheRate) {
  PlantParams p;
  p.gyro_bias_rad_s = {0.02, -0.01, 0.0};
  Plant biased = MakeMujocoPlant(nominal_, robot_, {}, {}, p);
  const Flight f = Fly(biased, 20, tau_);
  for (int i = 0; i < 20; ++i) {
    EXPECT_LT((f.read[i].gyro_B - f.truth[i].w_B - Vec3(0.02, -0.01, 0.0)).norm(), 1e-12) << i;
  }
  // a walk of 0.01 rad/s/sqrt(s): after 2 s each axis has drifted by about 0.014 rad/s
  p.gyro_bias_rad_s = {0.0, 0.0, 0.0};
  p.gyro_bias_walk_rad_s_per_sqrt_s = 0.01;
  Plant walking = MakeMujocoPlant(nominal_, robot_, {}, {}, p, 7);
  const Flight w = Fly(walking, 4000, Vec12::Zero());
  const Vec3 drift = w.read.back().gyro_B - w.truth.back().w_B;
  const double rms = std::sqrt(drift.squaredNorm() / 3.0);
  EXPECT_GT(rms, 0.3 * 0.01 * std::sqrt(2.0)) << drift.transpose();
  EXPECT_LT(rms, 3.0 * 0.01 * std::sqrt(2.0)) << drift.transpose();
  // it moves slowly: a tenth of a second later it is nearly where it was
  const Vec3 before = w.read[3800].gyro_B - w.truth[3800].w_B;
  EXPECT_LT((drift - before).norm(), 0.5 * drift.norm() + 0.005);
}

TEST_F(PlantFaultTest, EncodersReadWholeCounts) {
  PlantParams p;
  p.encoder_counts_per_rev = 4096.0;
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, p);
  const Flight f = Fly(plant, 50, tau_);
  const double count = 2.0 * M_PI / 4096.0;
  double largest_error = 0.0;
  for (int i = 0; i < 50; ++i) {
    for (int k = 0; k < kNumJoints; ++k) {
      const double n = f.read[i].q[k] / count;
      EXPECT_NEAR(n, std::round(n), 1e-6) << i << " " << k;
      largest_error = std::max(largest_error, std::abs(f.read[i].q[k] - f.truth[i].q[k]));
    }
  }
  EXPECT_LE(largest_error, 0.5 * count + 1e-12);
  EXPECT_GT(largest_error, 0.25 * count);  // a real quantisation, not the exact angle
}

TEST_F(PlantFaultTest, AWeakMotorDeliversItsFractionFromItsTime) {
  PlantParams p;
  p.motor_faults = {MotorFault{5, 0.4, 0.01}};  // FL knee, from 20 steps on
  Plant weak = MakeMujocoPlant(nominal_, robot_, {}, {}, p);
  Plant healthy = MakeMujocoPlant(nominal_, robot_, {}, {}, PlantParams{});
  const Flight w = Fly(weak, 40, tau_), h = Fly(healthy, 40, tau_);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(w.applied[i], h.applied[i]) << i;
  for (int i = 25; i < 40; ++i) {
    // within what the motor model's back-EMF makes of the states' difference
    EXPECT_NEAR(w.applied[i][5], 0.4 * h.applied[i][5], 0.05) << i;
    EXPECT_NEAR(w.applied[i][4], h.applied[i][4], 0.05) << i;  // the others as they were
  }
}

TEST_F(PlantFaultTest, APushChangesTheTorsosMomentumByItsImpulse) {
  Plant plant = MakeMujocoPlant(nominal_, robot_, {}, {}, PlantParams{});
  InitialPose pose;
  pose.p_WB_m = {0.0, 0.0, 2.0};
  plant.Reset(pose);
  plant.SetPush(Vec3(0.0, 30.0, 0.0));
  for (int i = 0; i < 200; ++i) plant.Step();  // 0.1 s
  plant.SetPush(Vec3::Zero());
  for (int i = 0; i < 100; ++i) plant.Step();
  // in the air, the whole robot's momentum gains the impulse: 3 N s over 8.9 kg
  mjData* d = plant.data_for_rendering();
  mj_subtreeVel(plant.model(), d);
  const double vy = d->subtree_linvel[3 * robot_.index.body_id + 1];
  EXPECT_NEAR(vy, 3.0 / robot_.mass_kg, 0.01 * 3.0 / robot_.mass_kg);
}

}  // namespace
}  // namespace mmc::sim
