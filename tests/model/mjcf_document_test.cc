// Loading a robot's MJCF as it was published: variants of our second quadruped's MJCF,
// written to a temporary folder, each with one thing a third-party file does.
#include "model/mjcf_document.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/resources.h"
#include "model/robot_description.h"
#include "support/test_dir.h"

namespace mmc::model {
namespace {

namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// `text` with every `from` replaced by `to`; fails the test if there is none.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  EXPECT_NE(text.find(from), std::string::npos) << from;
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size()) {
    text.replace(at, from.size(), to);
  }
  return text;
}

class MjcfLoadingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    xml_ = Read(DataPath("models/test_quadruped/test_quadruped.xml"));
    yaml_ = Read(DataPath("models/test_quadruped/robot.yaml"));
  }
  // Writes the robot (its MJCF as robot.xml) and loads it; the error text, or "".
  std::string Load(const std::string& xml, const std::string& yaml, LoadedRobot* out = nullptr) {
    std::ofstream(dir_ + "/robot.xml") << xml;
    std::ofstream(dir_ + "/robot.yaml") << Replace(yaml, "mjcf: test_quadruped.xml", "mjcf: robot.xml");
    try {
      LoadedRobot r = LoadRobot(dir_ + "/robot.yaml", {});
      if (out) *out = std::move(r);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  const mmc::testing::TestDir test_dir_;
  const std::string dir_ = test_dir_.path();
  std::string xml_, yaml_;
};

TEST_F(MjcfLoadingTest, APositionActuatorIsRefusedWhereItIsWritten) {
  const std::string xml = Replace(xml_, R"(<motor name="rf_hx" joint="rf_hx" class="hx"/>)",
                                  R"(<position name="rf_hx" joint="rf_hx" kp="50" forcerange="-12 12"/>)");
  const std::string e = Load(xml, yaml_);
  EXPECT_NE(e.find(dir_ + "/robot.xml:"), std::string::npos) << e;
  EXPECT_NE(e.find("<position name=\"rf_hx\">"), std::string::npos) << e;
  EXPECT_NE(e.find("position_actuators: as_motors"), std::string::npos) << e;
  // on request it runs as a motor, limited by its forcerange
  LoadedRobot r;
  ASSERT_EQ(Load(xml, yaml_ + "position_actuators: as_motors\n", &r), "");
  EXPECT_DOUBLE_EQ(r.robot.torque_limit_nm[0], 12.0);
  EXPECT_DOUBLE_EQ(r.robot.torque_limit_nm[1], 17.0);
}

TEST_F(MjcfLoadingTest, AMissingFootGeomNamesTheFieldAndTheName) {
  const std::string e = Load(Replace(xml_, R"(<geom name="lh_foot")", R"(<geom name="lh_toe")"), yaml_);
  EXPECT_NE(e.find(dir_ + "/robot.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("field 'foot_geoms': the model has no geom 'lh_foot'"), std::string::npos) << e;
}

TEST_F(MjcfLoadingTest, APatternThatMatchesNothingListsEveryName) {
  const std::string e = Load(xml_, yaml_ + "joints: [\"{leg}_{joint}_joint\"]\n");
  EXPECT_NE(e.find("12 problems"), std::string::npos) << e;
  EXPECT_NE(e.find("field 'joints': the model has no joint 'rf_hx_joint'"), std::string::npos) << e;
  EXPECT_NE(e.find("'lh_kn_joint'"), std::string::npos) << e;
  // a list of the wrong length is refused as such
  const std::string l = Load(xml_, yaml_ + "foot_geoms: [a, b]\n");
  EXPECT_NE(l.find("field 'foot_geoms' must be one pattern with {leg}, or a list of 4 names"), std::string::npos) << l;
}

TEST_F(MjcfLoadingTest, AnUnreadableMeshNamesTheElementAndWhereItLooked) {
  const std::string xml =
      Replace(xml_, "<default>", "<asset><mesh name=\"shell\" file=\"meshes/shell.stl\"/></asset>\n  <default>");
  const std::string e = Load(xml, yaml_);
  EXPECT_NE(e.find(dir_ + "/robot.xml:"), std::string::npos) << e;
  EXPECT_NE(e.find("<mesh name=\"shell\">: cannot read file 'meshes/shell.stl' (looked at " + dir_ +
                   "/meshes/shell.stl)"),
            std::string::npos)
      << e;
}

TEST_F(MjcfLoadingTest, FeetSensorsAndTheImuAreAddedWhereTheMjcfHasNone) {
  // no foot sites, touch sensors or IMU sensors, an unnamed free joint: as published models are
  std::string xml = Replace(xml_, R"(<freejoint name="floating"/>)", "<freejoint/>");
  for (const char* leg : {"rf", "lf", "rh", "lh"}) {
    const std::string l(leg);
    xml = Replace(xml, "<site name=\"" + l + "_foot\" pos=\"0 0 -0.23\" size=\"0.005\"/>", "");
  }
  const std::size_t a = xml.find("<gyro"), b = xml.find("</sensor>", a);
  ASSERT_NE(b, std::string::npos);
  xml.erase(a, b - a);  // the IMU's and the feet's sensors
  std::string yaml = Replace(yaml_, "root_joint: floating\n", "");
  yaml = Replace(yaml, "foot_sites: [\"{leg}_foot\"]\ntouch_sensors: [\"{leg}_touch\"]\n", "");
  LoadedRobot r;
  ASSERT_EQ(Load(xml, yaml, &r), "");
  const mjModel* m = r.model.get();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int g = r.robot.index.foot_geom[leg], s = r.robot.index.foot_site[leg];
    EXPECT_EQ(m->site_bodyid[s], m->geom_bodyid[g]);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(m->site_pos[3 * s + k], m->geom_pos[3 * g + k]);
  }
  // the added touch sensors feel the feet: standing, each carries about a quarter of the weight
  DataPtr d = MakeData(m);
  d->qpos[r.robot.index.root_qpos + 2] = r.robot.body_height_m;
  for (int k = 0; k < kNumJoints; ++k) d->qpos[r.robot.index.qpos_adr[k]] = r.robot.stand_q[k];
  mj_forward(m, d.get());
  const double weight = r.robot.mass_kg * 9.81;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_GT(d->sensordata[r.robot.index.touch_adr[leg]], 0.1 * weight) << leg;
  }
  // the added IMU reads the torso's orientation
  const Quat q_WB(Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  double* q = d->qpos + r.robot.index.root_qpos + 3;
  q[0] = q_WB.w(), q[1] = q_WB.x(), q[2] = q_WB.y(), q[3] = q_WB.z();
  mj_forward(m, d.get());
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(d->sensordata[r.robot.index.quat_adr + k], q[k], 1e-12);
}

TEST_F(MjcfLoadingTest, MuJoCo3SyntaxAndIncludesLoadAsPublished) {
  // the robot's body in an included file in another folder, with a mesh beside it; the
  // include by absolute path; MuJoCo 3's integrator, actuator force range and visual flag
  fs::create_directories(dir_ + "/parts/meshes");
  std::ofstream(dir_ + "/parts/meshes/tetra.obj") << "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\n"
                                                     "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  std::string xml = Replace(xml_, R"(<compiler angle="radian" autolimits="true"/>)", R"(<compiler angle="radian"/>)");
  xml = Replace(xml, R"(<option timestep="0.0005"/>)",
                R"(<option timestep="0.0005" integrator="implicitfast"/><visual><global ellipsoidinertia="true"/></visual>)");
  xml = Replace(xml, R"(<joint name="rf_hx" class="hx"/>)", R"(<joint name="rf_hx" class="hx" actuatorfrcrange="-9 9"/>)");
  const std::size_t a = xml.find("<worldbody>"), b = xml.find("</worldbody>") + std::string("</worldbody>").size();
  std::ofstream(dir_ + "/parts/body.xml")
      << "<mujoco>\n<asset><mesh name=\"tetra\" file=\"meshes/tetra.obj\"/></asset>\n"
      << Replace(xml.substr(a, b - a), "<worldbody>", "<worldbody>\n<geom type=\"mesh\" mesh=\"tetra\" pos=\"5 5 0\"/>")
      << "\n</mujoco>\n";
  xml = xml.substr(0, a) + "<include file=\"" + dir_ + "/parts/body.xml\"/>" + xml.substr(b);
  // every limit written as a range only, as MuJoCo 3 allows
  xml = Replace(xml, R"(limited="true")", "");
  ::testing::internal::CaptureStderr();
  LoadedRobot r;
  const std::string e = Load(xml, yaml_, &r);
  const std::string notes = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(e, "");
  EXPECT_EQ(r.model->opt.integrator, mjINT_IMPLICIT);
  EXPECT_DOUBLE_EQ(r.robot.torque_limit_nm[0], 9.0);   // the joint's actuatorfrcrange
  EXPECT_DOUBLE_EQ(r.robot.torque_limit_nm[3], 17.0);  // the others' ctrlrange
  EXPECT_DOUBLE_EQ(r.robot.q_max[0], 1.5);             // limited from its range alone
  EXPECT_EQ(r.model->nmesh, 1);
  for (const char* note : {"implicitfast", "ellipsoidinertia", "actuatorfrcrange", "autolimits"}) {
    const std::size_t at = notes.find(note);
    EXPECT_NE(at, std::string::npos) << note << " in " << notes;
    EXPECT_EQ(notes.find(note, at + 1), std::string::npos) << note << " reported twice: " << notes;
  }
}

}  // namespace
}  // namespace mmc::model
