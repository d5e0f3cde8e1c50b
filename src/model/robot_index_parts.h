// The parts of ResolveRobot (robot_index.cc, robot_feet.cc); not for other layers' use.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "model/robot_index.h"

namespace mmc::model {

// The id of the object `name` of `type`, or -1 with a problem naming `field`.
int Id(const mjModel* m, mjtObj type, const std::string& name, const std::string& field, const std::string& source,
       Problems* problems);

// Each leg's foot geom, site and touch sensor (found from the leg's last joint where the
// YAML names none; what the model lacks goes to `add`), by the leg joints' names. False
// when the feet must be found and the joints are not all known: nothing more can be.
bool ResolveFeet(const mjModel* m, const RobotParams& p, const MjcfDocument& doc, const std::vector<std::string>& joints,
                 const std::string& source, Problems* problems, Additions* add, RobotIndex* index);

// The IMU: a site on the torso with the torso's axes, and its gyro, accelerometer and
// orientation sensors.
void ResolveImu(const mjModel* m, const RobotParams& p, const MjcfDocument& doc, const std::string& source,
                Problems* problems, Additions* add, RobotIndex* index);

}  // namespace mmc::model
