// Fuzzes the load and terrain builders with parameters of the right types and arbitrary
// values (in and out of range, NaN and infinities included): the plant takes the load as
// a load event does at run time and steps once, then the terrain's scene text and ground
// profile are built. Values out of range must end as a ConfigError; an accepted load must
// leave finite masses and a finite state.
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/config.h"
#include "model/load.h"
#include "model/robot_description.h"
#include "model/scene.h"
#include "sim/mujoco_engine.h"

namespace {

// Reads typed values off the input; past its end, zeros.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t Byte() { return at_ < size_ ? data_[at_++] : 0; }
  // Mostly values around the allowed ranges, sometimes any double at all.
  double Number(double lo, double hi) {
    const std::uint8_t kind = Byte();
    if (kind < 16) {
      double raw = 0.0;
      for (std::size_t i = 0; i < sizeof(raw); ++i) reinterpret_cast<std::uint8_t*>(&raw)[i] = Byte();
      return raw;
    }
    const double u = (Byte() * 256.0 + Byte()) / 65535.0;
    return lo - 0.2 * (hi - lo) + 1.4 * (hi - lo) * u;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

const mmc::model::LoadedRobot& Robot() {
  static const mmc::model::LoadedRobot robot =
      mmc::model::LoadRobot(mmc::model::DefaultRobotPath(), mmc::model::TerrainParams{});
  return robot;
}

// One plant for every input: loads change as they do during a run, without allocating.
mmc::sim::Plant& ThePlant() {
  static mmc::sim::Plant plant = mmc::sim::MakeMujocoPlant(
      Robot().model.get(), Robot().robot, mmc::model::LoadParams{}, mmc::sim::ActuatorParams{}, mmc::sim::PlantParams{});
  return plant;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  mmc::model::LoadParams load;
  load.front_leg_mass_scale = in.Number(0.1, 10.0);
  load.rear_leg_mass_scale = in.Number(0.1, 10.0);
  for (double& s : load.leg_mass_scale) s = in.Number(0.1, 10.0);
  load.payload_kg = in.Number(0.0, 20.0);
  for (double& p : load.payload_pos_m) p = in.Number(-0.5, 0.5);
  mmc::model::TerrainParams terrain;
  terrain.type = in.Byte() % 2 ? mmc::model::TerrainType::kSlopes : mmc::model::TerrainType::kFlat;
  terrain.friction = in.Number(0.05, 2.0);
  terrain.slope_deg = in.Number(0.0, 30.0);
  terrain.slope_length_m = in.Number(0.3, 20.0);
  terrain.slope_count = static_cast<int>(in.Byte()) - 10;
  terrain.run_in_m = in.Number(0.0, 50.0);

  mmc::sim::Plant& plant = ThePlant();
  try {
    plant.SetLoad(load);
    const mjModel* m = plant.model();
    for (int b = 0; b < m->nbody; ++b) {
      if (!std::isfinite(m->body_mass[b]) || m->body_mass[b] < 0) std::abort();
    }
    plant.Reset(mmc::sim::InitialPose{});
    plant.Step();
    mmc::RobotState s;
    plant.ReadState(&s);
    if (!s.v_WB.allFinite() || !s.qd.allFinite()) std::abort();
  } catch (const mmc::ConfigError&) {
  }
  try {
    mmc::CheckParams(terrain, "terrain");
    const std::string xml = mmc::model::BuildSceneXml(terrain, "robot.xml");
    if (xml.find("robot.xml") == std::string::npos) std::abort();
    const mmc::model::TerrainProfile profile(terrain);
    for (double x = -1.0; x < 60.0; x += 7.3) {
      if (!std::isfinite(profile.Height(x))) std::abort();
    }
  } catch (const mmc::ConfigError&) {
  }
  return 0;
}
