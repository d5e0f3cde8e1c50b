// The viewer's keys and mouse, without a window: the mappings are plain functions.
#include "app/viewer.h"

#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>
#include <gtest/gtest.h>

namespace mmc::app {
namespace {

TEST(ViewerTest, KeysMapToTheirActions) {
  EXPECT_EQ(ActionForKey(GLFW_KEY_M, 0), ViewerAction::kToggleMap);
  EXPECT_EQ(ActionForKey(GLFW_KEY_L, 0), ViewerAction::kToggleLoad);
  EXPECT_EQ(ActionForKey(GLFW_KEY_UP, 0), ViewerAction::kFaster);
  EXPECT_EQ(ActionForKey(GLFW_KEY_DOWN, 0), ViewerAction::kSlower);
  EXPECT_EQ(ActionForKey(GLFW_KEY_LEFT, 0), ViewerAction::kLeft);
  EXPECT_EQ(ActionForKey(GLFW_KEY_LEFT, GLFW_MOD_SHIFT), ViewerAction::kTurnLeft);
  EXPECT_EQ(ActionForKey(GLFW_KEY_RIGHT, GLFW_MOD_SHIFT), ViewerAction::kTurnRight);
  EXPECT_EQ(ActionForKey(GLFW_KEY_SPACE, 0), ViewerAction::kPause);
  EXPECT_EQ(ActionForKey(GLFW_KEY_N, 0), ViewerAction::kStep);
  EXPECT_EQ(ActionForKey(GLFW_KEY_BACKSPACE, 0), ViewerAction::kReset);
  EXPECT_EQ(ActionForKey(GLFW_KEY_ESCAPE, 0), ViewerAction::kQuit);
  // a key without a shifted meaning works with shift held; others do nothing
  EXPECT_EQ(ActionForKey(GLFW_KEY_M, GLFW_MOD_SHIFT), ViewerAction::kToggleMap);
  EXPECT_EQ(ActionForKey(GLFW_KEY_Q, 0), ViewerAction::kNone);
}

TEST(ViewerTest, DragsMoveTheCameraAsInMujocosSimulate) {
  EXPECT_EQ(MouseAction(true, false, false, false), mjMOUSE_ROTATE_V);
  EXPECT_EQ(MouseAction(true, false, false, true), mjMOUSE_ROTATE_H);
  EXPECT_EQ(MouseAction(false, true, false, false), mjMOUSE_MOVE_V);
  EXPECT_EQ(MouseAction(false, true, false, true), mjMOUSE_MOVE_H);
  EXPECT_EQ(MouseAction(false, false, true, false), mjMOUSE_ZOOM);
  EXPECT_EQ(MouseAction(true, true, false, false), mjMOUSE_ZOOM);
  EXPECT_EQ(MouseAction(false, false, false, true), mjMOUSE_NONE);
}

TEST(ViewerTest, HelpListsEveryDocumentedKey) {
  const std::string help = ViewerKeyHelp();
  for (const char* key : {"M ", "L ", "Up / Down", "Space", "Backspace", "Esc", "Shift+Left", "left drag",
                          "right drag", "scroll", "double-click"}) {
    EXPECT_NE(help.find(key), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace mmc::app
