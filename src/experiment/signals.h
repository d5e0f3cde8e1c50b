// The log's columns, each declared once with its unit and how to read it from the
// simulation, and the observer that writes them to log.csv at log.period_s.
#pragma once

#include <functional>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiment/runner.h"
#include "sim/csv_log.h"

namespace mmc::experiment {

struct Signal {
  std::string name;
  std::string unit;
  std::function<double(const ClosedLoop&)> read;
};

// The true state, the joints, the contacts and the motor map, named after the robot's
// legs and joints.
std::vector<Signal> StandardSignals(const model::RobotDescription& robot);

class LogObserver final : public Observer {
 public:
  // Writes dir/log.csv (a header of names; as log.csv.tmp until the run ends) and
  // dir/log.units.json (name -> unit). With resume_bytes, continues a resumed run's log
  // from where its checkpoint left it.
  LogObserver(const std::string& dir, std::vector<Signal> signals, double period_s,
              double physics_dt_s, std::optional<std::uint64_t> resume_bytes = std::nullopt);
  // The rows so far written through to the file; returns its size, bytes.
  std::uint64_t Flush() { return log_->Flush(); }

  void OnStart(const ClosedLoop& sim) override { Write(sim); }
  void OnStep(const ClosedLoop& sim, const RunResult& result) override;
  void OnEnd(const ClosedLoop& sim, const RunResult& result) override;

 private:
  void Write(const ClosedLoop& sim);

  std::vector<Signal> signals_;
  Rate rate_;
  std::vector<double> row_;
  std::unique_ptr<sim::CsvLog> log_;
};

}  // namespace mmc::experiment
