#include "sim/csv_log.h"

#include <cmath>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mmc::sim {

CsvLog::CsvLog(const std::string& path, std::vector<std::string> columns)
    : file_(path), columns_(std::move(columns)), last_flush_(std::chrono::steady_clock::now()) {
  std::ofstream& out = file_.stream();
  out.precision(9);
  for (std::size_t i = 0; i < columns_.size(); ++i) out << (i ? "," : "") << columns_[i];
  out << "\n";
}

namespace {

// The log file cut back to `bytes`, as PATH.tmp.
std::string CutBack(const std::string& path, std::uint64_t bytes) {
  const std::string temp = path + ".tmp";
  if (!std::filesystem::exists(temp) && std::filesystem::exists(path)) std::filesystem::rename(path, temp);
  if (!std::filesystem::exists(temp) || std::filesystem::file_size(temp) < bytes) {
    throw std::runtime_error(path + ": the log is shorter than its checkpoint says");
  }
  std::filesystem::resize_file(temp, bytes);
  return path;
}

}  // namespace

CsvLog::CsvLog(const std::string& path, std::vector<std::string> columns, std::uint64_t bytes)
    : file_(CutBack(path, bytes), std::ios::app),
      columns_(std::move(columns)),
      last_flush_(std::chrono::steady_clock::now()) {
  file_.stream().precision(9);
}

std::uint64_t CsvLog::Flush() {
  last_flush_ = std::chrono::steady_clock::now();
  return file_.Flush();
}

void CsvLog::Write(const std::vector<double>& row) {
  if (closed_) throw std::logic_error("CsvLog: write after Close");
  if (row.size() != columns_.size()) throw std::logic_error("CsvLog: row size != header size");
  std::ofstream& out = file_.stream();
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (!std::isfinite(row[i])) {
      throw std::runtime_error(file_.path() + ": column '" + columns_[i] + "' is not finite");
    }
    out << (i ? "," : "") << row[i];
  }
  out << "\n";
  const auto now = std::chrono::steady_clock::now();
  if (now - last_flush_ >= std::chrono::seconds(1)) Flush();
}

void CsvLog::Close() {
  if (closed_) return;
  closed_ = true;
  file_.Commit();
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty, no header");
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) t.columns.push_back(name);
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    const char* p = line.data();
    const char* end = p + line.size();
    for (std::size_t k = 0; k < t.columns.size(); ++k) {
      double x = 0.0;
      const auto [next, ec] = std::from_chars(p, end, x);
      const bool last = k + 1 == t.columns.size();
      if (ec != std::errc() || (last ? next != end : next == end || *next != ',')) {
        throw std::runtime_error(path + ": line " + std::to_string(number) + ": expected " +
                                 std::to_string(t.columns.size()) + " numbers separated by commas");
      }
      t.values.push_back(x);
      p = next + 1;
    }
  }
  return t;
}

}  // namespace mmc::sim
