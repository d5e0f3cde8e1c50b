// The robot's executable, run as MIT's mit_ctrl is: MIT's controller with the motor map
// beside it. The map's settings come from config/mmc-ctrl-parameters.yaml; a learning map
// is saved to config/mmc-map.bin every mmc_save_period_s.
#include <cstdio>
#include <memory>
#include <vector>

#include <main_helper.h>

#include "Configuration.h"
#include "MMC_Controller.hpp"
#include "compensators/motor_map/attitude_motor_map.h"
#include "mit/stack_hook.h"

namespace {

constexpr const char* kParameters = THIS_COM "config/mmc-ctrl-parameters.yaml";
constexpr const char* kMapFile = THIS_COM "config/mmc-map.bin";

mmc::compensators::AttitudeMotorMapParams MapParams(MMC_Parameters& p, double dt_s) {
  using mmc::compensators::MapMode;
  mmc::compensators::AttitudeMotorMapParams m;
  const int mode = static_cast<int>(p.mmc_mode);
  m.mode = mode == 1 ? MapMode::kLearn : mode == 2 ? MapMode::kDeploy : MapMode::kNeverEnding;
  const bool recommended = p.mmc_recommended > 0.5;
  m.stance_projection = recommended ? mmc::compensators::StanceProjection::kOwnAxis
                                    : mmc::compensators::StanceProjection::kNone;
  m.output_filter_cycles = recommended ? 1.0 : 0.0;
  m.deploy_period_s = dt_s;  // the controller's tick: the fastest the map can act here
  m.map.seed = static_cast<std::uint64_t>(p.mmc_seed);
  if (p.mmc_load_map > 0.5) m.load_file = kMapFile;
  return m;
}

// Saves a learning map every `period_s` of controller time.
class SavingHook final : public mmc_cs::LegForceHook {
 public:
  SavingHook(mmc_cs::LegForceHook* inner, const mmc::compensators::AttitudeMotorMap* map, double period_s)
      : inner_(inner), map_(map), period_s_(period_s) {}
  void Reset(const mmc_cs::HookInput& in) override { inner_->Reset(in); }
  void Compute(const mmc_cs::HookInput& in, double f_B[4][3]) override {
    inner_->Compute(in, f_B);
    if (period_s_ <= 0.0 || map_->deployed() || in.time_s < last_save_s_ + period_s_) return;
    last_save_s_ = in.time_s;
    try {
      map_->Save(kMapFile);
    } catch (const std::exception& e) {
      std::printf("[MMC] could not save the map: %s\n", e.what());
    }
  }

 private:
  mmc_cs::LegForceHook* inner_;
  const mmc::compensators::AttitudeMotorMap* map_;
  double period_s_;
  double last_save_s_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  // the hook is set below, before main_helper starts the controller
  auto* controller = new MMC_Controller(nullptr);
  MMC_Parameters& params = controller->mmcParameters();
  try {
    params.initializeFromYamlFile(kParameters);
  } catch (const std::exception& e) {
    std::printf("[MMC] %s: %s\n", kParameters, e.what());
    return 1;
  }
  if (!params.isFullyInitialized()) {
    std::printf("[MMC] %s: parameters not set: %s\n", kParameters, params.generateUnitializedList().c_str());
    return 1;
  }
  const double dt_s = 0.002;  // Cheetah-Software's controller_dt on the Mini Cheetah
  auto map = std::make_unique<mmc::compensators::AttitudeMotorMap>(MapParams(params, dt_s));
  const mmc::compensators::AttitudeMotorMap* map_view = map.get();
  std::vector<std::unique_ptr<mmc::control::Compensator>> compensators;
  compensators.push_back(std::move(map));
  mmc::control::CompensatorStack stack(
      std::move(compensators), {params.mmc_max_force_n, params.mmc_max_force_rate_n_per_s}, dt_s);
  mmc::mit::StackHook stack_hook(&stack, nullptr, {0, 1, 2, 3});
  SavingHook hook(&stack_hook, map_view, params.mmc_save_period_s);
  controller->setHook(&hook);
  main_helper(argc, argv, controller);
  return 0;
}
