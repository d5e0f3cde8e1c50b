#include "model/scene.h"

#include <cmath>
#include <sstream>

namespace mmc::model {
namespace {

constexpr double kSlopeThickness = 0.2;  // m, thickness of each slope box
constexpr double kPatchHeight = 0.002;    // m, a ground patch's top above the floor
constexpr double kPatchThickness = 0.01;  // m

struct Segment {
  double x0, z0, x1, z1;
};

// Segment i of the slopes: even ones climb from 0, odd ones descend back to 0.
Segment SlopeSegment(const TerrainParams& t, int i) {
  const double rise = t.slope_length_m * std::tan(t.slope_deg / 180.0 * M_PI);
  const double x0 = t.run_in_m + i * t.slope_length_m;
  return i % 2 == 0 ? Segment{x0, 0.0, x0 + t.slope_length_m, rise}
                    : Segment{x0, rise, x0 + t.slope_length_m, 0.0};
}

}  // namespace

std::vector<GroundBox> SlopeBoxes(const TerrainParams& t) {
  std::vector<GroundBox> out;
  if (t.type != TerrainType::kSlopes) return out;
  for (int i = 0; i < t.slope_count; ++i) {
    const Segment s = SlopeSegment(t, i);
    // a box whose top face is the segment: rotate about y, then sink it by half its
    // thickness along the face normal
    const double dx = s.x1 - s.x0, dz = s.z1 - s.z0;
    const double len = std::hypot(dx, dz);
    // a positive rotation about +y tips +x down, so the uphill angle enters negated
    const double angle = std::atan2(dz, dx);
    const double nx = -std::sin(angle), nz = std::cos(angle);
    GroundBox b;
    b.center_m = {0.5 * (s.x0 + s.x1) - nx * 0.5 * kSlopeThickness, 0.0,
                  0.5 * (s.z0 + s.z1) - nz * 0.5 * kSlopeThickness};
    b.half_size_m = {0.5 * len, 2.0, 0.5 * kSlopeThickness};
    b.angle_y_rad = -angle;
    out.push_back(b);
  }
  return out;
}

std::string BuildSceneXml(const TerrainParams& t, const std::string& robot_file) {
  std::ostringstream x;
  x.precision(10);
  x << "<mujoco model=\"mini_cheetah_" << NameOf(t.type, kTerrainTypeNames) << "\">\n"
    << "  <include file=\"" << robot_file << "\"/>\n"
    << "  <visual><headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.6 0.6 0.6\"/>"
    << "<global offwidth=\"1280\" offheight=\"720\"/></visual>\n"
    << "  <asset>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.3 0.35 0.4\" "
       "rgb2=\"0.2 0.25 0.3\" width=\"512\" height=\"512\"/>\n"
    << "    <material name=\"grid\" texture=\"grid\" texrepeat=\"8 8\" reflectance=\"0.1\"/>\n"
    << "    <material name=\"slope\" rgba=\"0.45 0.5 0.4 1\"/>\n"
    << "  </asset>\n"
    << "  <default><default class=\"ground\"><geom contype=\"1\" conaffinity=\"1\" "
       "priority=\"1\" condim=\"3\" friction=\""
    << t.friction << " 0.02 0.01\"/></default></default>\n"
    << "  <worldbody>\n"
    << "    <light pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\"/>\n"
    << "    <geom name=\"floor\" class=\"ground\" type=\"plane\" size=\"0 0 0.05\" "
       "material=\"grid\"/>\n";
  const std::vector<GroundBox> slopes = SlopeBoxes(t);
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    const GroundBox& b = slopes[i];
    x << "    <geom name=\"slope" << i << "\" class=\"ground\" type=\"box\" material=\"slope\" "
      << "size=\"" << b.half_size_m[0] << " " << b.half_size_m[1] << " " << b.half_size_m[2] << "\" pos=\""
      << b.center_m[0] << " " << b.center_m[1] << " " << b.center_m[2] << "\" axisangle=\"0 1 0 " << b.angle_y_rad
      << "\"/>\n";
  }
  for (std::size_t i = 0; i < t.patches.size(); ++i) {
    // a slab whose top is kPatchHeight above the floor: the feet on it touch it alone, and
    // its priority makes its friction theirs
    const GroundPatch& p = t.patches[i];
    x << "    <geom name=\"patch" << i << "\" class=\"ground\" type=\"box\" priority=\"2\" rgba=\"0.75 0.85 0.95 1\" "
      << "friction=\"" << p.friction << " 0.02 0.01\" size=\"" << 0.5 * (p.x_m[1] - p.x_m[0]) << " "
      << 0.5 * (p.y_m[1] - p.y_m[0]) << " " << 0.5 * kPatchThickness << "\" pos=\"" << 0.5 * (p.x_m[0] + p.x_m[1])
      << " " << 0.5 * (p.y_m[0] + p.y_m[1]) << " " << kPatchHeight - 0.5 * kPatchThickness << "\"/>\n";
  }
  x << "  </worldbody>\n</mujoco>\n";
  return x.str();
}

void CheckPatches(const TerrainParams& t, const std::string& source) {
  const double slopes_end = t.run_in_m + t.slope_count * t.slope_length_m;
  for (std::size_t i = 0; i < t.patches.size(); ++i) {
    const GroundPatch& p = t.patches[i];
    const std::string field = source + ": field 'terrain.patches[" + std::to_string(i) + "]";
    for (const auto& [name, r] : {std::pair{"x_m", &p.x_m}, std::pair{"y_m", &p.y_m}}) {
      if (!((*r)[0] < (*r)[1])) throw ConfigError(field + "." + name + "' must run from a lower to a higher value");
    }
    if (t.type == TerrainType::kSlopes && p.x_m[1] > t.run_in_m && p.x_m[0] < slopes_end) {
      throw ConfigError(field + ".x_m' reaches the slopes; allowed: x_m[1] <= " + FormatNumber(t.run_in_m) +
                        " (the run-in) or x_m[0] >= " + FormatNumber(slopes_end) + " (after the last slope)");
    }
  }
}

int TerrainProfile::Pass(double x) const {
  if (!slopes_ || x < t_.run_in_m) return -1;
  const int pass = static_cast<int>(std::floor((x - t_.run_in_m) / (2.0 * t_.slope_length_m)));
  return 2 * pass < t_.slope_count ? pass : -1;
}

TerrainProfile::TerrainProfile(const TerrainParams& t) : t_(t), slopes_(t.type == TerrainType::kSlopes) {}

double TerrainProfile::Height(double x) const {
  const TerrainParams& t = t_;
  if (!slopes_ || x < t.run_in_m) return 0.0;
  // called every physics step for metrics and safety: find the segment, build nothing
  const int i = static_cast<int>(std::floor((x - t.run_in_m) / t.slope_length_m));
  if (i >= t.slope_count) return 0.0;
  const Segment s = SlopeSegment(t, i);
  return s.z0 + (x - s.x0) / (s.x1 - s.x0) * (s.z1 - s.z0);
}

}  // namespace mmc::model
