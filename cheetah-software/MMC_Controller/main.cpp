// The robot's executable, run as MIT's mit_ctrl is: MIT's controller with the motor map
// beside it.
//   mmc_ctrl m s|r [f] [--parameters FILE] [--map FILE]
// The map's settings come from FILE (default config/mmc-ctrl-parameters.yaml); a
// learning map is saved to the map file (default config/mmc-map.bin) every
// mmc_save_period_s and when the controller stops, each time whole (a new file renamed
// over the old). In simulation, when the simulator host holding the shared memory
// (sim_host.h) goes away, mmc_ctrl saves the map and exits with 0 instead of waiting.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <main_helper.h>

#include "Configuration.h"
#include "MMC_Controller.hpp"
#include "Utilities/SharedMemory.h"
#include "compensators/motor_map/attitude_motor_map.h"
#include "mit/stack_hook.h"
#include "sim_messages.h"

namespace {

struct Files {
  std::string parameters = THIS_COM "config/mmc-ctrl-parameters.yaml";
  std::string map = THIS_COM "config/mmc-map.bin";
};

mmc::compensators::AttitudeMotorMapParams MapParams(MMC_Parameters& p, double dt_s, const Files& files) {
  using mmc::compensators::MapMode;
  mmc::compensators::AttitudeMotorMapParams m;
  const int mode = static_cast<int>(p.mmc_mode);
  m.mode = mode == 1 ? MapMode::kLearn : mode == 2 ? MapMode::kDeploy : MapMode::kNeverEnding;
  const bool recommended = p.mmc_recommended > 0.5;
  m.stance_projection = recommended ? mmc::compensators::StanceProjection::kOwnAxis
                                    : mmc::compensators::StanceProjection::kNone;
  m.output_filter_cycles = p.mmc_output_filter_cycles;
  m.guard_deg = p.mmc_guard_deg;
  m.deploy_period_s = dt_s;  // the controller's tick: the fastest the map can act here
  m.map.seed = static_cast<std::uint64_t>(p.mmc_seed);
  if (p.mmc_load_map > 0.5) m.load_file = files.map;
  return m;
}

// Saves a learning map every `period_s` of controller time, and on request. The map is
// touched under `mutex` only, so that a save from another thread sees it between ticks.
class SavingHook final : public mmc_cs::LegForceHook {
 public:
  SavingHook(mmc_cs::LegForceHook* inner, const mmc::compensators::AttitudeMotorMap* map, double period_s,
             std::string file)
      : inner_(inner), map_(map), period_s_(period_s), file_(std::move(file)) {}
  void Reset(const mmc_cs::HookInput& in) override {
    std::lock_guard<std::mutex> lock(mutex_);
    inner_->Reset(in);
  }
  void Compute(const mmc_cs::HookInput& in, double f_B[4][3]) override {
    std::lock_guard<std::mutex> lock(mutex_);
    inner_->Compute(in, f_B);
    if (period_s_ <= 0.0 || in.time_s < last_save_s_ + period_s_) return;
    last_save_s_ = in.time_s;
    SaveLocked();
  }
  void Save() {
    std::lock_guard<std::mutex> lock(mutex_);
    SaveLocked();
  }

 private:
  void SaveLocked() {
    if (map_->deployed()) return;
    try {
      map_->Save(file_);
    } catch (const std::exception& e) {
      std::printf("[MMC] could not save the map: %s\n", e.what());
    }
  }

  mmc_cs::LegForceHook* inner_;
  const mmc::compensators::AttitudeMotorMap* map_;
  double period_s_;
  std::string file_;
  double last_save_s_ = 0.0;
  std::mutex mutex_;
};

// Watches the simulator host's exclusive lock on the shared memory (every 100 ms): once
// it has been seen held and is then free, the host is gone; the map is saved and the
// process exits. A simulator that takes no lock (MIT's own) is never taken for gone.
void WatchHost(SavingHook* hook) {
  int fd = -1;
  bool seen_held = false;
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (fd < 0 && (fd = shm_open(DEVELOPMENT_SIMULATOR_SHARED_MEMORY_NAME, O_RDONLY, 0)) < 0) continue;
    if (flock(fd, LOCK_SH | LOCK_NB) != 0) {
      seen_held = true;
      continue;
    }
    flock(fd, LOCK_UN);
    if (!seen_held) continue;
    hook->Save();
    std::printf("[MMC] the simulator host has gone; the map is saved; exiting\n");
    std::fflush(stdout);
    _exit(0);
  }
}

// Takes --parameters and --map out of argv; returns false on a malformed option.
bool TakeOptions(int* argc, char** argv, Files* files) {
  int out = 1;
  for (int i = 1; i < *argc; ++i) {
    const bool parameters = std::strcmp(argv[i], "--parameters") == 0, map = std::strcmp(argv[i], "--map") == 0;
    if (!parameters && !map) {
      argv[out++] = argv[i];
      continue;
    }
    if (i + 1 >= *argc) return false;
    (parameters ? files->parameters : files->map) = argv[++i];
  }
  *argc = out;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Files files;
  if (!TakeOptions(&argc, argv, &files)) {
    std::printf("usage: mmc_ctrl m s|r [f] [--parameters FILE] [--map FILE]\n");
    return 2;
  }
  // the hook is set below, before main_helper starts the controller
  auto* controller = new MMC_Controller(nullptr);
  MMC_Parameters& params = controller->mmcParameters();
  try {
    mmc_cs::LoadParameters(&params, files.parameters);
  } catch (const std::runtime_error& e) {
    std::printf("[MMC] %s\n", e.what());
    return 2;
  }
  const double dt_s = 0.002;  // Cheetah-Software's controller_dt on the Mini Cheetah
  std::unique_ptr<mmc::compensators::AttitudeMotorMap> map;
  try {
    map = std::make_unique<mmc::compensators::AttitudeMotorMap>(MapParams(params, dt_s, files));
  } catch (const std::exception& e) {
    std::printf("[MMC] %s: %s\n", files.parameters.c_str(), e.what());
    return 2;
  }
  const mmc::compensators::AttitudeMotorMap* map_view = map.get();
  std::vector<std::unique_ptr<mmc::control::Compensator>> compensators;
  compensators.push_back(std::move(map));
  mmc::control::CompensatorStack stack(
      std::move(compensators), {params.mmc_max_force_n, params.mmc_max_force_rate_n_per_s}, dt_s);
  mmc::mit::StackHook stack_hook(&stack, nullptr, {0, 1, 2, 3});
  SavingHook hook(&stack_hook, map_view, params.mmc_save_period_s, files.map);
  controller->setHook(&hook);
  std::thread(WatchHost, &hook).detach();
  const int rc = main_helper(argc, argv, controller);
  hook.Save();
  return rc;
}
