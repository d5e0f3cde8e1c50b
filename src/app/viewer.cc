#include "app/viewer.h"

#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/render.h"
#include "experiment/runner.h"

namespace mmc::app {
namespace {

struct KeyBinding {
  int key;
  int mods;
  ViewerAction action;
  const char* help;
};

constexpr double kDoubleClickS = 0.3;     // two left clicks within this are a double-click
constexpr double kZoomPerScroll = -0.05;  // mjv_moveCamera's zoom per scroll step, as simulate's

constexpr KeyBinding kBindings[] = {
    {GLFW_KEY_M, 0, ViewerAction::kToggleMap, "M          motor map on / off"},
    {GLFW_KEY_L, 0, ViewerAction::kToggleLoad, "L          front legs' mass x2 on / off (the plant only)"},
    {GLFW_KEY_UP, 0, ViewerAction::kFaster, "Up / Down  forward speed command +- 0.1 m/s"},
    {GLFW_KEY_DOWN, 0, ViewerAction::kSlower, ""},
    {GLFW_KEY_LEFT, 0, ViewerAction::kLeft, "Left/Right lateral speed command +- 0.1 m/s"},
    {GLFW_KEY_RIGHT, 0, ViewerAction::kRight, ""},
    {GLFW_KEY_LEFT, GLFW_MOD_SHIFT, ViewerAction::kTurnLeft, "Shift+Left/Right  yaw rate command +- 0.2 rad/s"},
    {GLFW_KEY_RIGHT, GLFW_MOD_SHIFT, ViewerAction::kTurnRight, ""},
    {GLFW_KEY_S, 0, ViewerAction::kStop, "S          zero velocity command"},
    {GLFW_KEY_SPACE, 0, ViewerAction::kPause, "Space      pause / run"},
    {GLFW_KEY_N, 0, ViewerAction::kStep, "N          one control period (2 ms) while paused"},
    {GLFW_KEY_BACKSPACE, 0, ViewerAction::kReset, "Backspace  reset the scenario"},
    {GLFW_KEY_C, 0, ViewerAction::kCamera, "C          camera: track, side, front, free"},
    {GLFW_KEY_F, 0, ViewerAction::kMpcForces, "F          MPC forces as arrows on / off"},
    {GLFW_KEY_ESCAPE, 0, ViewerAction::kQuit, "Esc        quit"},
};

struct ViewerState {
  std::unique_ptr<experiment::RunDriver> driver;  // safety and metrics on, as in `run`
  experiment::Scenario scenario;
  control::VelocityCommand command;
  bool paused = false, step_once = false, map_on = true, load_on = false, mpc_arrows = true;
  int camera = 0;
  std::vector<ViewerAction> pending;
  // the mouse: the camera it moves, the scene it picks bodies in
  mjvCamera* cam = nullptr;
  mjvScene* scn = nullptr;
  mjvOption* opt = nullptr;
  double cursor_x = 0.0, cursor_y = 0.0, last_click_s = -1.0;
};

// Double-click: the body under the cursor becomes the tracking camera's target.
void TrackBodyAt(ViewerState* v, GLFWwindow* w) {
  int width, height;
  glfwGetWindowSize(w, &width, &height);
  if (width <= 0 || height <= 0) return;
  const mjModel* m = v->driver->sim().plant().model();
  mjtNum point[3];
  int geom = -1, skin = -1;
  const int body = mjv_select(m, v->driver->sim().plant().data_for_rendering(), v->opt,
                              static_cast<mjtNum>(width) / height, v->cursor_x / width,
                              (height - v->cursor_y) / height, v->scn, point, &geom, &skin);
  if (body <= 0) return;  // the world, or nothing
  v->cam->type = mjCAMERA_TRACKING;
  v->cam->trackbodyid = body;
}

void OnMouseButton(GLFWwindow* w, int button, int act, int) {
  auto* v = static_cast<ViewerState*>(glfwGetWindowUserPointer(w));
  glfwGetCursorPos(w, &v->cursor_x, &v->cursor_y);
  if (button != GLFW_MOUSE_BUTTON_LEFT || act != GLFW_PRESS) return;
  const double now = glfwGetTime();
  if (now - v->last_click_s < kDoubleClickS) {
    TrackBodyAt(v, w);
    v->last_click_s = -1.0;
  } else {
    v->last_click_s = now;
  }
}

void OnCursor(GLFWwindow* w, double x, double y) {
  auto* v = static_cast<ViewerState*>(glfwGetWindowUserPointer(w));
  const double dx = x - v->cursor_x, dy = y - v->cursor_y;
  v->cursor_x = x;
  v->cursor_y = y;
  const auto down = [w](int b) { return glfwGetMouseButton(w, b) == GLFW_PRESS; };
  const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  const int action = MouseAction(down(GLFW_MOUSE_BUTTON_LEFT), down(GLFW_MOUSE_BUTTON_RIGHT),
                                 down(GLFW_MOUSE_BUTTON_MIDDLE), shift);
  int width, height;
  glfwGetWindowSize(w, &width, &height);
  if (action == mjMOUSE_NONE || height <= 0) return;
  mjv_moveCamera(v->driver->sim().plant().model(), action, dx / height, dy / height, v->scn, v->cam);
}

void OnScroll(GLFWwindow* w, double, double yoffset) {
  auto* v = static_cast<ViewerState*>(glfwGetWindowUserPointer(w));
  mjv_moveCamera(v->driver->sim().plant().model(), mjMOUSE_ZOOM, 0.0, kZoomPerScroll * yoffset, v->scn, v->cam);
}

void OnKey(GLFWwindow* w, int key, int, int act, int mods) {
  if (act == GLFW_RELEASE) return;
  auto* v = static_cast<ViewerState*>(glfwGetWindowUserPointer(w));
  const ViewerAction a = ActionForKey(key, mods);
  if (a != ViewerAction::kNone) v->pending.push_back(a);
}

void Apply(ViewerState* v, ViewerAction a, GLFWwindow* w) {
  auto* loco = v->driver->sim().locomotion();
  switch (a) {
    case ViewerAction::kToggleMap:
      v->map_on = !v->map_on;
      for (const auto& p : v->driver->sim().plugins()) p->SetEnabled(v->map_on);
      break;
    case ViewerAction::kToggleLoad: {
      v->load_on = !v->load_on;
      model::LoadParams load = v->scenario.load;
      load.front_leg_mass_scale = v->load_on ? 2.0 : 1.0;
      v->driver->sim().plant().SetLoad(load);
      break;
    }
    case ViewerAction::kFaster: v->command.vx_mps += 0.1; break;
    case ViewerAction::kSlower: v->command.vx_mps -= 0.1; break;
    case ViewerAction::kLeft: v->command.vy_mps += 0.1; break;
    case ViewerAction::kRight: v->command.vy_mps -= 0.1; break;
    case ViewerAction::kTurnLeft: v->command.yaw_rate += 0.2; break;
    case ViewerAction::kTurnRight: v->command.yaw_rate -= 0.2; break;
    case ViewerAction::kStop: v->command = control::VelocityCommand{}; break;
    case ViewerAction::kPause: v->paused = !v->paused; break;
    case ViewerAction::kStep: v->step_once = true; break;
    case ViewerAction::kReset:
      v->driver = std::make_unique<experiment::RunDriver>(v->scenario);
      v->command = v->scenario.locomotion.command;
      v->load_on = v->scenario.load.front_leg_mass_scale != 1.0;
      v->map_on = true;
      return;
    case ViewerAction::kCamera: v->camera = (v->camera + 1) % 4; break;
    case ViewerAction::kMpcForces: v->mpc_arrows = !v->mpc_arrows; break;
    case ViewerAction::kQuit: glfwSetWindowShouldClose(w, 1); break;
    case ViewerAction::kNone: break;
  }
  if (loco) {
    control::VelocityCommand c = v->command;
    c.start_s = 0.0;
    c.ramp_s = 0.0;
    loco->SetCommand(c);
  }
}

// An arrow for force f (N) at p (m), 1 cm per 10 N.
void AddArrow(mjvScene* scn, const Vec3& p, const Vec3& f, const float rgba[4]) {
  if (scn->ngeom >= scn->maxgeom || f.norm() < 1e-3) return;
  mjvGeom* g = scn->geoms + scn->ngeom++;
  const mjtNum size[3] = {0.01, 0.01, 0.01};
  mjv_initGeom(g, mjGEOM_ARROW, size, nullptr, nullptr, rgba);
  const Vec3 q = p + 0.001 * f;
  mjv_makeConnector(g, mjGEOM_ARROW, 0.006, p.x(), p.y(), p.z(), q.x(), q.y(), q.z());
}

}  // namespace

ViewerAction ActionForKey(int key, int mods) {
  const bool shift = mods & GLFW_MOD_SHIFT;
  for (const KeyBinding& b : kBindings) {
    if (b.key == key && (b.mods == GLFW_MOD_SHIFT) == shift) return b.action;
  }
  // keys without a shifted meaning work with shift held too
  for (const KeyBinding& b : kBindings) {
    if (b.key == key && b.mods == 0) return b.action;
  }
  return ViewerAction::kNone;
}

int MouseAction(bool left, bool right, bool middle, bool shift) {
  if (left && !right) return shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  if (right && !left) return shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  if (middle || (left && right)) return mjMOUSE_ZOOM;
  return mjMOUSE_NONE;
}

std::string ViewerKeyHelp() {
  std::string s;
  for (const KeyBinding& b : kBindings) {
    if (*b.help) s += std::string("  ") + b.help + "\n";
  }
  s += "Mouse, as in MuJoCo's simulate:\n"
       "  left drag  rotate the camera (Shift: about the vertical)\n"
       "  right drag pan (Shift: horizontally)\n"
       "  scroll, middle drag  zoom\n"
       "  double-click  track the body under the cursor\n";
  return s;
}

namespace {

constexpr int kPlotPoints = 300;  // one every other frame: about 10 s at 60 frames a second

// The overlay: time, attitude, speed, the compensator's state, the load.
void DrawOverlay(const ViewerState& v, const mjrRect& view, const mjrContext* con) {
  const experiment::ClosedLoop& sim = v.driver->sim();
  const RobotState& s = sim.truth();
  std::string map_state = "none";
  for (const auto& p : sim.plugins()) {
    if (const std::string status = p->Status(s.time_s); !status.empty()) map_state = std::string(p->name()) + ": " + status;
  }
  const experiment::RunResult& run = v.driver->result();
  const std::string status = !run.fall_reason.empty() ? "FELL: " + run.fall_reason + " (Backspace resets)"
                             : v.driver->ended() ? "ENDED (Backspace resets)"
                             : v.paused          ? "PAUSED"
                                                 : "";
  char labels[512], values[512];
  std::snprintf(labels, sizeof(labels), "time\npitch\nroll\nspeed\ncommand\ncompensator\nfront legs\n%s",
                status.c_str());
  std::snprintf(values, sizeof(values), "%.2f s\n%+.2f deg\n%+.2f deg\n%.2f m/s\n%.1f m/s\n%s\nx%.0f\n",
                s.time_s, s.rpy.y() * kDegPerRad, s.rpy.x() * kDegPerRad, s.v_WB.x(),
                v.command.vx_mps, map_state.c_str(), sim.plant().load().front_leg_mass_scale);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, view, labels, values, con);
}

// An empty plot of pitch against simulated time.
void InitPitchPlot(mjvFigure* fig) {
  std::snprintf(fig->title, sizeof(fig->title), "pitch [deg]");
  std::snprintf(fig->xlabel, sizeof(fig->xlabel), "simulated time [s]");
  std::snprintf(fig->xformat, sizeof(fig->xformat), "%%.1f");
  fig->linepnt[0] = 0;
  fig->flg_extend = 1;
}

// Steps the simulation by the wall time since *last (at most 50 ms a frame), or by one
// control period on request while paused; physics steps of dt s.
void Advance(ViewerState* v, std::chrono::steady_clock::time_point* last, double dt) {
  const auto now = std::chrono::steady_clock::now();
  double wall = std::min(0.05, std::chrono::duration<double>(now - *last).count());
  *last = now;
  if (v->paused) wall = v->step_once ? 0.002 : 0.0;
  v->step_once = false;
  for (int i = 0; i < static_cast<int>(wall / dt) && v->driver->Step(); ++i) {
  }
}

// Adds a point to the live pitch plot, which shows the last kPlotPoints.
void PlotPitch(double time_s, double pitch_deg, mjvFigure* fig) {
  int& n = fig->linepnt[0];
  float* xy = fig->linedata[0];
  const auto t = static_cast<float>(time_s);
  if (n > 0 && t < xy[2 * (n - 1)]) n = 0;  // a reset starts the plot over
  if (n == 0 || t > xy[2 * (n - 1)]) {      // nothing new while paused
    if (n == kPlotPoints) {                 // scroll: drop the oldest point
      std::copy(xy + 2, xy + 2 * kPlotPoints, xy);
      --n;
    }
    xy[2 * n] = t;
    xy[2 * n + 1] = static_cast<float>(pitch_deg);
    ++n;
  }
  // the x axis spans the points shown, in seconds
  fig->range[0][0] = xy[0];
  fig->range[0][1] = std::max(xy[2 * (n - 1)], xy[0] + 0.1f);
}

}  // namespace

int RunViewer(const experiment::Scenario& scenario) {
  auto* w = static_cast<GLFWwindow*>(OpenGlWindow(
      1200, 800, true, "The viewer needs a display; `render` works offscreen under `xvfb-run -a`"));
  glfwSwapInterval(1);

  ViewerState v;
  v.scenario = scenario;
  v.driver = std::make_unique<experiment::RunDriver>(scenario);
  v.command = scenario.locomotion.command;
  v.load_on = scenario.load.front_leg_mass_scale != 1.0;
  glfwSetWindowUserPointer(w, &v);
  glfwSetKeyCallback(w, OnKey);
  glfwSetMouseButtonCallback(w, OnMouseButton);
  glfwSetCursorPosCallback(w, OnCursor);
  glfwSetScrollCallback(w, OnScroll);

  const mjModel* m = v.driver->sim().plant().model();  // a reset rebuilds the same model
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  mjvFigure fig;
  mjv_defaultScene(&scn);
  mjv_defaultCamera(&cam);
  mjv_defaultOption(&opt);
  mjr_defaultContext(&con);
  mjv_defaultFigure(&fig);
  v.cam = &cam;
  v.scn = &scn;
  v.opt = &opt;
  mjv_makeScene(m, &scn, 4000);
  mjr_makeContext(m, &con, mjFONTSCALE_150);
  opt.flags[mjVIS_CONTACTFORCE] = 1;
  InitPitchPlot(&fig);
  const char* kCameras[] = {"track", "side", "front", "free"};
  int aimed = -1;

  const double dt = scenario.plant.physics_dt_s;
  auto last = std::chrono::steady_clock::now();
  int frame = 0;
  while (!glfwWindowShouldClose(w)) {
    for (ViewerAction a : v.pending) Apply(&v, a, w);
    v.pending.clear();
    Advance(&v, &last, dt);
    const experiment::ClosedLoop& sim = v.driver->sim();
    const RobotState& s = sim.truth();
    m = sim.plant().model();
    if (v.camera != aimed) {
      AimCamera(m, v.driver->sim().robot().index.body_id, kCameras[v.camera], 1.5, &cam);
      aimed = v.camera;
    }
    mjv_updateScene(m, v.driver->sim().plant().data_for_rendering(), &opt, nullptr, &cam, mjCAT_ALL, &scn);
    if (v.mpc_arrows && sim.locomotion()) {
      const float blue[4] = {0.2f, 0.4f, 1.0f, 1.0f};
      for (int leg = 0; leg < kNumLegs; ++leg) {
        AddArrow(&scn, s.p_WF[leg], sim.locomotion()->mpc_forces()[leg], blue);
      }
    }
    int width, height;
    glfwGetFramebufferSize(w, &width, &height);
    const mjrRect view = {0, 0, width, height};
    mjr_render(view, &scn, &con);

    DrawOverlay(v, view, &con);
    if (frame++ % 2 == 0) PlotPitch(s.time_s, s.rpy.y() * kDegPerRad, &fig);
    const mjrRect plot = {width - width / 3, 0, width / 3, height / 4};
    mjr_figure(plot, &fig, &con);
    glfwSwapBuffers(w);
    glfwPollEvents();
  }
  mjr_freeContext(&con);
  mjv_freeScene(&scn);
  glfwDestroyWindow(w);
  glfwTerminate();
  return 0;
}

}  // namespace mmc::app
