// Scaling a scenario to another robot by the units its fields declare: a robot 10 times
// heavier (and geometrically similar: 10^(1/3) times longer) moves every dimensioned field
// by its unit's factor, keeps every Fixed one, and a few fields by the factors their physics
// gives (a force by the weight, a gait period by sqrt(length), a joint stiffness by the
// joint's inertia over time squared).
#include "experiment/robot_scaling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/numbers.h"
#include "common/resources.h"
#include "experiment/closed_loop.h"
#include "experiment/scenario.h"

namespace mmc::experiment {
namespace {

// Every number of a scenario by its path, with its unit (roles resolved by their sections).
struct Field {
  std::vector<double> values;
  Units units;  // one per value
};
using Fields = std::map<std::string, Field>;

Fields Collect(Scenario s) {
  Fields fields;
  ForEachNumber(s, [&](const std::string& path, auto& x, const Unit& u, int) {
    Field& f = fields[path];
    f.values.push_back(static_cast<double>(x));
    f.units.push_back(u);
  });
  return fields;
}

// A scenario with every compensator's section in play and events in its lists.
Scenario Busy() {
  return DefaultScenario({"controller=locomotion", "motor_map.mode=learn", "attitude_pi.enabled=true",
                          "load_events=[{t_s: 2, load: {payload_kg: 1}}]",
                          "push_events=[{t_s: 1, duration_s: 0.1, force_n: [10, 0, 0]}]"});
}

Similarity TenTimesHeavier() {
  Similarity k;
  k.mass = 10.0;
  k.length = std::cbrt(10.0);
  k.time = std::sqrt(k.length);
  k.joint_inertia = Vec3(40.0, 45.0, 50.0);  // per joint, torso outwards
  return k;
}

TEST(RobotScalingTest, EveryNumberHasAUnitAndEveryExemptionAReason) {
  int dimensioned = 0, fixed = 0;
  for (const auto& [path, f] : Collect(Busy())) {  // a unit its section leaves unresolved throws
    for (const Unit& u : f.units) {
      EXPECT_STRNE(u.symbol, "") << path;
      if (u.fixed) {
        EXPECT_GT(std::string(u.fixed).size(), 10u) << path << ": an exemption says why";
        ++fixed;
      } else if (u.mass != 0 || u.length != 0 || u.time != 0 || u.joint_inertia != 0) {
        ++dimensioned;
      }
    }
  }
  // measured: 77 dimensioned numbers (array entries each) and 68 kept
  EXPECT_GE(dimensioned, 70);
  EXPECT_GE(fixed, 60);
}

TEST(RobotScalingTest, ATenTimesHeavierRobotMovesEveryDimensionedFieldByItsUnitsFactor) {
  const Similarity k = TenTimesHeavier();
  const Scenario base = Busy();
  Scenario scaled = base;
  ScaleScenario(k, &scaled);
  const Fields before = Collect(base), after = Collect(scaled);
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [path, f] : before) {
    if (path == "locomotion.mpc.period_s") continue;  // rounded to control periods, below
    const Field& g = after.at(path);
    for (std::size_t i = 0; i < f.values.size(); ++i) {
      const Unit& u = f.units[i];
      const double expected = u.fixed ? 1.0
                                      : std::pow(k.mass, u.mass) * std::pow(k.length, u.length) *
                                            std::pow(k.time, u.time) *
                                            std::pow(k.joint_inertia[i % 3], u.joint_inertia);
      EXPECT_NEAR(g.values[i], f.values[i] * expected, 1e-12 * std::abs(f.values[i] * expected))
          << path << "[" << i << "] in " << u.symbol;
    }
  }
  // what the physics says, field by field
  const double L = k.length, T = std::sqrt(L);
  const auto& l0 = base.locomotion;
  const auto& l1 = scaled.locomotion;
  EXPECT_NEAR(l1.mpc.f_max_n, 10.0 * l0.mpc.f_max_n, 1e-9);                   // a force: the weight
  EXPECT_NEAR(l1.gait_period_s, T * l0.gait_period_s, 1e-12);                 // a period: sqrt(length)
  EXPECT_NEAR(l1.swing.height_m, L * l0.swing.height_m, 1e-12);               // a length
  EXPECT_NEAR(l1.wbic.kp_ori, l0.wbic.kp_ori / L, 1e-9);                      // 1/s^2
  EXPECT_NEAR(l1.leg.kp_joint[1], l0.leg.kp_joint[1] * 45.0 / L, 1e-9);      // I w^2, the hip's I
  EXPECT_NEAR(l1.leg.kd_stance_cartesian, l0.leg.kd_stance_cartesian * 10.0 / T, 1e-9);  // N s/m
  EXPECT_NEAR(scaled.stand_up.kp, base.stand_up.kp * 10.0 * L, 1e-9);         // N m/rad: M g L
  const auto& map0 = base.compensators.get<compensators::MotorMapPlugin::Params>();
  const auto& map1 = scaled.compensators.get<compensators::MotorMapPlugin::Params>();
  EXPECT_NEAR(map1.map.alpha[2], 10.0 * map0.map.alpha[2], 1e-9);             // it explores in N
  EXPECT_EQ(map1.map.input_scale, map0.map.input_scale);                      // the paper's inputs
  EXPECT_EQ(map1.learn_period_s, map0.learn_period_s);                        // the paper's 100 Hz
  EXPECT_EQ(scaled.duration_s, base.duration_s);                              // the run's clock
  EXPECT_EQ(scaled.push_events[0].force_n, base.push_events[0].force_n);      // the user's push
  EXPECT_EQ(scaled.plant.physics_dt_s, base.plant.physics_dt_s);
  // the MPC's period: scaled, then a whole number of control periods
  const double control_s = l1.wbic.period_s, ticks = l1.mpc.period_s / control_s;
  EXPECT_NEAR(ticks, std::round(ticks), 1e-9);
  EXPECT_NEAR(l1.mpc.period_s, T * l0.mpc.period_s, 0.5 * control_s + 1e-12);
}

// The robot its scaling compiled is the one a run copies: the same run as a fresh compile,
// and a terrain changed after loading is compiled anew.
TEST(RobotScalingTest, ARunCopiesTheRobotItsScalingCompiledForItsTerrain) {
  const Scenario s = LoadScenario(DataPath("experiments/trot_in_place.yaml"),
                                  {"robot=" MMC_TEST_DATA_DIR "/scaled_quadruped/robot.yaml", "duration_s=1",
                                   "log.metrics_start_s=0.5"});
  ASSERT_TRUE(s.compiled_robot);
  Scenario fresh = s;
  fresh.compiled_robot.reset();
  ClosedLoop copied(s), compiled(fresh);
  for (int i = 0; i < 1000; ++i) {
    copied.Step();
    compiled.Step();
  }
  EXPECT_EQ(copied.truth().q, compiled.truth().q);
  EXPECT_EQ(copied.truth().p_WB, compiled.truth().p_WB);
  Scenario sloped = s;
  sloped.terrain.type = model::TerrainType::kSlopes;
  const ClosedLoop on_slopes(sloped);
  EXPECT_GT(on_slopes.plant().model()->ngeom, copied.plant().model()->ngeom);  // the slopes' planes
}

}  // namespace
}  // namespace mmc::experiment
