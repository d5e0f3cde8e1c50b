// The attitude motor map as a compensator: its inputs in degrees, its on/off switching,
// the mirror projections, the clamp of what it applies, and its roll-and-pitch layouts.
#include "compensators/motor_map/attitude_motor_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "control/gait/gait.h"
#include "support/test_dir.h"

namespace mmc::compensators {
using control::GaitPhase;
using control::GaitScheduler;
using control::GaitType;
using control::NamedGait;
namespace {

AttitudeMotorMapParams Deployed() {
  AttitudeMotorMapParams p;
  p.mode = MapMode::kDeploy;
  p.map.rows = p.map.cols = 3;
  p.map.epochs = 1;
  return p;
}

// Every neuron of the map outputs `out`.
void FillOutputs(AttitudeMotorMap* mm, const Eigen::VectorXd& out) {
  auto& map = mm->map();
  for (int i = 0; i < map.size(); ++i) map.SetNeuron(i, map.input_weights().row(i).transpose(), out);
}

Eigen::VectorXd Pattern() {
  Eigen::VectorXd o(12);
  o << 10, 3, 20, /*FL*/ 6, 5, 40, /*HR*/ -2, 0, 8, /*HL*/ 4, -4, 2;
  return o;
}

TEST(AttitudeMotorMapTest, MirroringAppliesTheMirrorImagesOfTheMeanLeftRightForce) {
  AttitudeMotorMap mm(Deployed());
  FillOutputs(&mm, Pattern());
  CompensatorOutput out;
  mm.Update(RobotState{}, {}, &out);
  EXPECT_EQ(out.f_B[kFL], Vec3(8.0, 1.0, 30.0));   // x and z averaged, y half the difference
  EXPECT_EQ(out.f_B[kFR], Vec3(8.0, -1.0, 30.0));  // its mirror image in y
  EXPECT_EQ(out.f_B[kHL], Vec3(1.0, -2.0, 5.0));
  EXPECT_EQ(out.f_B[kHR], Vec3(1.0, 2.0, 5.0));
  EXPECT_EQ(out.rpy_ref_offset, Vec3::Zero());
}

TEST(AttitudeMotorMapTest, WithoutMirroringTheClampLimitsEveryComponent) {
  AttitudeMotorMapParams p = Deployed();
  p.mirror_symmetric = false;
  p.max_force_n = 15.0;
  AttitudeMotorMap mm(p);
  FillOutputs(&mm, Pattern());
  CompensatorOutput out;
  mm.Update(RobotState{}, {}, &out);
  EXPECT_EQ(out.f_B[kFR], Vec3(10.0, 3.0, 15.0));
  EXPECT_EQ(out.f_B[kFL], Vec3(6.0, 5.0, 15.0));
  EXPECT_EQ(out.f_B[kHR], Vec3(-2.0, 0.0, 8.0));
}

TEST(AttitudeMotorMapTest, TheClampLimitsTheMirroredForceNotTheStoredOnes) {
  AttitudeMotorMapParams p = Deployed();
  p.max_force_n = 60.0;
  AttitudeMotorMap mm(p);
  Eigen::VectorXd o = Eigen::VectorXd::Zero(12);
  o[2] = -34.0;   // FR f_z: stored left and right weights that wandered apart
  o[5] = 90.0;    // FL f_z
  o[8] = 100.0;   // HR f_z
  o[11] = 40.0;   // HL f_z
  FillOutputs(&mm, o);
  CompensatorOutput out;
  mm.Update(RobotState{}, {}, &out);
  // the mean of the stored pair, within the clamp; clamping first would give 13 and 50
  EXPECT_EQ(out.f_B[kFR].z(), 28.0);
  EXPECT_EQ(out.f_B[kFL].z(), 28.0);
  EXPECT_EQ(out.f_B[kHR].z(), 60.0);  // the mean, 70, clamped
  EXPECT_EQ(out.f_B[kHL].z(), 60.0);
}

TEST(AttitudeMotorMapTest, TogglesSwitchItOffAndOn) {
  AttitudeMotorMapParams p = Deployed();
  p.toggle_times_s = {1.0, 2.0};
  AttitudeMotorMap mm(p);
  FillOutputs(&mm, Pattern());
  CompensatorOutput out;
  RobotState s;
  const double expect_fz[] = {30.0, 0.0, 30.0};
  for (int k = 0; k < 3; ++k) {
    s.time_s = 0.5 + k;
    mm.Update(s, {}, &out);
    EXPECT_EQ(out.f_B[kFL].z(), expect_fz[k]) << s.time_s;
  }
  mm.SetEnabled(false);  // the viewer's key overrides the schedule
  s.time_s = 3.0;
  mm.Update(s, {}, &out);
  EXPECT_EQ(out.f_B[kFL].z(), 0.0);
}

TEST(AttitudeMotorMapTest, ItsRewardIsInDegrees) {
  AttitudeMotorMap mm(Deployed());
  RobotState s;
  s.rpy.y() = 1.0 / kDegPerRad;  // 1 deg nose-down, no rate
  CompensatorOutput out;
  mm.Update(s, {}, &out);
  EXPECT_NEAR(mm.last_reward(), -1.0, 1e-12);  // in radians it would be -3e-4
  s.rpy.y() = 0.0;
  s.w_B.y() = 10.0 / kDegPerRad;  // 10 deg/s: beta edot^2 = 0.1
  mm.Update(s, {}, &out);
  EXPECT_NEAR(mm.last_reward(), -0.1, 1e-12);
}

TEST(AttitudeMotorMapTest, ItsPeriodIsTheModesRate) {
  AttitudeMotorMapParams p = Deployed();
  EXPECT_EQ(AttitudeMotorMap(p).period_s(), 0.0001);
  p.mode = MapMode::kLearn;
  EXPECT_EQ(AttitudeMotorMap(p).period_s(), 0.01);
  p.map.n_out = 8;
  EXPECT_THROW(AttitudeMotorMap{p}, ConfigError);
}

AttitudeMotorMapParams RollPitch(MapStructure structure) {
  AttitudeMotorMapParams p = Deployed();
  p.axes = MapAxes::kRollPitch;
  p.structure = structure;
  p.mirror_symmetric = structure == MapStructure::kSplit;
  return p;
}

TEST(AttitudeMotorMapTest, TheGuardHoldsTheMapOffAndALearningMapStartsAgain) {
  AttitudeMotorMapParams p = Deployed();
  p.mode = MapMode::kLearn;
  p.guard_deg = 10.0;
  p.guard_hold_s = 1.0;
  AttitudeMotorMap mm(p);
  const Eigen::MatrixXd initial = mm.map().output_weights();
  FillOutputs(&mm, Pattern());  // as if it had learned
  CompensatorOutput out;
  RobotState s;
  auto f_z = [&](double t_s, double roll_deg, double pitch_deg) {
    s.time_s = t_s;
    s.rpy = Vec3(roll_deg, pitch_deg, 0.0) / kDegPerRad;
    mm.Update(s, {}, &out);
    return out.f_B[kFL].z();
  };
  EXPECT_NE(f_z(0.5, 0.0, 9.9), 0.0) << "within the guard it acts";
  EXPECT_EQ(mm.guard_trips(), 0);
  EXPECT_EQ(f_z(1.0, -10.5, 0.0), 0.0) << "roll passes it";
  EXPECT_EQ(mm.guard_trips(), 1);
  EXPECT_EQ(mm.first_trip_s(), 1.0);
  EXPECT_EQ(mm.map().output_weights(), initial) << "what it learned is dropped";
  EXPECT_STREQ(mm.state_at(1.5), "tripped");
  EXPECT_EQ(f_z(1.99, 0.0, 0.0), 0.0) << "held off for guard_hold_s, level or not";
  EXPECT_NE(f_z(2.0, 0.0, 0.0), 0.0) << "then it learns again";
  EXPECT_EQ(f_z(2.5, 0.0, -11.0), 0.0) << "pitch passes it";
  EXPECT_EQ(mm.guard_trips(), 2);
  EXPECT_EQ(mm.last_trip_s(), 2.5);

  p.mode = MapMode::kDeploy;
  AttitudeMotorMap deployed(p);
  FillOutputs(&deployed, Pattern());
  s.rpy = Vec3(0.0, 12.0, 0.0) / kDegPerRad;
  s.time_s = 0.0;
  deployed.Update(s, {}, &out);
  EXPECT_EQ(out.f_B[kFL].z(), 0.0);
  s.rpy.setZero();
  s.time_s = 1.0;
  deployed.Update(s, {}, &out);
  EXPECT_EQ(out.f_B[kFL].z(), 30.0) << "a deployed map comes back as it was";
}

TEST(AttitudeMotorMapTest, ExcursionsMoveTheReferenceWhileItLearnsAndOnlyThen) {
  AttitudeMotorMapParams p = RollPitch(MapStructure::kSplit);
  p.mode = MapMode::kNeverEnding;
  p.excursion_deg = 3.0;
  p.excursion_hold_s = 1.0;
  p.excursion_until_s = 6.0;
  AttitudeMotorMap mm(p);
  RobotState s;  // level: the map's error is minus its reference
  CompensatorOutput out;
  auto error_at = [&](double t_s, int k) {
    s.time_s = t_s;
    mm.Update(s, {}, &out);
    return mm.input(k)[0];
  };
  std::vector<double> pitch;
  for (int hold = 0; hold < 6; ++hold) {
    const double e = error_at(hold + 0.1, 0);
    EXPECT_LE(std::abs(e), 3.0);
    EXPECT_EQ(error_at(hold + 0.9, 0), e) << "held for the whole second";
    EXPECT_NE(error_at(hold + 0.5, 1), e) << "roll draws its own";
    pitch.push_back(e);
  }
  // six draws within +-3 deg spread over it, not one value
  EXPECT_GT(*std::max_element(pitch.begin(), pitch.end()) - *std::min_element(pitch.begin(), pitch.end()), 1.0);
  EXPECT_EQ(error_at(6.0, 0), 0.0) << "none from excursion_until_s";
  EXPECT_EQ(error_at(6.0, 1), 0.0);
  p.mode = MapMode::kDeploy;
  AttitudeMotorMap deployed(p);
  s.time_s = 2.5;
  deployed.Update(s, {}, &out);
  EXPECT_EQ(deployed.input(0)[0], 0.0) << "a deployed map holds the reference it is given";
}

TEST(AttitudeMotorMapTest, TheSplitRollMapActsInTheAntisymmetricHalf) {
  AttitudeMotorMap mm(RollPitch(MapStructure::kSplit));
  ASSERT_EQ(mm.num_maps(), 2);
  const LegVectors f = mm.Applied(Pattern(), 1);
  // d = P (O_L - M O_R) / 2 on the left, -M d on the right: no opposite fore-aft forces
  EXPECT_EQ(f[kFL], Vec3(0.0, 4.0, 10.0));
  EXPECT_EQ(f[kFR], Vec3(0.0, 4.0, -10.0));
  EXPECT_EQ(f[kHL], Vec3(0.0, -2.0, -3.0));
  EXPECT_EQ(f[kHR], Vec3(0.0, -2.0, 3.0));
  // the two halves add up to the output but for its opposite fore-aft part (the yaw)
  const LegVectors sym = mm.Applied(Pattern(), 0);
  const Vec3 yaw_front(-2.0, 0.0, 0.0), yaw_rear(3.0, 0.0, 0.0);
  EXPECT_EQ(sym[kFL] + f[kFL] + yaw_front, Pattern().segment<3>(3 * kFL));
  EXPECT_EQ(sym[kFR] + f[kFR] - yaw_front, Pattern().segment<3>(3 * kFR));
  EXPECT_EQ(sym[kHL] + f[kHL] + yaw_rear, Pattern().segment<3>(3 * kHL));
  EXPECT_EQ(sym[kHR] + f[kHR] - yaw_rear, Pattern().segment<3>(3 * kHR));
}

TEST(AttitudeMotorMapTest, SplitMapsLearnEachFromItsOwnAxis) {
  AttitudeMotorMapParams p = RollPitch(MapStructure::kSplit);
  p.mode = MapMode::kLearn;
  AttitudeMotorMap mm(p);
  RobotState s;
  s.rpy = Vec3(-2.0, 1.0, 0.0) / kDegPerRad;  // roll -2 deg, pitch 1 deg
  s.w_B = Vec3(0.0, 10.0, 0.0) / kDegPerRad;
  CompensatorOutput out;
  mm.Update(s, {}, &out);
  EXPECT_EQ(mm.input(0), Eigen::Vector2d(1.0, 10.0));
  EXPECT_EQ(mm.input(1), Eigen::Vector2d(-2.0, 0.0));
  EXPECT_NEAR(mm.last_reward(), -1.0 - 0.1 / 2.0 - 4.0, 1e-12);
  // seeded one apart: the two maps explore differently
  EXPECT_NE(mm.map(0).input_weights(), mm.map(1).input_weights());
}

TEST(AttitudeMotorMapTest, ThePhaseCreditBinsTheGaitsCyclePhase) {
  AttitudeMotorMapParams p;
  p.mode = MapMode::kLearn;
  p.map.rows = p.map.cols = 3;
  p.map.phase_bins = 4;
  p.map.phase_rate = 1.0;  // each bin holds its last DeltaR
  AttitudeMotorMap mm(p);
  const GaitScheduler trot(NamedGait(GaitType::kTrot));
  RobotState s;
  CompensatorOutput out;
  // pitch 1, 2, 3 deg at cycle phases 0.1, 0.6, 0.85: the changes land in bins 0 and 2
  for (const auto& [t, pitch_deg] : {std::pair{0.026, 1.0}, {0.156, 2.0}, {0.221, 3.0}}) {
    CompensatorContext context;
    context.cycle_phase = trot.PhaseAt(t).CyclePhase();
    s.rpy.y() = pitch_deg / kDegPerRad;
    mm.Update(s, context, &out);
  }
  EXPECT_EQ(mm.map().phase_means(), Eigen::Vector4d(-3.0, 0.0, -5.0, 0.0));
}

TEST(AttitudeMotorMapTest, TheJointMapSeesFourInputsAndAllTwelveOutputs) {
  AttitudeMotorMap mm(RollPitch(MapStructure::kJoint));
  ASSERT_EQ(mm.num_maps(), 1);
  EXPECT_EQ(mm.map().params().n_in, 4);
  EXPECT_EQ(mm.map().params().n_out, 12);
  EXPECT_EQ(mm.map().params().input_scale, (std::vector<double>{1, 10, 1, 10}));
  FillOutputs(&mm, Pattern());
  RobotState s;
  s.rpy.x() = 3.0 / kDegPerRad;
  CompensatorOutput out;
  mm.Update(s, {}, &out);
  EXPECT_EQ(mm.input(), Eigen::Vector4d(0.0, 0.0, 3.0, 0.0));
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(out.f_B[leg], Pattern().segment<3>(3 * leg));
  EXPECT_NEAR(mm.last_reward(), -9.0, 1e-12);
}

// The body pitched 10 deg nose-down over feet 0.2 m fore and aft of its origin and 0.1 m
// to each side, 0.3 m below it, in B.
RobotState PitchedOverARectangle() {
  RobotState s;
  s.rpy.y() = 10.0 / kDegPerRad;
  s.R_WB = Eigen::AngleAxisd(s.rpy.y(), Vec3::UnitY()).toRotationMatrix();
  s.p_WB = Vec3(1.0, 2.0, 0.3);
  const std::array<Vec3, kNumLegs> p_BF = {Vec3(0.2, -0.1, -0.3), Vec3(0.2, 0.1, -0.3),
                                          Vec3(-0.2, -0.1, -0.3), Vec3(-0.2, 0.1, -0.3)};
  for (int leg = 0; leg < kNumLegs; ++leg) s.p_WF[leg] = s.p_WB + s.R_WB * p_BF[leg];
  return s;
}

TEST(AttitudeMotorMapTest, BodyTorqueBecomesVerticalForcesWithThatMomentAndNoNetForce) {
  AttitudeMotorMapParams p = RollPitch(MapStructure::kSplit);
  p.output = MapOutput::kBodyTorque;
  AttitudeMotorMap mm(p);
  ASSERT_EQ(mm.num_maps(), 2);
  FillOutputs(&mm, Eigen::VectorXd::Constant(1, 4.0));  // pitch map: tau_y = 4 N m
  auto& roll = mm.map(1);
  for (int i = 0; i < roll.size(); ++i) {
    roll.SetNeuron(i, roll.input_weights().row(i).transpose(), Eigen::VectorXd::Constant(1, -2.0));
  }
  CompensatorOutput out;
  mm.Update(PitchedOverARectangle(), {}, &out);
  // least-norm over a 0.4 x 0.2 m rectangle: f_z = tau_y / (4 x 0.2) at the front legs
  // and minus that at the hind ones, plus -tau_x / (4 x 0.1) on the left and its opposite
  EXPECT_NEAR(out.f_B[kFR].z(), 5.0 - 5.0, 1e-9);
  EXPECT_NEAR(out.f_B[kFL].z(), 5.0 + 5.0, 1e-9);
  EXPECT_NEAR(out.f_B[kHR].z(), -5.0 - 5.0, 1e-9);
  EXPECT_NEAR(out.f_B[kHL].z(), -5.0 + 5.0, 1e-9);
  for (const Vec3& f : out.f_B) EXPECT_EQ(f.head<2>(), Eigen::Vector2d::Zero());
  // each map alone: the moment of the reactions -f_z at the feet, and no net force
  const RobotState s = PitchedOverARectangle();
  for (int k = 0; k < 2; ++k) {
    const LegVectors f = mm.Applied(mm.map(k).output_weights().row(0).transpose(), k);
    Vec3 moment = Vec3::Zero(), net = Vec3::Zero();
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Vec3 p_BF = s.R_WB.transpose() * (s.p_WF[leg] - s.p_WB);
      moment += p_BF.cross(-f[leg]);
      net += f[leg];
    }
    EXPECT_NEAR(moment.x(), k == 0 ? 0.0 : -2.0, 1e-9) << k;
    EXPECT_NEAR(moment.y(), k == 0 ? 4.0 : 0.0, 1e-9) << k;
    EXPECT_NEAR(net.norm(), 0.0, 1e-9) << k;
  }
}

TEST(AttitudeMotorMapTest, TheLeastNetForceKeepsTheMomentAndLeavesTheForeAftPush) {
  // a diagonal stance pair 0.3 m below the COM, the sagittal projection, then free or least
  CompensatorContext context;
  context.stance = {true, false, false, true};
  Vec3 moment[2], net[2];
  LegVectors f[2];
  for (int k = 0; k < 2; ++k) {
    AttitudeMotorMapParams p = Deployed();
    p.stance_projection = StanceProjection::kOwnAxisSagittal;
    p.stance_net_force = k == 0 ? StanceNetForce::kFree : StanceNetForce::kLeast;
    AttitudeMotorMap mm(p);
    FillOutputs(&mm, Pattern());
    CompensatorOutput out;
    mm.Update(PitchedOverARectangle(), context, &out);
    moment[k] = mm.last_moment_B();
    net[k] = mm.last_stance_force_B();
    f[k] = out.f_B;
  }
  EXPECT_NEAR((moment[1] - moment[0]).norm(), 0.0, 1e-9);
  EXPECT_GT(std::abs(moment[0].y()), 1.0);
  // left free, the pair pushes up or down as well; at least, only M_y = 0.3 F_x is left
  EXPECT_GT(std::abs(net[0].z()), 20.0);  // 35 N here
  EXPECT_NEAR((net[1] - Vec3(moment[0].y() / 0.3, 0.0, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_EQ(f[1][kFL], f[0][kFL]);  // in swing: as it was
  EXPECT_EQ(f[1][kHR], f[0][kHR]);
}

TEST(AttitudeMotorMapTest, RollTorqueKeepsThePitchMapsForces) {
  AttitudeMotorMapParams p = RollPitch(MapStructure::kSplit);
  p.output = MapOutput::kRollTorque;
  p.torque_alpha_nm = 1.5;
  AttitudeMotorMap mm(p);
  ASSERT_EQ(mm.num_maps(), 2);
  EXPECT_EQ(mm.map(0).params().n_out, 12);
  EXPECT_EQ(mm.map(1).params().n_out, 1);
  EXPECT_EQ(mm.map(1).params().alpha, std::vector<double>{1.5});
  FillOutputs(&mm, Pattern());
  CompensatorOutput out;
  mm.Update(PitchedOverARectangle(), {}, &out);
  EXPECT_EQ(out.f_B[kFL], Vec3(8.0, 1.0, 30.0));  // the mirrored forces, as without torque
  // tau_x 0.4 N m over feet 0.1 m to each side: -0.4 / (4 x 0.1) N on the left feet
  EXPECT_TRUE(mm.Applied(Eigen::VectorXd::Constant(1, 0.4), 1)[kFL].isApprox(Vec3(0.0, 0.0, -1.0), 1e-12));
}

TEST(AttitudeMotorMapTest, TheJointMapsBodyTorqueIsPitchThenRoll) {
  AttitudeMotorMapParams p = RollPitch(MapStructure::kJoint);
  p.output = MapOutput::kBodyTorque;
  AttitudeMotorMap mm(p);
  ASSERT_EQ(mm.map().params().n_out, 2);
  FillOutputs(&mm, Eigen::Vector2d(4.0, 0.0));
  CompensatorOutput out;
  mm.Update(PitchedOverARectangle(), {}, &out);
  EXPECT_NEAR(out.f_B[kFL].z(), 5.0, 1e-9);
  EXPECT_NEAR(out.f_B[kFR].z(), 5.0, 1e-9);
  EXPECT_NEAR(out.f_B[kHL].z(), -5.0, 1e-9);
}

TEST(AttitudeMotorMapTest, InconsistentLayoutsAreConfigErrors) {
  auto error = [](const AttitudeMotorMapParams& p) {
    try {
      AttitudeMotorMap mm(p);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  AttitudeMotorMapParams joint = RollPitch(MapStructure::kJoint);
  joint.mirror_symmetric = true;
  EXPECT_NE(error(joint).find("'mirror_symmetric' must be false with structure: joint"), std::string::npos);
  AttitudeMotorMapParams pitch = Deployed();
  pitch.structure = MapStructure::kJoint;
  EXPECT_NE(error(pitch).find("needs axes: roll_pitch"), std::string::npos);
  AttitudeMotorMapParams torque = RollPitch(MapStructure::kJoint);
  torque.output = MapOutput::kRollTorque;
  EXPECT_NE(error(torque).find("'output' is 'roll_torque', which needs axes: roll_pitch and structure: split"),
            std::string::npos);
}

TEST(AttitudeMotorMapTest, TheRollMapIsSavedAndLoadedBesideThePitchMap) {
  EXPECT_EQ(RollFile("/a/b/map.bin"), "/a/b/map.roll.bin");
  AttitudeMotorMapParams p = RollPitch(MapStructure::kSplit);
  p.mode = MapMode::kLearn;
  AttitudeMotorMap learned(p);
  RobotState s;
  s.rpy.x() = 0.05;
  CompensatorOutput out;
  for (int i = 0; i < 50; ++i) learned.Update(s, {}, &out);
  const mmc::testing::TestDir dir;
  const std::string file = dir / "attitude_map.bin";
  learned.Save(file);
  p.load_file = file;
  const AttitudeMotorMap loaded(p);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(loaded.map(k).output_weights(), learned.map(k).output_weights()) << k;
    EXPECT_EQ(loaded.map(k).iteration(), 50) << k;
  }
}

}  // namespace
}  // namespace mmc::compensators
