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

// The true state, the joints, the contacts, the compensators' summed forces after the
// safety stage, the planned and the actual moments, named after the robot's legs and
// joints; then each compensator's own columns.
std::vector<Signal> StandardSignals(const ClosedLoop& sim);

// Samples its signals into a row at the run's start and then every period_s, and hands
// each row to Emit.
class SignalSampler : public Observer {
 public:
  SignalSampler(std::vector<Signal> signals, double period_s, double physics_dt_s);
  const std::vector<Signal>& signals() const { return signals_; }

  void OnStart(const ClosedLoop& sim) override { Sample(sim); }
  void OnStep(const ClosedLoop& sim, const RunResult& result) override;

 protected:
  virtual void Emit(const std::vector<double>& row) = 0;

 private:
  void Sample(const ClosedLoop& sim);

  std::vector<Signal> signals_;
  Rate rate_;
  std::vector<double> row_;
};

class LogObserver final : public SignalSampler {
 public:
  // Writes dir/log.csv (a header of names; as log.csv.tmp until the run ends) and
  // dir/log.units.json (name -> unit). With resume_bytes, continues a resumed run's log
  // from where its checkpoint left it.
  LogObserver(const std::string& dir, std::vector<Signal> signals, double period_s,
              double physics_dt_s, std::optional<std::uint64_t> resume_bytes = std::nullopt);
  // The rows so far written through to the file; returns its size, bytes.
  std::uint64_t Flush() { return log_->Flush(); }

  void OnEnd(const ClosedLoop& sim, const RunResult& result) override;

 private:
  void Emit(const std::vector<double>& row) override { log_->Write(row); }

  std::unique_ptr<sim::CsvLog> log_;
};

// The same rows kept in memory (the Python module's log), row-major.
class MemoryLog final : public SignalSampler {
 public:
  using SignalSampler::SignalSampler;
  const std::vector<double>& values() const { return values_; }

 private:
  void Emit(const std::vector<double>& row) override { values_.insert(values_.end(), row.begin(), row.end()); }

  std::vector<double> values_;
};

}  // namespace mmc::experiment
