// A CSV log with a fixed header and preallocated rows of doubles. It is written to
// PATH.tmp, flushed at least once a second of wall time, and renamed to PATH by Close():
// a run that dies leaves the rows of its last second in PATH.tmp, never a PATH that
// looks complete.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "common/atomic_file.h"

namespace mmc::sim {

class CsvLog {
 public:
  // Opens PATH.tmp and writes the header; throws std::runtime_error if it cannot.
  CsvLog(const std::string& path, std::vector<std::string> columns);
  // Continues the log of a resumed run: PATH.tmp (or PATH, if the run had ended) cut back
  // to its first `bytes`, where its checkpoint left it.
  CsvLog(const std::string& path, std::vector<std::string> columns, std::uint64_t bytes);

  // Writes one row; its size must match the header, and every value must be finite
  // (std::runtime_error naming the column otherwise).
  void Write(const std::vector<double>& row);
  // Writes the rows so far through to the file; returns its size, bytes.
  std::uint64_t Flush();
  // Flushes and renames the log into place; later writes are errors.
  void Close();

 private:
  AtomicFile file_;
  std::vector<std::string> columns_;
  std::chrono::steady_clock::time_point last_flush_;
  bool closed_ = false;
};

}  // namespace mmc::sim
