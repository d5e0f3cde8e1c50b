// Offscreen rendering with MuJoCo's renderer in a hidden GLFW window (works under
// xvfb-run with Mesa), and MP4/PNG output through ffmpeg.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace mmc::app {

// No OpenGL context could be made, or ffmpeg failed: the message says what to do.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Opens a GLFW window (hidden for offscreen work) and makes its OpenGL context current.
// Without a display or a context it throws a RenderError that ends with `hint`.
void* OpenGlWindow(int width, int height, bool visible, const std::string& hint);

// Aims cam at the robot's torso `body`: "track" (tracking, a 3/4 view from ahead), "side"
// (tracking, the sagittal plane from the robot's right), "front" (tracking, from ahead:
// the roll) or "free" (MuJoCo's default free camera).
void AimCamera(const mjModel* m, int body, const std::string& kind, double distance_m, mjvCamera* cam);

struct RenderParams {
  int width = 640;
  int height = 480;
  std::string camera = "side";  // side | front | track | free
  double distance_m = 1.3;
  int body = 1;                 // the torso the cameras track
};

class OffscreenRenderer {
 public:
  OffscreenRenderer(const mjModel* m, const RenderParams& params);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders d into rgb: width x height x 3 bytes, top row first.
  void Render(mjData* d, std::vector<unsigned char>* rgb);

  int width() const { return params_.width; }
  int height() const { return params_.height; }

 private:
  const mjModel* model_;
  RenderParams params_;
  void* window_ = nullptr;  // GLFWwindow
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
  std::vector<unsigned char> flipped_;
};

// Raw RGB frames into ffmpeg: an H.264 MP4 or, with one frame, a PNG.
class FfmpegWriter {
 public:
  FfmpegWriter(const std::string& path, int width, int height, double fps);
  ~FfmpegWriter();
  void Write(const std::vector<unsigned char>& rgb);
  // Waits for ffmpeg; throws RenderError if it failed.
  void Close();

 private:
  std::string path_;
  FILE* pipe_ = nullptr;
};

// Writes one frame as a PNG.
void WritePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace mmc::app
