#include "app/render.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace mmc::app {

void* OpenGlWindow(int width, int height, bool visible, const std::string& hint) {
  if (!glfwInit()) {
    throw RenderError("no OpenGL context: GLFW could not start (no display). " + hint);
  }
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(width, height, "cheetah-mmc", nullptr, nullptr);
  if (!w) {
    glfwTerminate();
    throw RenderError("no OpenGL context: GLFW could not create a window. " + hint);
  }
  glfwMakeContextCurrent(w);
  return w;
}

void AimCamera(const mjModel* m, int body, const std::string& kind, double distance_m, mjvCamera* cam) {
  if (kind == "free") {
    mjv_defaultFreeCamera(m, cam);
    return;
  }
  cam->type = mjCAMERA_TRACKING;
  cam->trackbodyid = body;
  cam->distance = distance_m;
  // the direction the camera looks, about z: +y from the right side, -x from ahead
  cam->azimuth = kind == "side" ? 90.0 : kind == "front" ? 180.0 : 135.0;
  cam->elevation = kind == "track" ? -20.0 : kind == "front" ? -5.0 : 0.0;
}

OffscreenRenderer::OffscreenRenderer(const mjModel* m, const RenderParams& params)
    : model_(m), params_(params) {
  if (params_.width > m->vis.global.offwidth || params_.height > m->vis.global.offheight) {
    std::ostringstream s;
    s << "render size " << params_.width << "x" << params_.height << " exceeds the model's "
      << m->vis.global.offwidth << "x" << m->vis.global.offheight << " offscreen buffer";
    throw RenderError(s.str());
  }
  window_ = OpenGlWindow(params_.width, params_.height, false,
                         "Run under `xvfb-run -a` (packages xvfb, libgl1-mesa-dri)");
  mjv_defaultScene(&scene_);
  mjv_defaultCamera(&camera_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  mjv_makeScene(m, &scene_, 2000);
  mjr_makeContext(m, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) throw RenderError("no offscreen framebuffer");

  AimCamera(m, params_.body, params_.camera, params_.distance_m, &camera_);
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
  if (window_) glfwDestroyWindow(static_cast<GLFWwindow*>(window_));
  glfwTerminate();
}

void OffscreenRenderer::Render(mjData* d, std::vector<unsigned char>* rgb) {
  const mjrRect viewport = {0, 0, params_.width, params_.height};
  // MuJoCo's tracking camera eases towards the body at each scene update; frames far
  // apart would leave a walking robot behind, so each frame starts on the body
  if (camera_.type == mjCAMERA_TRACKING) {
    for (int i = 0; i < 3; ++i) camera_.lookat[i] = d->subtree_com[3 * camera_.trackbodyid + i];
  }
  mjv_updateScene(model_, d, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
  const std::size_t row = 3 * static_cast<std::size_t>(params_.width);
  flipped_.resize(row * params_.height);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &context_);
  // OpenGL reads bottom-up
  rgb->resize(flipped_.size());
  for (int y = 0; y < params_.height; ++y) {
    std::memcpy(rgb->data() + y * row, flipped_.data() + (params_.height - 1 - y) * row, row);
  }
}

FfmpegWriter::FfmpegWriter(const std::string& path, int width, int height, double fps)
    : path_(path) {
  std::ostringstream cmd;
  const bool png = path.size() > 4 && path.substr(path.size() - 4) == ".png";
  cmd << "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s " << width << "x" << height
      << " -r " << fps << " -i - ";
  if (png) {
    cmd << "-frames:v 1 ";
  } else {
    cmd << "-c:v libx264 -pix_fmt yuv420p ";
  }
  cmd << "'" << path << "'";
  pipe_ = popen(cmd.str().c_str(), "w");
  if (!pipe_) throw RenderError(path + ": cannot start ffmpeg (package ffmpeg)");
}

FfmpegWriter::~FfmpegWriter() {
  if (pipe_) pclose(pipe_);
}

void FfmpegWriter::Write(const std::vector<unsigned char>& rgb) {
  if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
    throw RenderError(path_ + ": ffmpeg stopped taking frames");
  }
}

void FfmpegWriter::Close() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0) throw RenderError(path_ + ": ffmpeg failed (status " + std::to_string(status) + ")");
}

void WritePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb) {
  FfmpegWriter w(path, width, height, 1.0);
  w.Write(rgb);
  w.Close();
}

}  // namespace mmc::app
