// Unmodelled loads, applied to the PLANT's model only. The controller keeps the
// nominal model it was built with and never sees these changes.
#pragma once

#include <array>

#include "common/config.h"
#include "model/mujoco_ptr.h"
#include "model/robot_description.h"

namespace mmc::model {

struct LoadParams {
  // mass and inertia scale of the ab/ad, hip and knee links of FR and FL (rotors are
  // not scaled). The paper's case is 2: 1.238 -> 2.476 kg a leg.
  double front_leg_mass_scale = 1.0;
  double rear_leg_mass_scale = 1.0;   // the same for HR and HL
  // a further scale per leg, in the controller's leg order (common/types.h): one heavy
  // leg is an asymmetric load
  std::array<double, 4> leg_mass_scale = {1.0, 1.0, 1.0, 1.0};
  double payload_kg = 0.0;            // a point mass rigidly fixed to the torso
  std::array<double, 3> payload_pos_m = {0.0, 0.0, 0.0};  // its position in B, m

  template <class V>
  void Visit(V& v) {
    v("front_leg_mass_scale", front_leg_mass_scale, Range{0.1, 10.0}, kUnitless);
    v("rear_leg_mass_scale", rear_leg_mass_scale, Range{0.1, 10.0}, kUnitless);
    v("leg_mass_scale", leg_mass_scale, Range{0.1, 10.0}, kUnitless, Labels{"FR", "FL", "HR", "HL"});
    v("payload_kg", payload_kg, Range{0.0, 20.0}, Fixed(kKilogram, "the experiment's load, as stated"));
    v("payload_pos_m", payload_pos_m, Range{-0.5, 0.5}, Fixed(kMeter, "the experiment's load, as stated"));
  }
};

// A change of the plant's load during a run: from t_s on, the plant carries `load`
// (which replaces the one before it, from the nominal masses up).
struct LoadEvent {
  double t_s = 0.0;
  LoadParams load;

  template <class V>
  void Visit(V& v) {
    v("t_s", t_s, Range{0.0, 1e5}, kScheduleSecond);
    v.Section("load", load);
  }
};

// Scales leg links (by the front or rear scale times the leg's own) and merges the payload into the torso's mass, COM and inertia
// (parallel-axis theorem, re-diagonalised into body_iquat), then recomputes MuJoCo's
// derived constants. Validates `load` first. `scratch`, if given, is an mjData of `plant`
// that mj_setConst may overwrite: a caller that changes loads often passes its own, as a
// fresh mjData for each change grew the process by its size each time (glibc keeps such
// large blocks on its heap once its mmap threshold has risen).
void ApplyLoad(const LoadParams& load, const RobotDescription& robot, mjModel* plant,
               mjData* scratch = nullptr);

// The scale of leg `leg`'s links under `load`: the front or rear scale times the leg's own.
double LegScale(const LoadParams& load, const RobotDescription& robot, int leg);

// Puts `plant`'s inertial quantities back to `unloaded`'s (a model of the same layout),
// then applies `load` (ApplyLoad): a load that changes at run time.
void ReapplyLoad(const LoadParams& load, const RobotDescription& robot, const mjModel* unloaded, mjModel* plant,
                 mjData* scratch);

// Mass in kg of one leg's three links (ab/ad, hip, knee), rotors excluded.
double LegLinkMass(const mjModel* m, const RobotIndex& index, int leg);

// Total mass in kg of every body of the model.
double TotalMass(const mjModel* m);

}  // namespace mmc::model
