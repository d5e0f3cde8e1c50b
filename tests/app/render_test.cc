// Offscreen rendering through the CLI under xvfb-run: a frame, a video, the no-display error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/resources.h"
#include "support/shell.h"
#include "support/test_dir.h"

namespace {

using Output = mmc::testing::ShellOutput;
using mmc::testing::RunShell;

const std::string kCli = MMC_CLI;
const std::string kXvfb = "xvfb-run -a -s '-screen 0 1280x1024x24' ";
const std::string kScenario = mmc::DataPath("experiments/trot_in_place.yaml");

// The PNG decoded to raw RGB by ffmpeg.
std::vector<unsigned char> DecodePng(const std::string& png, int w, int h) {
  const std::string raw = png + ".rgb";
  RunShell("ffmpeg -loglevel error -y -i '" + png + "' -f rawvideo -pix_fmt rgb24 '" + raw + "'");
  std::ifstream f(raw, std::ios::binary);
  std::vector<unsigned char> rgb((std::istreambuf_iterator<char>(f)), {});
  EXPECT_EQ(rgb.size(), static_cast<std::size_t>(3 * w * h));
  return rgb;
}

// Pixels whose three channels all exceed `level`.
int BrightPixels(const std::vector<unsigned char>& rgb, int level) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    n += rgb[i] > level && rgb[i + 1] > level && rgb[i + 2] > level;
  }
  return n;
}

TEST(RenderTest, SnapshotShowsTheStandingRobot) {
  const mmc::testing::TestDir test_dir;
  const std::string& dir = test_dir.path();
  const Output o = RunShell(kXvfb + kCli + " render " + kScenario +
                         " --set locomotion.gait=stand --set duration_s=1 --set log.metrics_start_s=0 --snapshot 0.8 --out " + dir);
  ASSERT_EQ(o.code, 0) << o.text;
  const std::string png = dir + "/snapshot_0.8s.png";
  ASSERT_GT(std::filesystem::file_size(png), 1000u);
  const auto rgb = DecodePng(png, 640, 480);
  // the light torso stands out of the black sky and the darker floor: thousands of
  // bright pixels, where the background alone has none
  EXPECT_GT(BrightPixels(rgb, 170), 2000);
  std::vector<unsigned char> corner(rgb.begin(), rgb.begin() + 3 * 640 * 40);  // sky rows
  EXPECT_EQ(BrightPixels(corner, 170), 0);
}

TEST(RenderTest, TwoSecondVideoHasSixtyFrames) {
  const mmc::testing::TestDir dir;
  const std::string video = dir / "video.mp4";
  const Output o = RunShell(kXvfb + kCli + " render " + kScenario + " --set duration_s=2 --set log.metrics_start_s=0 --fps 30 --video " + video);
  ASSERT_EQ(o.code, 0) << o.text;
  const Output probe = RunShell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                             "stream=nb_read_frames -of csv=p=0 " + video);
  EXPECT_EQ(std::stoi(probe.text), 60) << probe.text;
}

TEST(RenderTest, WithoutADisplayItSaysSoAndExitsNonZero) {
  const mmc::testing::TestDir dir;
  const Output o = RunShell("env -u DISPLAY -u WAYLAND_DISPLAY " + kCli + " render " + kScenario +
                         " --set duration_s=0.3 --set log.metrics_start_s=0 --snapshot 0 --out " + dir.path());
  EXPECT_EQ(o.code, 3) << o.text;
  EXPECT_NE(o.text.find("no OpenGL context"), std::string::npos) << o.text;
  EXPECT_NE(o.text.find("xvfb-run"), std::string::npos) << o.text;
}

}  // namespace
