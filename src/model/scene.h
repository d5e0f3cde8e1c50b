// Scenes: the robot MJCF plus ground and terrain, built as MJCF text and compiled by
// MuJoCo through a virtual file system, so no file is written.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "common/config.h"
#include "model/mujoco_ptr.h"

namespace mmc::model {

enum class TerrainType { kFlat, kSlopes };
inline constexpr Names<TerrainType, 2> kTerrainTypeNames = {{{TerrainType::kFlat, "flat"},
                                                             {TerrainType::kSlopes, "slopes"}}};

// A patch of the ground with its own friction (ice: 0.2 or less), on flat ground: a
// 2 mm slab whose friction governs the feet on it, over [x_m[0], x_m[1]] x [y_m[0], y_m[1]].
struct GroundPatch {
  std::array<double, 2> x_m = {0.0, 1.0};
  std::array<double, 2> y_m = {-1.0, 1.0};
  double friction = 0.2;

  template <class V>
  void Visit(V& v) {
    v("x_m", x_m, Range{-1000.0, 1000.0}, kWorldMeter, Labels{"from", "to"});
    v("y_m", y_m, Range{-1000.0, 1000.0}, kWorldMeter, Labels{"from", "to"});
    v("friction", friction, Range{0.01, 2.0}, kUnitless);
  }
};

// The terrain under the robot. x is the walking direction.
struct TerrainParams {
  TerrainType type = TerrainType::kFlat;
  double friction = 0.8;        // ground friction coefficient; it governs every contact
  // slopes: after a flat run-in, `slope_count` planar segments alternate between
  // +slope_deg (uphill) and -slope_deg, each `slope_length_m` long in x, forming ridges.
  double slope_deg = 14.0;
  double slope_length_m = 2.0;
  int slope_count = 6;
  double run_in_m = 1.5;        // flat ground before the first slope, from x = 0
  std::vector<GroundPatch> patches;

  template <class V>
  void Visit(V& v) {
    v("type", type, kTerrainTypeNames);
    v("friction", friction, Range{0.05, 2.0}, kUnitless);
    v("slope_deg", slope_deg, Range{0.0, 30.0}, kDegree);
    v("slope_length_m", slope_length_m, Range{0.3, 20.0}, kWorldMeter);
    v("slope_count", slope_count, Range{1, 100}, kCount);
    v("run_in_m", run_in_m, Range{0.0, 50.0}, kWorldMeter);
    v.List("patches", patches);
  }
};

// Throws ConfigError naming the field unless each patch is a rectangle (from < to) on
// flat ground: for slopes, before the first slope or after the last.
void CheckPatches(const TerrainParams& terrain, const std::string& source);

// A box of the ground: its centre in W (m), its half sizes along its own axes (m), and its
// turn about the world's y axis (rad; positive tips its +x end down).
struct GroundBox {
  std::array<double, 3> center_m{};
  std::array<double, 3> half_size_m{};
  double angle_y_rad = 0.0;
};

// The slopes' boxes (none on flat ground): each one's top face is one segment of the
// TerrainProfile, so every engine builds the same ground.
std::vector<GroundBox> SlopeBoxes(const TerrainParams& terrain);

// The MJCF text of a scene that includes `robot_file` (a name in the same directory).
std::string BuildSceneXml(const TerrainParams& terrain, const std::string& robot_file);

// The ground height of a terrain: the surface formula the scene realises (tests hold the
// compiled scene against it with ray casts). For metrics and safety, never the controller.
class TerrainProfile {
 public:
  explicit TerrainProfile(const TerrainParams& terrain);
  // Ground height in m at horizontal position x.
  double Height(double x) const;
  // Which pass over the slopes x is in (a climb and a descent each, counted from the end
  // of the run-in), or -1 before the first, after the last and on flat ground.
  int Pass(double x) const;

 private:
  TerrainParams t_;
  bool slopes_;  // t_.type, decided once
};

}  // namespace mmc::model
