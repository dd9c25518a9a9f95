// A numeric CSV table with a header row (log.csv, timing.csv, summary.csv).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace auvdive {

struct CsvTable {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;  // non-numeric cells are NaN

  bool has(const std::string& name) const { return columns.count(name) > 0; }
  // The column, or throws std::runtime_error naming it and the file.
  const std::vector<double>& at(const std::string& name) const;
  size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
  std::string source;
};

// Reads a CSV file; throws std::runtime_error naming the file and line on
// a ragged row or an unreadable file.
CsvTable read_csv(const std::string& path);

}  // namespace auvdive
