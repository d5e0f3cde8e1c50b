// Cheetah-Software's joint convention against a robot description's. At q = 0 both zero
// legs point down; Cheetah-Software's ab/ad turns about +x and its hip and knee about -y.
// So q_mit = s q, per joint, with s = sign(J_y,abad), sign(J_x,hip), sign(J_x,knee) of the
// leg's Jacobian J = d p_BF / d q at q = 0. The description's leg order (FR, FL, HR, HL,
// by the hips) is Cheetah-Software's.
#pragma once

#include <string>

#include "common/types.h"
#include "model/robot_description.h"

namespace mmc::mit {

// s per joint in the controller's order (+1 or -1): q_mit = s q, qd_mit = s qd and
// tau_mit = s tau.
Vec12 JointSigns(const model::RobotDescription& robot);

// Whether `robot_path` (a robot description) is the shipped Mini Cheetah: the robot
// Cheetah-Software's own model describes.
bool IsMitsRobot(const std::string& robot_path);

}  // namespace mmc::mit
