#include "sim/csv_log.h"

#include <stdexcept>

namespace mmc::sim {

CsvLog::CsvLog(const std::string& path, std::vector<std::string> columns)
    : out_(path), columns_(std::move(columns)) {
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  out_.precision(9);
  for (std::size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << columns_[i];
  out_ << "\n";
}

void CsvLog::Write(const std::vector<double>& row) {
  if (row.size() != columns_.size()) throw std::logic_error("CsvLog: row size != header size");
  for (std::size_t i = 0; i < row.size(); ++i) out_ << (i ? "," : "") << row[i];
  out_ << "\n";
}

}  // namespace mmc::sim
