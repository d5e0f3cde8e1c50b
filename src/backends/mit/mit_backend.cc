#include "backends/mit/mit_backend.h"

#include <cmath>
#include <utility>

#include "common/config.h"
#include "mit/conventions.h"

namespace mmc::backends {

void CheckMitStack(const mit::MitSchedule& schedule, const std::vector<std::pair<std::string*, std::string>>& files,
                   const CheckSetup& setup, const std::string& name) {
  const auto refuse = [&](const std::string& field, const std::string& why) {
    throw ConfigError(setup.source + ": field '" + field + "' " + why + " with locomotion.backend: " + name);
  };
  const control::LocomotionParams& l = *setup.locomotion;
  const double period_s = mit::MitTrotPeriod(mit::kMitTickS);
  if (l.gait != control::GaitType::kTrot) refuse("locomotion.gait", "must be trot (MIT's cmpc_gait 9)");
  if (std::abs(l.gait_period_s - period_s) > 1e-9) {
    refuse("locomotion.gait_period_s", "must be " + FormatNumber(period_s) + " (MIT's trot)");
  }
  if (l.gait_duty != 0.5) refuse("locomotion.gait_duty", "must be 0.5 (MIT's trot)");
  if (l.mode != control::LocomotionMode::kWbic) {
    refuse("locomotion.mode", "must be wbic (MIT's use_wbc sits in its user parameters)");
  }
  if (setup.controller_knows_load) refuse("controller_knows_load", "must be false (MIT's model is its own)");
  if (setup.checkpoint_period_s > 0.0) refuse("checkpoint_period_s", "must be 0 (MIT's state cannot be saved)");
  const std::string walk = name + ".walk_at_s";
  if (schedule.walk_at_s <= schedule.stand_at_s) {
    refuse(walk, "must be later than " + name + ".stand_at_s (" + FormatNumber(schedule.stand_at_s) + ")");
  }
  if (setup.safety_arm_after_s < schedule.walk_at_s) {
    refuse("safety.arm_after_s", "must be at least " + walk + " (" + FormatNumber(schedule.walk_at_s) +
                                     "): MIT's start-up lays the robot down before it stands");
  }
  if (setup.metrics_start_s < schedule.walk_at_s) {
    refuse("log.metrics_start_s", "must be at least " + walk + " (" + FormatNumber(schedule.walk_at_s) +
                                      "): before it MIT's controller is still standing up");
  }
  for (std::size_t i = 1; i < schedule.map_switch.size(); ++i) {
    if (schedule.map_switch[i].t_s < schedule.map_switch[i - 1].t_s) {
      refuse(name + ".map_switch[" + std::to_string(i) + "].t_s",
             "must not be earlier than the press before it (" + FormatNumber(schedule.map_switch[i - 1].t_s) + ")");
    }
  }
  for (auto& [file, field] : files) {
    if (file->empty()) continue;
    ResolveBeside(setup.dir, file);
    if (const std::string problem = FileProblem(*file); !problem.empty()) {
      throw ConfigError(setup.source + ": field '" + field + "': '" + *file + "' " + problem);
    }
  }
  if (!mit::IsMitsRobot(setup.robot)) {
    throw ConfigError(setup.source + ": field 'robot' must be the shipped Mini Cheetah with locomotion.backend: " +
                      name + " (MIT's controller carries the Mini Cheetah's own model)");
  }
}

void MitBackend::Check(Params& p, const CheckSetup& setup) {
  CheckMitStack(p.schedule,
                {{&p.robot_parameters, "mit.robot_parameters"},
                 {&p.user_parameters, "mit.user_parameters"},
                 {&p.mmc_parameters, "mit.mmc_parameters"}},
                setup, kName);
}

std::unique_ptr<control::Controller> MitBackend::Make(const Params& p, const BuildSetup& setup,
                                                      control::CompensatorStack stack) {
  return mit::MakeMitLocomotion(*setup.robot, p, *setup.locomotion, setup.ground_truth_estimate, setup.sensors,
                                setup.truth, std::move(stack), setup.physics_dt_s, setup.source);
}

}  // namespace mmc::backends
