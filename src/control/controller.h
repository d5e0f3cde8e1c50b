// The two small interfaces the control layer is built from.
//
// A Controller turns the estimate into joint torques. The owner of the clock calls
// Update at every physics step with the tick; the controller runs each of its stages
// when the tick says that stage's declared Rate is due, and holds its output between.
//
// A Compensator adds to what the locomotion stack commands, at its own declared period:
// a force per stance leg (mapped to joint torques as J^T f by the leg controller), an
// offset of the body's roll/pitch/yaw reference, an acceleration for the planner's model,
// or several. The motor map and the baselines are compensators; the stack sums what they
// return, and a safety stage (compensation/compensator_stack.h) limits the sum.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "common/clock.h"
#include "common/robot_state.h"
#include "common/state_io.h"
#include "control/body_model.h"

namespace mmc::control {

// What the stack tells a compensator besides the estimate. A feed-forward compensator
// needs only `stance` (and the gait's timing); the others say what else they read.
struct CompensatorContext {
  std::array<bool, kNumLegs> stance{};  // which legs the controller has in stance
  double cycle_phase = 0.0;             // where the gait is in its cycle, [0, 1)
  double gait_period_s = 0.0;           // its period, s
  Vec3 v_cmd = Vec3::Zero();            // filtered command: forward, left (m/s), yaw rate (rad/s)
  const BodyModel* body = nullptr;      // the planner's rigid body: the nominal model's belief
  // per leg, in W, the force on the robot the stack commands this tick (the WBIC's, or
  // the MPC's in mpc_only mode), N; zero in swing
  LegVectors f_W = ZeroLegVectors();
};

struct CompensatorOutput {
  // per leg, in B, the force the foot applies to the ground, N; used on stance legs only
  LegVectors f_B = ZeroLegVectors();
  Vec3 rpy_ref_offset = Vec3::Zero();  // added to the body's orientation reference, rad
  // accelerations the planner adds to its model of the body, in W: an estimated
  // disturbance that it then plans against (rad/s^2, m/s^2)
  Vec3 dw_dt_W = Vec3::Zero();
  Vec3 dv_dt_W = Vec3::Zero();

  void SetZero() {
    for (auto& f : f_B) f.setZero();
    rpy_ref_offset.setZero();
    dw_dt_W.setZero();
    dv_dt_W.setZero();
  }
  CompensatorOutput& operator+=(const CompensatorOutput& o) {
    for (int leg = 0; leg < kNumLegs; ++leg) f_B[leg] += o.f_B[leg];
    rpy_ref_offset += o.rpy_ref_offset;
    dw_dt_W += o.dw_dt_W;
    dv_dt_W += o.dv_dt_W;
    return *this;
  }
  bool AllFinite() const;
  template <class A>
  void State(A& ar) {
    ar(f_B)(rpy_ref_offset)(dw_dt_W)(dv_dt_W);
  }
};

// What a compensator reads beyond the estimate and the stance flags, and writes beyond
// per-leg forces: a backend that cannot give or take it refuses the compensator.
enum Uses : std::uint32_t {
  kUsesNothingElse = 0,
  kWritesReferenceOffset = 1u << 0,  // rpy_ref_offset: needs the planner's reference
  kWritesPlannerModel = 1u << 1,     // dw_dt_W, dv_dt_W: needs the planner's model
  kReadsBodyModel = 1u << 2,         // context.body
  kReadsCommandedForces = 1u << 3,   // context.f_W
};

class Compensator {
 public:
  virtual ~Compensator() = default;
  virtual const char* name() const = 0;
  virtual void Reset(const RobotState& s) = 0;
  // Update is called every period_s(); the output is held in between.
  virtual double period_s() const = 0;
  virtual void Update(const RobotState& estimate, const CompensatorContext& context,
                      CompensatorOutput* out) = 0;
  virtual std::unique_ptr<Compensator> Clone() const = 0;
  virtual void SaveState(StateWriter& w) const = 0;
  virtual void RestoreState(StateReader& r) = 0;
};

class CompensatorStack;

class Controller {
 public:
  virtual ~Controller() = default;
  // Starts from the state `s` (the clock restarts at s.time_s).
  virtual void Reset(const RobotState& s) = 0;
  // The joint torque command for this physics step, N m.
  virtual Vec12 Update(const Tick& now, const RobotState& estimate) = 0;
  // The feet the controller believes are firmly on the ground: an estimator's cue.
  virtual std::array<bool, kNumLegs> TrustedFeet() const {
    std::array<bool, kNumLegs> all;
    all.fill(true);
    return all;
  }
  // A controller with its own state estimator (fed the sensors, not `estimate`): its
  // estimate at the last Update; null for the others.
  virtual const RobotState* OwnEstimate() const { return nullptr; }
  // The compensators it runs and their safety stage, or null for none.
  virtual const CompensatorStack* compensators() const { return nullptr; }
  // For a controller whose compensators run outside this process: the forces they
  // applied at the last tick, per leg in B, N, as that process reports them; else null.
  virtual const LegVectors* ExternalCompensation_B() const { return nullptr; }
  // The first stage whose last output holds a NaN or infinity, or empty.
  virtual std::string NonFiniteStage() const { return ""; }
  // A copy with its own state and workspace, sharing only constant model data.
  virtual std::unique_ptr<Controller> Clone() const = 0;
  // Its state for a checkpoint, and back: a restored controller continues bit for bit.
  virtual void SaveState(StateWriter& w) const = 0;
  virtual void RestoreState(StateReader& r) = 0;
};

// SaveState and RestoreState of a Base through Derived's member `template <class A> void
// State(A&)`, the one list of its state.
template <class Derived, class Base>
class WithState : public Base {
 public:
  void SaveState(StateWriter& w) const override {
    const_cast<Derived&>(static_cast<const Derived&>(*this)).State(w);
  }
  void RestoreState(StateReader& r) override { static_cast<Derived&>(*this).State(r); }
};

}  // namespace mmc::control
