// The interactive viewer: the robot in a window with a tracking camera, contact and MPC
// forces as arrows, a status overlay and a live pitch plot over simulated time, driven by
// the keyboard; the mouse moves the camera as in MuJoCo's simulate.
#pragma once

#include <string>

#include "experiment/scenario.h"

namespace mmc::app {

enum class ViewerAction {
  kNone, kToggleMap, kToggleLoad, kFaster, kSlower, kLeft, kRight, kTurnLeft, kTurnRight,
  kStop, kPause, kStep, kReset, kCamera, kMpcForces, kQuit,
};

// The action of a key press (GLFW key codes and modifier bits); kNone for other keys.
ViewerAction ActionForKey(int key, int mods);

// The camera motion (mjtMouse) of a drag with these buttons held, as MuJoCo's simulate
// maps them: left rotates, right pans, middle (or both) zooms; Shift makes rotation and
// panning horizontal.
int MouseAction(bool left, bool right, bool middle, bool shift);

// One line per key and mouse gesture, for --help.
std::string ViewerKeyHelp();

// Opens the window and runs the scenario in real time until it is closed. Throws
// RenderError without a display.
int RunViewer(const experiment::Scenario& s);

}  // namespace mmc::app
