// The built binary, run as a user would: output files, JSON, exit codes, messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>
#include <utility>

#include "common/resources.h"
#include "sim/csv_log.h"
#include "support/shell.h"
#include "support/test_dir.h"

namespace {

using Output = mmc::testing::ShellOutput;
using mmc::testing::TestDir;

Output RunCli(const std::string& args) { return mmc::testing::RunShell(std::string(MMC_CLI) + " " + args); }

const std::string kStandUp = mmc::DataPath("experiments/stand_up.yaml");

TEST(CliTest, InfoReportsNominalAndPlantMasses) {
  const Output o = RunCli("info --set load.front_leg_mass_scale=2");
  ASSERT_EQ(o.code, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text);
  EXPECT_NEAR(j["total_mass_kg"]["nominal"].get<double>(), 8.912, 1e-9);
  EXPECT_NEAR(j["total_mass_kg"]["plant"].get<double>(), 8.912 + 2.476, 1e-9);
  EXPECT_NEAR(j["leg_link_mass_kg"]["FL"]["plant"].get<double>(), 2.476, 1e-9);
  EXPECT_NEAR(j["leg_link_mass_kg"]["HL"]["plant"].get<double>(), 1.238, 1e-9);
  int changed = 0;
  for (const auto& b : j["bodies"]) changed += b.contains("plant_mass_kg");
  EXPECT_EQ(changed, 6);  // ab/ad, hip and knee of FR and FL
}

TEST(CliTest, RunWritesResolvedScenarioLogAndSummary) {
  const TestDir dir;
  const std::string out = dir / "run";
  const Output o = RunCli("run " + kStandUp + " --set duration_s=3 --set log.metrics_start_s=2 --out " + out);
  ASSERT_EQ(o.code, 0) << o.text;
  std::ifstream summary(out + "/summary.json");
  const auto j = nlohmann::json::parse(summary);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_NEAR(j["end_time_s"].get<double>(), 3.0, 1e-6);
  std::ifstream resolved(out + "/scenario.resolved.yaml");
  const std::string text((std::istreambuf_iterator<char>(resolved)), {});
  EXPECT_NE(text.find("duration_s: 3"), std::string::npos);
  EXPECT_NE(text.find("front_leg_mass_scale: 1"), std::string::npos);
  std::ifstream log(out + "/log.csv");
  std::string header, line;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("t,roll,pitch,yaw,x,y,z,vx,vy,vz,pitch_rate,q_FR_abad", 0), 0u);
  int rows = 0;
  while (std::getline(log, line)) ++rows;
  EXPECT_EQ(rows, 301);  // 0 s to 3 s inclusive at the 0.01 s log period
}

TEST(CliTest, BadInputIsExitCodeTwoWithAClearMessage) {
  Output o = RunCli("run /no/such/scenario.yaml");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("/no/such/scenario.yaml: no such file"), std::string::npos) << o.text;
  o = RunCli("run " + kStandUp + " --set load.bogus=1");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("unknown key 'load.bogus'"), std::string::npos) << o.text;
  o = RunCli("run " + kStandUp + " --set robot=/no/robot.yaml");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("/no/robot.yaml"), std::string::npos) << o.text;
  o = RunCli("info --set load.payload_kg=-3");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("'load.payload_kg' is -3, allowed range [0, 20]"), std::string::npos) << o.text;
}

TEST(CliTest, AnUnusableRobotOrOutputFolderIsBadInput) {
  // a model that compiles but has no torso of the YAML's name
  const TestDir test_dir;
  const std::string& dir = test_dir.path();
  {
    std::ifstream in(mmc::DataPath("models/mini_cheetah/mini_cheetah.xml"));
    std::stringstream xml;
    xml << in.rdbuf();
    std::string text = xml.str();
    text.replace(text.find("name=\"body\""), 11, "name=\"torso\"");
    std::ofstream(dir + "/robot.xml") << text;
    std::ofstream(dir + "/robot.yaml") << "mjcf: robot.xml\ntorso_body: body\n";
  }
  Output o = RunCli("run " + kStandUp + " --set robot=" + dir + "/robot.yaml --out " + dir + "/out");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find(dir + "/robot.yaml"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("no body 'body'"), std::string::npos) << o.text;
  // an output folder that cannot exist: below a regular file
  std::ofstream(dir + "/a_file") << "x";
  o = RunCli("run " + kStandUp + " --set duration_s=0.3 --set log.metrics_start_s=0 --out " + dir + "/a_file/out");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find("--out '" + dir + "/a_file/out': cannot create the folder"), std::string::npos)
      << o.text;
}

// Our second quadruped's MJCF and robot YAML, to be written with one change each.
struct TestQuadrupedFiles {
  const TestDir test_dir;
  const std::string dir = test_dir.path();
  std::string xml, yaml;
  TestQuadrupedFiles() {
    std::stringstream x, y;
    x << std::ifstream(mmc::DataPath("models/test_quadruped/test_quadruped.xml")).rdbuf();
    y << std::ifstream(mmc::DataPath("models/test_quadruped/robot.yaml")).rdbuf();
    xml = x.str();
    yaml = With(y.str(), "mjcf: test_quadruped.xml", "mjcf: robot.xml");
  }
  // `text` with its first `from` replaced by `to`; a failure if there is none.
  static std::string With(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  }
  // Writes robot.xml and robot.yaml; returns the YAML's path.
  std::string Write(const std::string& robot_xml, const std::string& robot_yaml) const {
    std::ofstream(dir + "/robot.xml") << robot_xml;
    std::ofstream(dir + "/robot.yaml") << robot_yaml;
    return dir + "/robot.yaml";
  }
};

TEST(CliTest, RobotLoadingProblemsExitTwoNamingTheFileAndTheElement) {
  // our second quadruped's MJCF, each time with one problem a published model may have
  const TestQuadrupedFiles f;
  const std::string& dir = f.dir;
  const auto with = &TestQuadrupedFiles::With;
  const std::string& robot_yaml = f.yaml;
  struct Case {
    std::string xml, yaml, where, what;
  };
  const std::vector<Case> cases = {
      {with(f.xml, R"(<motor name="rf_kn" joint="rf_kn" class="kn"/>)", R"(<position name="rf_kn" joint="rf_kn" kp="80"/>)"),
       robot_yaml, dir + "/robot.xml:", "<position name=\"rf_kn\">: actuator 'rf_kn' is a servo"},
      {with(f.xml, R"(<geom name="rh_foot")", R"(<geom name="rh_sole")"), robot_yaml + "foot_geoms: [\"{leg}_foot\"]\n",
       dir + "/robot.yaml",
       "field 'foot_geoms': the model has no geom 'rh_foot'"},
      {f.xml, robot_yaml + "joints: [\"{leg}_{joint}_joint\"]\n", dir + "/robot.yaml",
       "12 problems loading the robot"},
      {with(f.xml, "<default>", R"(<asset><mesh name="hull" file="hull.stl"/></asset><default>)"), robot_yaml,
       dir + "/robot.xml:", "<mesh name=\"hull\">: cannot read file 'hull.stl'"},
  };
  for (const Case& c : cases) {
    const Output o = RunCli("info --set robot=" + f.Write(c.xml, c.yaml));
    EXPECT_EQ(o.code, 2) << c.what;
    EXPECT_NE(o.text.find(c.where), std::string::npos) << o.text;
    EXPECT_NE(o.text.find(c.what), std::string::npos) << o.text;
  }
}

// Our second quadruped with knee motors of `limit` N m (its own: 26); the robot YAML's path.
std::string WithKneeMotors(const TestQuadrupedFiles& f, const std::string& limit) {
  return f.Write(TestQuadrupedFiles::With(f.xml, R"(<motor ctrlrange="-26 26"/>)",
                                          "<motor ctrlrange=\"-" + limit + " " + limit + "\"/>"),
                 f.yaml);
}

TEST(CliTest, InfoExitsTwoWhenTheMotorsCannotHoldTheStandPose) {
  // knee motors of 1 N m: its hind knees need 4.2 N m to stand
  const TestQuadrupedFiles f;
  const std::string robot = WithKneeMotors(f, "1");
  const Output o = RunCli("info --set robot=" + robot);
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("the robot cannot stand"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("422.227 % of the torque limit of joint 'rh_kn'"), std::string::npos) << o.text;
  // with its own motors it stands, at a fraction of their limits
  const Output ok = RunCli("info --set robot=" + mmc::DataPath("models/test_quadruped/robot.yaml"));
  ASSERT_EQ(ok.code, 0) << ok.text;
  EXPECT_LT(nlohmann::json::parse(ok.text)["stand_torque_of_limit_max"].get<double>(), 0.5);
}

TEST(CliTest, InfoExitsTwoWhenTheStandPoseCannotBeHeldWithTheScenariosLoad) {
  // knee motors of 11 N m: 38 % of them holds the unloaded robot, more than half of them
  // holds it with its front legs' mass doubled
  const TestQuadrupedFiles f;
  const std::string robot = WithKneeMotors(f, "11");
  const Output unloaded = RunCli("info --set robot=" + robot);
  ASSERT_EQ(unloaded.code, 0) << unloaded.text;
  const Output o = RunCli("info --set robot=" + robot + " load.front_leg_mass_scale=2");
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("with the load front_leg_mass_scale 2, holding the stand pose needs 57."), std::string::npos)
      << o.text;
  EXPECT_NE(o.text.find("% of the torque limit of joint 'rf_kn' (allowed range [0, 50] %"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("stand_torque_share_max"), std::string::npos) << o.text;
}

// Starts a learning run into `out`, waits until its log is being written, sends `signal`,
// and returns the run's exit code.
int RunAndSignal(const std::string& out, const char* signal) {
  const Output o = mmc::testing::RunShell(
      std::string(MMC_CLI) + " run " + mmc::DataPath("experiments/paper/learn_in_place.yaml") +
      " --set duration_s=60 --set log.metrics_start_s=50 --out " + out + " > /dev/null 2>&1 & pid=$!; "
      "for i in $(seq 600); do [ -f " + out + "/log.csv.tmp ] && break; sleep 0.01; done; "
      "sleep 1; kill -" + signal + " $pid; wait $pid; exit $?");
  return o.code;
}

TEST(CliTest, SigintAndSigtermStopTheRunAndWriteItsResults) {
  const TestDir dir;
  for (const auto& [signal, number, code] :
       {std::tuple{"INT", 2, 130}, std::tuple{"TERM", 15, 143}}) {
    const std::string out = dir / signal;
    const int rc = RunAndSignal(out, signal);
    EXPECT_EQ(rc, code) << signal;
    std::ifstream summary(out + "/summary.json");
    ASSERT_TRUE(summary) << signal;
    const auto j = nlohmann::json::parse(summary);
    EXPECT_EQ(j["status"], "interrupted");
    EXPECT_EQ(j["signal"], number);
    // stopped after it had started, long before its 60 s
    EXPECT_GT(j["end_time_s"].get<double>(), 0.2);
    EXPECT_LT(j["end_time_s"].get<double>(), 59.0);
    for (const char* file :
         {"map.bin", "log.csv", "map_weights.csv", "scenario.resolved.yaml", "checkpoint.bin"}) {
      EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
      EXPECT_FALSE(std::filesystem::exists(out + "/" + file + ".tmp")) << file;
    }
  }
}

std::string ReadAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), {});
}

// A learning run killed with SIGKILL, then resumed from its last checkpoint, ends with the
// map, the log and the metrics of the same run left alone, to the bit.
TEST(CliTest, AKilledLearningRunResumesToTheSameMapBitForBit) {
  const std::string scenario = mmc::DataPath("experiments/paper/learn_in_place.yaml") +
                               " --set duration_s=12 --set log.metrics_start_s=6 --set checkpoint_period_s=0.5";
  const TestDir dir;
  const std::string alone = dir / "alone";
  const std::string killed = dir / "killed";
  ASSERT_EQ(RunCli("run " + scenario + " --out " + alone).code, 0);
  EXPECT_FALSE(std::filesystem::exists(alone + "/checkpoint.bin"));  // gone once it ended
  const Output k = mmc::testing::RunShell(
      std::string(MMC_CLI) + " run " + scenario + " --out " + killed + " > /dev/null 2>&1 & pid=$!; "
      "for i in $(seq 2000); do [ -f " + killed + "/checkpoint.bin ] && break; sleep 0.005; done; "
      "sleep 0.2; kill -KILL $pid; wait $pid; exit $?");
  ASSERT_EQ(k.code, 128 + 9) << "the run ended before it was killed";
  ASSERT_FALSE(std::filesystem::exists(killed + "/summary.json"));
  const Output r = RunCli("run --resume " + killed);
  ASSERT_EQ(r.code, 0) << r.text;
  EXPECT_EQ(ReadAll(killed + "/map.bin"), ReadAll(alone + "/map.bin"));
  EXPECT_EQ(ReadAll(killed + "/log.csv"), ReadAll(alone + "/log.csv"));
  auto summary = [](const std::string& dir) {
    auto j = nlohmann::json::parse(ReadAll(dir + "/summary.json"));
    j.erase("wall_time_s");
    j.erase("real_time_factor");
    return j;
  };
  EXPECT_EQ(summary(killed), summary(alone));
  EXPECT_FALSE(std::filesystem::exists(killed + "/checkpoint.bin"));
}

TEST(CliTest, ResumingWithoutACheckpointIsBadInput) {
  const TestDir dir;
  const std::string out = dir / "run";
  ASSERT_EQ(RunCli("run " + kStandUp + " --set duration_s=0.3 --set log.metrics_start_s=0 --out " + out).code, 0);
  const Output o = RunCli("run --resume " + out);
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.text.find(out + "/checkpoint.bin: no checkpoint to resume from"), std::string::npos) << o.text;
}

// On a terminal (script(1) gives the run one) a progress line is redrawn a few times a
// second, and erased before the summary; --quiet and a pipe get none. The run is long
// enough to last more than the first line's 0.25 s of wall time on a fast machine.
TEST(CliTest, ATerminalShowsAProgressLineAndQuietOrAPipeDoNot) {
  const TestDir dir;
  const std::string out = dir / "run";
  const std::string run = std::string(MMC_CLI) + " run " + mmc::DataPath("experiments/trot_in_place.yaml") +
                          " --set duration_s=20 --out " + out;
  const Output tty = mmc::testing::RunShell("script -qec '" + run + "' /dev/null");
  ASSERT_EQ(tty.code, 0) << tty.text;
  std::size_t lines = 0;
  for (std::size_t at = tty.text.find("\r t "); at != std::string::npos; at = tty.text.find("\r t ", at + 1)) {
    ++lines;
  }
  // a line every 0.25 s of the run's wall time, the first after 0.25 s; on a loaded
  // machine (a sanitized build beside other tests) each can come a little late
  std::ifstream summary(out + "/summary.json");
  const double wall_s = nlohmann::json::parse(summary)["wall_time_s"].get<double>();
  EXPECT_GE(static_cast<double>(lines), std::max(1.0, 0.8 * wall_s / 0.25 - 2.0)) << wall_s;
  EXPECT_LE(static_cast<double>(lines), wall_s / 0.25 + 1.0) << wall_s;
  EXPECT_NE(tty.text.find("x real time  pitch "), std::string::npos);
  EXPECT_NE(tty.text.find("\r\033[K{"), std::string::npos) << "the line is erased before the summary";
  const Output quiet = mmc::testing::RunShell("script -qec '" + run + " --quiet' /dev/null");
  ASSERT_EQ(quiet.code, 0) << quiet.text;
  EXPECT_EQ(quiet.text.find("real time"), std::string::npos);
  const Output piped = RunCli("run " + mmc::DataPath("experiments/trot_in_place.yaml") + " --set duration_s=4 --set log.metrics_start_s=1 --out " + out);
  EXPECT_EQ(piped.text.find("real time"), std::string::npos);
}

TEST(CliTest, EverySubcommandHasHelp) {
  for (const char* sub : {"", "info", "run", "view", "render"}) {
    const Output o = RunCli(std::string(sub) + " --help");
    EXPECT_EQ(o.code, 0) << sub;
    EXPECT_NE(o.text.find("Usage"), std::string::npos) << o.text;
  }
}

// Each case a new user tried: exit 2 and a message that names the input. `setup` makes
// the files the command names, in the test's own folder ({dir}).
TEST(CliTest, TheMitBackendsInABuildWithoutThemSayHowToBuildThem) {
#ifdef MMC_HAVE_CHEETAH_SOFTWARE
  GTEST_SKIP() << "this build has the mit backends: tests/mit/mit_backend_test.cc and the bench test run them";
#endif
  const TestDir dir;
  for (auto [scenario, backend] : {std::pair{"experiments/mit/trot_in_place.yaml", "mit"},
                                   std::pair{"experiments/mit/bench/learn.yaml", "mit_ctrl"}}) {
    const Output o = RunCli("run " + mmc::DataPath(scenario) + " --set plant.engine=mujoco --quiet --out " +
                            dir / "run");
    EXPECT_EQ(o.code, 2) << o.text;
    EXPECT_NE(o.text.find("field 'locomotion.backend': '" + std::string(backend) +
                          "' needs a build with MIT's Cheetah-Software (cmake -DMMC_CHEETAH_SOFTWARE=ON"),
              std::string::npos)
        << o.text;
    EXPECT_FALSE(std::filesystem::exists(dir / "run/summary.json"));
  }
}

TEST(CliTest, MitsPlantInABuildWithoutItSaysHowToBuildIt) {
#ifdef MMC_HAVE_CHEETAH_SOFTWARE
  GTEST_SKIP() << "this build has MIT's plant: tests/mit/mit_backend_test.cc runs it";
#endif
  const TestDir dir;
  const Output o = RunCli("run " + mmc::DataPath("experiments/trot_in_place.yaml") +
                          " --set plant.engine=mit --quiet --out " + dir / "run");
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_NE(o.text.find("field 'plant.engine': 'mit' needs a build with MIT's Cheetah-Software"), std::string::npos)
      << o.text;
  EXPECT_FALSE(std::filesystem::exists(dir / "run/summary.json"));
}

TEST(CliTest, BadInputIsExitTwoWithTheInputNamed) {
  const TestDir test_dir;
  const std::string& dir = test_dir.path();
  std::filesystem::create_directories(dir + "/a_folder");
  std::ofstream(dir + "/empty.yaml");
  std::ofstream(dir + "/binary.yaml", std::ios::binary) << std::string("a: 1\0\x01\x02\xff", 8);
  std::ofstream(dir + "/comments.yaml") << "# nothing but a comment\n";
  const std::string trot = mmc::DataPath("experiments/trot_in_place.yaml");
  const std::string test = mmc::DataPath("experiments/paper/test_in_place.yaml");
  const std::string mit = mmc::DataPath("experiments/mit/trot_in_place.yaml");
  // a pitch-only map, learned for a moment
  ASSERT_EQ(RunCli("run " + mmc::DataPath("experiments/paper/learn_in_place.yaml") +
                   " --set duration_s=1 --set log.metrics_start_s=0 --set log.window_settle_s=0 "
                   "--set motor_map.toggle_times_s=[0.5] --quiet --out " + dir + "/pitch")
                .code, 0);
  const struct {
    std::string args;
    std::string says;
  } cases[] = {
      {"run " + dir + "/empty.yaml", dir + "/empty.yaml: the scenario is empty"},
      {"run " + dir + "/comments.yaml", dir + "/comments.yaml: the scenario is empty"},
      {"run " + dir + "/a_folder", dir + "/a_folder: is a directory, not a file"},
      {"run " + dir + "/binary.yaml", dir + "/binary.yaml: not YAML text"},
      {"fly", "unknown subcommand 'fly'; the subcommands are info, run, view, render"},
      {"run " + test + " --set motor_map.load_file=" + dir + "/a_folder",
       "motor_map.load_file: " + dir + "/a_folder: is a directory"},
      {"run " + test + " --set motor_map.axes=roll_pitch --set motor_map.load_file=" + dir + "/pitch/map.bin",
       "motor_map.load_file: " + dir + "/pitch/map.bin has no roll map beside it"},
      {"run " + trot + " --out ''", "--out: the folder name is empty"},
      {"run " + trot + " --set 'load.payload_kg=\"2\"'", "field 'load.payload_kg' must be a number, got the string \"2\""},
      {"run " + trot + " --set duration_s=6 --set log.metrics_start_s=5.9",
       "field 'log.metrics_start_s' is 5.9, which leaves 0.1 s"},
      {"run " + test + " --set log.window_settle_s=4.9 --set motor_map.load_file=" + dir + "/pitch/map.bin",
       "field 'motor_map.toggle_times_s': the window [0, 5) s leaves 0.1 s"},
      // what MIT's controller cannot do, refused at load whether or not it is built
      {"run " + mit + " --set locomotion.gait=pace", "field 'locomotion.gait' must be trot"},
      {"run " + mit + " --set locomotion.gait_period_s=0.3", "field 'locomotion.gait_period_s' must be 0.26"},
      {"run " + mit + " --set safety.arm_after_s=1", "field 'safety.arm_after_s' must be at least mit.walk_at_s"},
      {"run " + mit + " --set log.metrics_start_s=5", "field 'log.metrics_start_s' must be at least mit.walk_at_s"},
      {"run " + mit + " --set mit.user_parameters=" + dir + "/none.yaml", "field 'mit.user_parameters'"},
      {"run " + mit + " --set robot=" + mmc::DataPath("models/test_quadruped/robot.yaml"),
       "field 'robot' must be the shipped Mini Cheetah with locomotion.backend: mit"},
      {"run " + mit + " --set attitude_pi.enabled=true",
       "field 'attitude_pi.enabled' switches on attitude_pi, which needs the planner's reference"},
      {"run " + trot + " --set locomotion.backend=drake",
       "field 'locomotion.backend' is 'drake', allowed values: ours, mit"},
      {"run " + trot + " --set plant.engine=bullet", "field 'plant.engine' is 'bullet', allowed values: mujoco, mit"},
      {"run " + trot + " --set plant.engine=mit --set robot=" + mmc::DataPath("models/test_quadruped/robot.yaml"),
       "field 'robot' must be the shipped Mini Cheetah (MIT's simulator carries its own model of it) with "
       "plant.engine: mit"},
      {"run " + trot + " --set plant.engine=mit --set checkpoint_period_s=1",
       "field 'checkpoint_period_s' must be 0 (MIT's simulator cannot be saved) with plant.engine: mit"},
  };
  for (const auto& c : cases) {
    const Output o = RunCli(c.args);
    EXPECT_EQ(o.code, 2) << c.args << "\n" << o.text;
    EXPECT_NE(o.text.find(c.says), std::string::npos) << c.args << "\n" << o.text;
    EXPECT_EQ(o.text.find("basic_filebuf"), std::string::npos) << o.text;
  }
  EXPECT_FALSE(std::filesystem::exists("out/trot_in_place/summary.json.tmp"));
}

// A map file records the load it learned on and its seconds of learning, over runs; a
// static map deployed on another load is warned of in one line, and the summary says so.
TEST(CliTest, AStaticMapOnAnotherLoadThanItLearnedOnIsWarnedOfInOneLine) {
  const TestDir dir;
  const std::string paper = mmc::DataPath("experiments/paper/");
  // 0.5 s of learning with the front legs x2, then 1 s more, never-ending, the load
  // falling to x1.5 after 0.5 s of it: the file records the load the run ended on
  Output o = RunCli("run " + paper + "learn_in_place.yaml --set duration_s=1 --set log.metrics_start_s=0 " +
                    "--set log.window_settle_s=0 --set motor_map.toggle_times_s=[0.5] --quiet --out " + dir / "x2");
  ASSERT_EQ(o.code, 0) << o.text;
  o = RunCli("run " + paper + "learn_in_place.yaml --set duration_s=1 --set log.metrics_start_s=0 " +
             "--set log.window_settle_s=0 --set motor_map.enabled=true --set motor_map.toggle_times_s=[] " +
             "--set motor_map.mode=never_ending --set 'load_events=[{t_s: 0.5, load: {front_leg_mass_scale: 1.5}}]' "
             "--set motor_map.load_file=" +
             dir / "x2/map.bin --quiet --out " + dir / "x1.5");
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_EQ(o.text.find("warning"), std::string::npos) << "a learning map follows the load: " << o.text;
  const auto deploy = [&](const std::string& load, const std::string& out) {
    return RunCli("run " + paper + "test_in_place.yaml --set duration_s=0.3 --set log.metrics_start_s=0 " +
                  "--set log.window_settle_s=0 --set motor_map.toggle_times_s=[] --set motor_map.enabled=true " +
                  "--set load.front_leg_mass_scale=" + load + " --set motor_map.load_file=" + dir / "x1.5/map.bin" +
                  " --quiet --out " + dir / out);
  };
  o = deploy("2", "deploy_x2");
  ASSERT_EQ(o.code, 0) << o.text;
  const std::size_t at = o.text.find("warning: motor_map.load_file " + dir / "x1.5/map.bin" + " learned 1.5 s");
  EXPECT_NE(at, std::string::npos) << o.text;
  EXPECT_NE(o.text.find("(front_leg_mass_scale 1.5 there, 2 here)"), std::string::npos) << o.text;
  EXPECT_EQ(o.text.find("warning", at + 1), std::string::npos) << "one line: " << o.text;
  const auto summary = nlohmann::json::parse(ReadAll(dir / "deploy_x2/summary.json"));
  EXPECT_NEAR(summary["motor_map"]["loaded_map"]["learned_s"].get<double>(), 1.5, 0.02);
  EXPECT_EQ(summary["motor_map"]["loaded_map"]["load_difference"], "front_leg_mass_scale 1.5 there, 2 here");
  // on the load it learned on last, nothing to say
  o = deploy("1.5", "deploy_x1.5");
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_EQ(o.text.find("warning"), std::string::npos) << o.text;
}

// The largest |f| per leg of the applied compensation (comp_f*) in a run's log, N.
double PeakAppliedForce(const std::string& log_path) {
  const mmc::sim::CsvTable t = mmc::sim::ReadCsv(log_path);
  const std::size_t n_col = t.columns.size();
  double peak = 0.0;
  for (const char* leg : {"FR", "FL", "HR", "HL"}) {
    std::array<std::size_t, 3> col{};
    for (int k = 0; k < 3; ++k) {
      const std::string name = std::string("comp_f") + "xyz"[k] + "_" + leg;
      col[k] = std::find(t.columns.begin(), t.columns.end(), name) - t.columns.begin();
      EXPECT_LT(col[k], n_col) << name;
    }
    for (std::size_t row = 0; row * n_col < t.values.size(); ++row) {
      double sq = 0.0;
      for (std::size_t c : col) sq += t.values[row * n_col + c] * t.values[row * n_col + c];
      peak = std::max(peak, std::sqrt(sq));
    }
  }
  return peak;
}

TEST(CliTest, TenTimesTheMapsOutputIsClampedToTheRobotsLimit) {
  const TestDir test_dir;
  const std::string& dir = test_dir.path();
  const std::string paper = mmc::DataPath("experiments/paper/");
  Output o = RunCli("run " + paper + "learn_in_place.yaml --set profile=tuned --set duration_s=7 " +
                    "--set log.metrics_start_s=4 --quiet --out " + dir + "/learn");
  ASSERT_EQ(o.code, 0) << o.text;
  // the learned map's forces times 10, its own 60 N clamp lifted to its range's end
  o = RunCli("run " + paper + "test_in_place.yaml --set profile=tuned --set motor_map.load_file=" + dir +
             "/learn/map.bin --set motor_map.enabled=true --set motor_map.toggle_times_s=[] " +
             "--set 'motor_map.output_scale=[10, 10, 10]' --set motor_map.max_force_n=500 " +
             "--set duration_s=3 --set log.metrics_start_s=1 --quiet --out " + dir + "/x10");
  ASSERT_NE(o.code, 2) << o.text;
  const Output info = RunCli("info");
  ASSERT_EQ(info.code, 0) << info.text;
  const double limit = nlohmann::json::parse(info.text)["description"]["compensation_max_force_n"];
  std::ifstream summary(dir + "/x10/summary.json");
  const auto j = nlohmann::json::parse(summary);
  EXPECT_GT(j["safety"]["norm_clamped_steps"].get<int>(), 1000);  // measured 3127 of 6000
  // measured: the map asked up to 310 N on one leg; the legs got the robot's weight
  const double peak = PeakAppliedForce(dir + "/x10/log.csv");
  EXPECT_LE(peak, limit * (1 + 1e-9));
  EXPECT_GT(peak, 0.99 * limit);
}

}  // namespace
