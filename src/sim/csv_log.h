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

// A log read back: its column names and its values, row-major (rows x columns).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<double> values;
};

// Reads a CsvLog's file (a header of names, then rows of numbers). A missing file, a
// row of the wrong length or a field that is not a number throws std::runtime_error
// naming the file and the line.
CsvTable ReadCsv(const std::string& path);

}  // namespace mmc::sim
