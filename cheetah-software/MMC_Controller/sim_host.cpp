#include "sim_host.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "ControlParameters/RobotParameters.h"
#include "MIT_UserParameters.h"
#include "SimUtilities/SimulatorMessage.h"
#include "map_display.h"
#include "sim_messages.h"

namespace mmc_cs {
namespace {

constexpr const char* kMemory = DEVELOPMENT_SIMULATOR_SHARED_MEMORY_NAME;
constexpr int kFirstTickTimeoutS = 10;  // MIT's RobotRunner builds its controller then

class Host final : public Bridge {
 public:
  explicit Host(const HostConfig& c) : null_fd_(open("/dev/null", O_WRONLY)) {
    try {
      LoadParameters(&robot_params_, c.robot_parameters);
      LoadParameters(&user_params_, c.user_parameters);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());
    }
    // the host drives the sticks and the mode; a real robot reads its RC
    robot_params_.use_rc = 0;
    robot_params_.cheater_mode = c.cheater_mode ? 1 : 0;
    robot_params_.control_mode = 0;
    lock_fd_ = shm_open(kMemory, O_RDWR | O_CREAT, 0644);
    if (lock_fd_ < 0) throw std::runtime_error(std::string("cannot open shared memory '") + kMemory + "': " + std::strerror(errno));
    if (flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      close(lock_fd_);
      throw std::runtime_error(std::string("another simulator host is using shared memory '") + kMemory +
                               "' on this machine; one host at a time");
    }
    {
      QuietStdout quiet(null_fd_);
      memory_.createNew(kMemory, true);
    }
    memory_().init();
    memory_().simToRobot.robotType = RobotType::MINI_CHEETAH;
    try {
      Connect(c.connect_timeout_s);
      for (auto& kv : robot_params_.collection._map) Send(kv.first, *kv.second, false);
      for (auto& kv : user_params_.collection._map) Send(kv.first, *kv.second, true);
    } catch (...) {
      Close();
      throw;
    }
  }

  ~Host() override { Close(); }

  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;

  void Step(const BridgeInput& in, BridgeCommand* out) override {
    if (in.control_mode != robot_params_.control_mode) {
      robot_params_.control_mode = in.control_mode;
      Send("control_mode", robot_params_.collection.lookup("control_mode"), false);
    }
    SimulatorToRobotMessage& m = memory_().simToRobot;
    ToMessages(in, &m.spiData, &m.vectorNav, &m.cheaterState, &m.gamepadCommand);
    m.mode = SimulatorMode::RUN_CONTROLLER;
    memory_().simulatorIsDone();
    Await(ticks_ == 0 ? kFirstTickTimeoutS : 1,
          "running its tick " + std::to_string(ticks_) + " (" + std::to_string(ticks_ * dt_s()) + " s)");
    ++ticks_;
    FromMessage(memory_().robotToSim.spiCommand, out);
    estimate_.map_active =
        ReadMapForces(memory_().robotToSim.visualizationData, memory_().robotToSim.mainCheetahVisualization.quat,
                      estimate_.f_B);
  }

  const BridgeEstimate& estimate() const override { return estimate_; }
  double dt_s() const override { return robot_params_.controller_dt; }

 private:
  // Tells an attached controller to exit, removes the shared memory and lets go of it.
  void Close() {
    if (connected_) {
      memory_().simToRobot.mode = SimulatorMode::EXIT;
      memory_().simulatorIsDone();
    }
    {
      QuietStdout quiet(null_fd_);
      memory_.closeNew();
    }
    close(lock_fd_);
    if (null_fd_ >= 0) close(null_fd_);
  }

  // MIT's handshake: DO_NOTHING until the controller answers, polled every 10 ms.
  void Connect(double timeout_s) {
    memory_().simToRobot.mode = SimulatorMode::DO_NOTHING;
    memory_().simulatorIsDone();
    std::fprintf(stderr, "[host] waiting for a controller on shared memory '%s' (start `mmc_ctrl m s`)\n", kMemory);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!memory_().tryWaitForRobot()) {
      if (std::chrono::steady_clock::now() > deadline) {
        std::ostringstream why;
        why << "no controller attached to shared memory '" << kMemory << "' within " << timeout_s
            << " s: start `mmc_ctrl m s` on this machine once the host waits";
        throw std::runtime_error(why.str());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    connected_ = true;
    std::fprintf(stderr, "[host] the controller is attached\n");
  }

  // One RUN_CONTROL_PARAMETERS request, acknowledged.
  void Send(const std::string& name, ControlParameter& p, bool user) {
    ControlParameterRequest& request = memory_().simToRobot.controlParameterRequest;
    const ControlParameterResponse& response = memory_().robotToSim.controlParameterResponse;
    request.requestNumber = response.requestNumber + 1;
    request.requestKind =
        user ? ControlParameterRequestKind::SET_USER_PARAM_BY_NAME : ControlParameterRequestKind::SET_ROBOT_PARAM_BY_NAME;
    std::strncpy(request.name, name.c_str(), sizeof(request.name) - 1);
    request.name[sizeof(request.name) - 1] = '\0';
    request.value = p.get(p._kind);
    request.parameterKind = p._kind;
    memory_().simToRobot.mode = SimulatorMode::RUN_CONTROL_PARAMETERS;
    memory_().simulatorIsDone();
    Await(1, "setting its parameter " + name);
    if (response.requestNumber != request.requestNumber) {
      throw std::runtime_error("the controller did not acknowledge its parameter " + name);
    }
  }

  // Waits for the controller's turn to end, up to `seconds` of wall-clock time.
  void Await(int seconds, const std::string& what) {
    for (int i = 0; i < seconds; ++i) {
      if (memory_().waitForRobotWithTimeout()) return;
    }
    connected_ = false;
    const std::string said(memory_().robotToSim.errorMessage);
    throw std::runtime_error("the controller did not answer within " + std::to_string(seconds) + " s while " + what +
                             (said.empty() ? ": it stopped without an error message (see its own output)"
                                           : ": it reported: " + said));
  }

  int null_fd_;
  int lock_fd_ = -1;
  RobotControlParameters robot_params_;
  MIT_UserParameters user_params_;
  SharedMemoryObject<SimulatorSyncronizedMessage> memory_;
  bool connected_ = false;
  long ticks_ = 0;
  BridgeEstimate estimate_;
};

}  // namespace

std::unique_ptr<Bridge> MakeHost(const HostConfig& config) { return std::make_unique<Host>(config); }

}  // namespace mmc_cs
