// MIT's simulator dynamics as a plant engine (sim/engine.h): Cheetah-Software's
// DynamicsSimulator on its own Mini Cheetah model, with its spine boards, actuator model
// and VectorNav IMU simulator, stepped through the plant bridge (MMC_Controller/sim_plant.h)
// in Cheetah-Software's joint convention (mit/conventions.h). Its ground is a plane with the
// scenario's friction, and the slopes' boxes of model::SlopeBoxes. It shows itself as the
// robot's MJCF, loaded the same way and posed in its state; that model's centre of mass is
// the one the ground's moment is taken about.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "common/config.h"
#include "model/load.h"
#include "model/robot_description.h"
#include "model/scene.h"
#include "sim/engine.h"

namespace mmc::mit {

// The `mit` plant's own section (`mit_plant`): its IMU's noise, each reading uniform in
// [-a, a] as MIT's simulator draws it (its published simulator-defaults by default), and
// the ground's restitution.
struct MitPlantParams {
  double imu_gyro_noise_rad_s = 0.005;
  double imu_accel_noise_mps2 = 0.005;
  double imu_quat_noise_rad = 0.003;
  double restitution = 0.0;

  template <class V>
  void Visit(V& v) {
    v("imu_gyro_noise_rad_s", imu_gyro_noise_rad_s, Range{0.0, 1.0}, SensorSpec(kRadianPerSecond));
    v("imu_accel_noise_mps2", imu_accel_noise_mps2, Range{0.0, 10.0}, SensorSpec(kMeterPerSecondSquared));
    v("imu_quat_noise_rad", imu_quat_noise_rad, Range{0.0, 0.2}, SensorSpec(kRadian));
    v("restitution", restitution, Range{0.0, 1.0}, kUnitless);
  }
};

struct MitEngineSetup {
  std::string source;  // names the scenario in errors
  const mjModel* nominal = nullptr;
  const model::RobotDescription* robot = nullptr;
  const model::LoadParams* load = nullptr;
  double physics_dt_s = 0.0005;
  double contact_threshold_n = 1.0;  // a foot is in contact above this normal force, N
  const model::TerrainParams* terrain = nullptr;  // the ground: its friction and slopes
  std::uint64_t seed = 1;            // the IMU noise's
};

// Throws ConfigError naming `source` when the build has no Cheetah-Software.
std::unique_ptr<sim::Engine> MakeMitEngine(const MitPlantParams& p, const MitEngineSetup& setup);

}  // namespace mmc::mit
