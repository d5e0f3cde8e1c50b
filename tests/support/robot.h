// The shipped Mini Cheetah, loaded once per test binary: its nominal model and description.
#pragma once

#include "common/robot_state.h"
#include "common/rotation.h"
#include "model/robot_description.h"
#include "model/scene.h"

namespace mmc::support {

using LoadedRobot = model::LoadedRobot;

// A state at rest with every leg at leg_q, the feet where the leg chains put them.
inline RobotState StateAt(const model::RobotDescription& robot, const Vec3& leg_q, const Vec3& p_WB,
                          const Vec3& rpy = Vec3::Zero()) {
  RobotState s;
  s.p_WB = p_WB;
  s.rpy = rpy;
  s.R_WB = RotationFromRpy(rpy);
  s.q_WB = Quat(s.R_WB);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    s.q.segment<3>(3 * leg) = leg_q;
    s.p_WF[leg] = p_WB + s.R_WB * robot.legs[leg].FootPosition(leg_q);
    s.contact[leg] = true;
  }
  return s;
}

inline const LoadedRobot& MiniCheetah() {
  static const LoadedRobot r = model::LoadRobot(model::DefaultRobotPath(), {});
  return r;
}

}  // namespace mmc::support
