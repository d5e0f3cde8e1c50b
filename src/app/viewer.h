// The interactive viewer: the robot in a window with a tracking camera, contact and MPC
// forces as arrows, a status overlay and a live pitch plot, driven by the keyboard.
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

// One line per key, for --help.
std::string ViewerKeyHelp();

// Opens the window and runs the scenario in real time until it is closed. Throws
// RenderError without a display.
int RunViewer(const experiment::Scenario& s);

}  // namespace mmc::app
