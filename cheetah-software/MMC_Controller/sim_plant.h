// MIT's simulator dynamics, headless, as cheetah-mmc's second plant: Cheetah-Software's
// DynamicsSimulator on MIT's Mini Cheetah model (the torso, three links and three rotors a
// leg), its impulse-based ground contact, its spine-board emulation and actuator model
// between the commanded and the applied torques, and its VectorNav IMU simulator. What its
// `sim` program adds around it (the window, the shared memory, LCM) is left out.
//
// Only plain types cross, in Cheetah-Software's conventions: legs 0 FR, 1 FL, 2 HR, 3 HL;
// joints ab/ad (about +x), hip and knee (about -y), joint-side; the torso's orientation
// as MIT's quaternion (w, x, y, z), whose rotation takes world coordinates into the body's.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace mmc_cs {

// A box of the ground beside the plane at height 0: its centre (m), its full sizes along
// its own axes (m) and its turn about the world's y axis (rad).
struct PlantBox {
  double center[3] = {};
  double size[3] = {};
  double angle_y = 0.0;
};

struct PlantConfig {
  double dt_s = 0.0005;      // one dynamics step
  double friction = 0.8;     // the ground's Coulomb friction
  double restitution = 0.0;  // and its restitution
  std::vector<PlantBox> boxes;
  // the IMU's noise: each reading gets uniform noise in [-a, a] (MIT's vectornav_imu_*)
  double gyro_noise = 0.0, accel_noise = 0.0, quat_noise = 0.0;
  std::uint64_t seed = 0;    // the IMU noise's generator
};

// The load over MIT's masses: each leg's three links' spatial inertias scaled (rotors
// kept), and a point mass fixed in the torso at p_B (m).
struct PlantLoad {
  double leg_scale[4] = {1.0, 1.0, 1.0, 1.0};
  double payload_kg = 0.0;
  double payload_p_B[3] = {0.0, 0.0, 0.0};
};

struct PlantState {
  double p_W[3] = {};                // the torso's origin, m
  double quat_wxyz[4] = {1, 0, 0, 0};
  double omega_B[3] = {}, v_B[3] = {};  // the torso's spatial velocity in its own axes
  double q[12] = {}, qd[12] = {};
  double tau[12] = {};               // what the motors applied in the last step, N m
  double p_foot_W[4][3] = {};        // the feet's contact points
  double f_foot_W[4][3] = {};        // the ground's force on each foot in the last step, N
  // every contact point of the model (the torso's corners, the knees, the feet): where it
  // is and the ground's force on it in the last step
  static constexpr int kMaxContacts = 32;
  int n_contacts = 0;
  double p_contact_W[kMaxContacts][3] = {};
  double f_contact_W[kMaxContacts][3] = {};
};

struct PlantImu {
  float quat_xyzw[4] = {0, 0, 0, 1};  // as MIT's VectorNav data: body to world
  float gyro_B[3] = {}, accel_B[3] = {};
};

class Plant {
 public:
  virtual ~Plant() = default;
  // At rest: the torso at p_W with MIT's quaternion, the joints at q.
  virtual void Reset(const double p_W[3], const double quat_wxyz[4], const double q[12]) = 0;
  virtual void SetLoad(const PlantLoad& load) = 0;
  // One step: tau_cmd (N m) as the legs' feed-forward through the spine boards (enabled,
  // no gains: their torque limits and soft stops stay), the actuator model, joint k
  // delivering torque_fraction[k] of it, a force push_W (N) on the torso's centre of mass,
  // then the dynamics. The IMU is read once, after the step.
  virtual void Step(const double tau_cmd[12], const double torque_fraction[12], const double push_W[3]) = 0;
  virtual const PlantState& state() const = 0;
  virtual const PlantImu& imu() const = 0;
  virtual double total_mass_kg() const = 0;
};

std::unique_ptr<Plant> MakePlant(const PlantConfig& config);

}  // namespace mmc_cs
