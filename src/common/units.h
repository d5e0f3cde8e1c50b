// The physical unit of a parameter, declared beside it in its struct's Visit:
//
//   v("kp_pos", kp_pos, Range{0.0, 1e4}, kPerSecondSquared);
//   v("physics_dt_s", physics_dt_s, Range{1e-5, 0.005}, Fixed(kSecond, "the integrator's step"));
//
// A unit is a dimension, [x] = kg^mass m^length s^time (joint)^joint_inertia, where the
// last factor is the inertia about its axis of the joint an entry belongs to (the joint
// gains: kp = I w^2), with a symbol. Angles are dimensionless (rad, deg). Scaling a scenario
// to another robot (experiment/robot_scaling.h) multiplies every field by its unit's factor
// under dynamic similarity, unless the unit is Fixed: such a field keeps its value, for the
// reason it gives (the experiment's schedule, the world, a sensor's specification, an
// implementation rate). A field of a library whose unit is its host's (a motor map's
// outputs) declares the role kOutputs or kInputs, and the host names the unit of its section.
#pragma once

#include <concepts>
#include <cstdint>
#include <vector>

namespace mmc {

struct Unit {
  double mass = 0, length = 0, time = 0, joint_inertia = 0;  // exponents; halves where a noise has 1/sqrt(s)
  const char* symbol = "1";
  const char* fixed = nullptr;  // not scaled to a robot, and why
  enum class Role : std::uint8_t { kOwn, kInputs, kOutputs } role = Role::kOwn;
};

// `u`, kept at its value when a scenario is scaled to another robot, for the reason `why`.
constexpr Unit Fixed(Unit u, const char* why) {
  u.fixed = why;
  return u;
}

// One unit per entry of a fixed-size list.
using Units = std::vector<Unit>;
template <class U>
concept UnitOrUnits = std::same_as<U, Unit> || std::same_as<U, Units>;

inline constexpr Unit kUnitless{0, 0, 0, 0, "1"};  // a ratio, a weight of ratios
inline constexpr Unit kCount{0, 0, 0, 0, "count"};
inline constexpr Unit kRadian{0, 0, 0, 0, "rad"};
inline constexpr Unit kDegree{0, 0, 0, 0, "deg"};
inline constexpr Unit kKilogram{1, 0, 0, 0, "kg"};
inline constexpr Unit kMeter{0, 1, 0, 0, "m"};
inline constexpr Unit kSecond{0, 0, 1, 0, "s"};
inline constexpr Unit kPerSecond{0, 0, -1, 0, "1/s"};
inline constexpr Unit kPerSecondSquared{0, 0, -2, 0, "1/s^2"};
inline constexpr Unit kHertz{0, 0, -1, 0, "Hz"};
inline constexpr Unit kRadianPerSecond{0, 0, -1, 0, "rad/s"};
inline constexpr Unit kRadianPerSecondSquared{0, 0, -2, 0, "rad/s^2"};
inline constexpr Unit kMeterPerSecond{0, 1, -1, 0, "m/s"};
inline constexpr Unit kMeterPerSecondSquared{0, 1, -2, 0, "m/s^2"};
inline constexpr Unit kSecondPerMeter{0, -1, 1, 0, "s/m"};  // a gain on a velocity, giving a ratio
inline constexpr Unit kNewton{1, 1, -2, 0, "N"};
inline constexpr Unit kNewtonPerSecond{1, 1, -3, 0, "N/s"};
inline constexpr Unit kNewtonMeter{1, 2, -2, 0, "N m"};
inline constexpr Unit kNewtonPerMeter{1, 0, -2, 0, "N/m"};
inline constexpr Unit kNewtonSecondPerMeter{1, 0, -1, 0, "N s/m"};
inline constexpr Unit kNewtonMeterPerRadian{1, 2, -2, 0, "N m/rad"};
inline constexpr Unit kNewtonMeterSecondPerRadian{1, 2, -1, 0, "N m s/rad"};
inline constexpr Unit kKilogramMeterSquared{1, 2, 0, 0, "kg m^2"};
inline constexpr Unit kPerNewtonSquared{-2, -2, 4, 0, "1/N^2"};  // a weight on squared forces
// a weight on a squared acceleration, (s^2/m)^2
inline constexpr Unit kPerAccelerationSquared{0, -2, 4, 0, "s^4/m^2"};
inline constexpr Unit kPerMeterSquared{0, -2, 0, 0, "1/m^2"};
inline constexpr Unit kSecondSquared{0, 0, 2, 0, "s^2"};
inline constexpr Unit kSecondSquaredPerMeterSquared{0, -2, 2, 0, "s^2/m^2"};
// a process noise's density: per sqrt(s)
inline constexpr Unit kMeterPerRootSecond{0, 1, -0.5, 0, "m/sqrt(s)"};
inline constexpr Unit kMeterPerSecondSquaredPerRootSecond{0, 1, -2.5, 0, "m/s^2/sqrt(s)"};
// a joint's stiffness and damping: its inertia times w^2 and w
inline constexpr Unit kJointStiffness{0, 0, -2, 1, "N m/rad"};
inline constexpr Unit kJointDamping{0, 0, -1, 1, "N m s/rad"};
// what many fields keep: the experiment's times, the world's lengths, an implementation's
// rates, a sensor's specification, the robot description's own facts
inline constexpr Unit kScheduleSecond = Fixed(kSecond, "the experiment's schedule");
inline constexpr Unit kRateSecond = Fixed(kSecond, "a rate of the implementation, whole physics steps");
inline constexpr Unit kWorldMeter = Fixed(kMeter, "the world's, not the robot's");
constexpr Unit SensorSpec(Unit u) { return Fixed(u, "the sensor's specification"); }
constexpr Unit RobotFact(Unit u) { return Fixed(u, "the robot's own"); }
// a field in its host's units (SectionUnits)
inline constexpr Unit kInputs{0, 0, 0, 0, "input", nullptr, Unit::Role::kInputs};
inline constexpr Unit kOutputs{0, 0, 0, 0, "output", nullptr, Unit::Role::kOutputs};

// A section's units for its library's roles (Unit::Role), given by the host; a section
// that names none leaves them unresolved, which scaling refuses.
struct SectionUnits {
  Unit inputs = kInputs;
  Unit outputs = kOutputs;
};

}  // namespace mmc
