// A CSV log with a fixed header and preallocated rows of doubles.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace mmc::sim {

class CsvLog {
 public:
  // Opens `path` and writes the header; throws std::runtime_error if it cannot.
  CsvLog(const std::string& path, std::vector<std::string> columns);

  // Writes one row; its size must match the header.
  void Write(const std::vector<double>& row);

 private:
  std::ofstream out_;
  std::vector<std::string> columns_;
};

}  // namespace mmc::sim
