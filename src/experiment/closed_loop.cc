#include "experiment/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "control/stand_up/stand_up.h"
#include "model/load.h"

namespace mmc::experiment {

namespace {

std::unique_ptr<sim::Engine> MakeEngine(const Scenario& s, const model::LoadedRobot& nominal) {
  plants::BuildSetup setup;
  setup.source = s.source;
  setup.nominal = nominal.model.get();
  setup.robot = &nominal.robot;
  setup.terrain = &s.terrain;
  setup.load = &s.load;
  setup.actuator = &s.actuator;
  setup.plant = &s.plant;
  setup.seed = s.seed;
  return plants::Registry::Make(s.plant.engine, s.plants, setup);
}

}  // namespace

ClosedLoop::ClosedLoop(const Scenario& s)
    : scenario_(s),
      nominal_(CompiledRobot(s)),
      controller_model_(model::CopyModel(nominal_.model.get())),
      terrain_(s.terrain),
      plant_(MakeEngine(s, nominal_), robot_, s.load, s.plant, s.seed),
      clock_(s.plant.physics_dt_s) {
  CheckParams(scenario_, s.source);
  for (const compensators::EnabledCompensator& c : compensators::Registry::Enabled(s.compensators)) {
    if (s.controller != ControllerType::kLocomotion) {
      throw ConfigError(s.source + ": field '" + c.switch_field + "' switches on " + c.section +
                        ", which needs controller: locomotion (it is '" +
                        NameOf(s.controller, kControllerTypeNames) + "')");
    }
  }
  for (const model::LoadEvent& e : s.load_events) {
    event_steps_.push_back(std::llround(e.t_s / s.plant.physics_dt_s));
  }
  plant_.Reset(s.initial);
  plant_.ReadState(&truth_);
  estimate_ = truth_;
  const backends::Capabilities backend = BackendCapabilities(s);
  // a backend with its own estimator reads the sensors instead
  if (s.estimator.type == EstimatorType::kKalman && !backend.own_estimator) {
    kalman_ = std::make_unique<control::KalmanEstimator>(s.estimator.kalman, robot_);
    kalman_->Reset(truth_);
  }
  const double dt = s.plant.physics_dt_s;
  if (s.controller == ControllerType::kStandUp) {
    controller_ = std::make_unique<control::StandUp>(s.stand_up, robot_, dt);
  } else if (s.controller == ControllerType::kLocomotion) {
    controller_ = MakeLocomotion(backend);
    loco_ = dynamic_cast<control::LocomotionController*>(controller_.get());
  }
  if (controller_) controller_->Reset(estimate_);
}

namespace {

// What the control::Uses flags `uses` ask for, in words.
std::string UsesInWords(std::uint32_t uses) {
  std::string out;
  for (auto [flag, words] : {std::pair{control::kWritesReferenceOffset, "the planner's reference"},
                             std::pair{control::kWritesPlannerModel, "the planner's model"},
                             std::pair{control::kReadsBodyModel, "the body model"},
                             std::pair{control::kReadsCommandedForces, "the commanded forces"}}) {
    if (uses & flag) out += (out.empty() ? "" : ", ") + std::string(words);
  }
  return out;
}

}  // namespace

std::unique_ptr<control::Controller> ClosedLoop::MakeLocomotion(const backends::Capabilities& backend) {
  const Scenario& s = scenario_;
  const std::string& name = s.locomotion.backend;
  const double dt = s.plant.physics_dt_s;
  // a compensator may ask only for what the backend gives
  for (const compensators::EnabledCompensator& c : compensators::Registry::Enabled(s.compensators)) {
    if (!backend.runs_compensators) {
      throw ConfigError(s.source + ": field '" + c.switch_field + "' switches on " + c.section +
                        ", which locomotion.backend: " + name +
                        " does not run here: its compensators run in the controller's own process, set by that "
                        "process's own parameter file");
    }
    if (const std::uint32_t missing = c.uses & ~backend.compensator_uses) {
      const bool writes = backend.compensator_uses & (control::kWritesReferenceOffset | control::kWritesPlannerModel);
      throw ConfigError(s.source + ": field '" + c.switch_field + "' switches on " + c.section + ", which needs " +
                        UsesInWords(missing) + ", which locomotion.backend: " + name + " does not give" +
                        (writes ? "" : " (a compensator there gives per-leg forces only)"));
    }
  }
  compensators::RunSetup setup;
  setup.source = s.source;
  setup.robot = &robot_;
  setup.physics_dt_s = dt;
  setup.duration_s = s.duration_s;
  setup.stride_s = s.locomotion.gait_period_s;
  setup.metrics_start_s = s.log.metrics_start_s;
  setup.window_settle_s = s.log.window_settle_s;
  setup.load = s.load;
  setup.load_events = s.load_events;
  setup.walking_from_s = backends::Registry::WalkingFromS(name, s.backends);
  plugins_ = compensators::Registry::Make(s.compensators, setup);
  std::vector<std::unique_ptr<control::Compensator>> compensators;
  for (const auto& p : plugins_) compensators.push_back(p->TakeCompensator());
  // the compensators run at the backend's tick
  const double tick_s = backend.compensator_tick_s > 0.0 ? backend.compensator_tick_s : dt;
  std::optional<control::CompensatorStack> stack;
  try {
    stack.emplace(std::move(compensators), control::CompensationLimitsFor(robot_), tick_s);
  } catch (const ConfigError& e) {
    throw ConfigError(s.source + ": with locomotion.backend: " + name + " the compensators run every " +
                      FormatNumber(tick_s) + " s, the controller's tick: " + e.what() +
                      " (set the compensator's period field, e.g. motor_map.deploy_period_s)");
  }
  backends::BuildSetup build;
  build.source = s.source;
  build.robot = &robot_;
  build.locomotion = &s.locomotion;
  build.physics_dt_s = dt;
  build.nominal = nominal_.model.get();
  build.controller_model = controller_model_.get();
  build.controller_knows_load = s.controller_knows_load;
  build.load = &s.load;
  build.ground_truth_estimate = s.estimator.type == EstimatorType::kGroundTruth;
  build.sensors = &sensors_;
  build.truth = &truth_;
  return backends::Registry::Make(name, s.backends, build, std::move(*stack));
}

namespace {

bool Finite(const RobotState& s) {
  return s.p_WB.allFinite() && s.q_WB.coeffs().allFinite() && s.R_WB.allFinite() &&
         s.rpy.allFinite() && s.v_WB.allFinite() && s.v_B.allFinite() && s.w_WB.allFinite() &&
         s.w_B.allFinite() && s.q.allFinite() && s.qd.allFinite() && s.tau.allFinite() &&
         std::all_of(s.p_WF.begin(), s.p_WF.end(), [](const Vec3& p) { return p.allFinite(); });
}

}  // namespace

void ClosedLoop::Step() {
  if (diverged_) return;
  const Tick now = clock_.Now();
  const auto diverge = [&](std::string component) {
    diverged_ = Divergence{std::move(component), now.time_s};
  };
  // the plant's load changes at its events' steps; the controller is not told
  while (next_event_ < event_steps_.size() && now.index >= event_steps_[next_event_]) {
    plant_.SetLoad(scenario_.load_events[next_event_].load);
    ++next_event_;
  }
  if (!scenario_.push_events.empty()) ApplyPushes(now.time_s);
  // what the controller believes: the estimate from the last sensor reading
  Estimate();
  if (!Finite(estimate_)) return diverge("estimate");
  // the controller's tick: every stage whose rate is due now
  Vec12 tau = controller_ ? controller_->Update(now, estimate_) : Vec12::Zero();
  if (inject_ == "torques") tau[0] = NAN;
  if (controller_) {
    if (std::string stage = controller_->NonFiniteStage(); !stage.empty()) return diverge(stage);
  }
  if (!tau.allFinite()) return diverge("torques");
  // the plant: motor model and physics
  plant_.SetTorqueCommand(tau);
  plant_.Step();
  clock_.Advance();
  RobotState next;
  plant_.ReadState(&next);
  if (inject_ == "state") next.v_WB.x() = NAN;
  inject_.clear();
  if (!Finite(next)) return diverge("state");
  truth_ = next;
}

void ClosedLoop::ApplyPushes(double t_s) {
  Vec3 f_W = Vec3::Zero();
  for (const sim::PushEvent& e : scenario_.push_events) {
    if (t_s < e.t_s || t_s >= e.t_s + e.duration_s) continue;
    const Vec3 f(e.force_n[0], e.force_n[1], e.force_n[2]);
    f_W += e.frame == sim::PushFrame::kBody ? Vec3(truth_.R_WB * f) : f;
  }
  plant_.SetPush(f_W);
}

int ClosedLoop::push_events_started() const {
  // those the last step (its start time) had reached
  const double t_s = static_cast<double>(clock_.Now().index - 1) * clock_.step_s();
  return static_cast<int>(std::count_if(scenario_.push_events.begin(), scenario_.push_events.end(),
                                        [&](const sim::PushEvent& e) { return t_s >= e.t_s; }));
}

Vec3 ClosedLoop::GroundMoment_B() const { return truth_.R_WB.transpose() * plant_.ground_moment_W(); }

Vec3 ClosedLoop::PlannedMoment_B() const {
  if (!loco_) return Vec3::Zero();
  const RobotState& s = estimate_;
  const Vec3 p_com = s.p_WB + s.R_WB * loco_->mpc().com_offset_B();
  Vec3 m_W = Vec3::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) m_W += (s.p_WF[leg] - p_com).cross(loco_->mpc().forces()[leg]);
  return s.R_WB.transpose() * m_W;
}

const LegVectors& ClosedLoop::compensation_f_B() const {
  static const LegVectors kNone = ZeroLegVectors();
  if (const LegVectors* f = controller_ ? controller_->ExternalCompensation_B() : nullptr) return *f;
  const control::CompensatorStack* stack = controller_ ? controller_->compensators() : nullptr;
  return stack ? stack->applied().f_B : kNone;
}

void ClosedLoop::SaveState(StateWriter& w) const {
  w(clock_)(estimate_)(truth_)(sensors_)(next_event_);
  plant_.SaveState(w);
  if (kalman_) w(*kalman_);
  if (controller_) controller_->SaveState(w);
}

void ClosedLoop::RestoreState(StateReader& r) {
  r(clock_)(estimate_)(truth_)(sensors_)(next_event_);
  plant_.RestoreState(r);
  if (kalman_) r(*kalman_);
  if (controller_) controller_->RestoreState(r);
}

void ClosedLoop::Estimate() {
  if (const RobotState* own = controller_ ? controller_->OwnEstimate() : nullptr) {
    // a controller with its own estimator reads the sensors every step
    plant_.ReadSensors(&sensors_);
    estimate_ = *own;
    return;
  }
  if (!kalman_) {
    estimate_ = truth_;
    return;
  }
  // the filter starts at the initial state, then follows each step's sensors
  if (clock_.Now().index == 0) return;
  plant_.ReadSensors(&sensors_);
  const auto trusted = controller_ ? controller_->TrustedFeet() : std::array<bool, kNumLegs>{true, true, true, true};
  kalman_->Update(sensors_, trusted, scenario_.plant.physics_dt_s, &estimate_);
}

}  // namespace mmc::experiment
