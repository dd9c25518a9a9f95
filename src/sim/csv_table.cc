#include "src/sim/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace auvdive {

const std::vector<double>& CsvTable::at(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end()) throw std::runtime_error(source + ": no column '" + name + "'");
  return it->second;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  CsvTable t;
  t.source = path;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file");
  {
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) t.names.push_back(cell);
  }
  std::vector<std::vector<double>*> cols;
  for (const auto& n : t.names) cols.push_back(&t.columns[n]);
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::stringstream ss(line);
    size_t i = 0;
    for (std::string cell; std::getline(ss, cell, ','); ++i) {
      if (i >= cols.size()) break;
      char* end = nullptr;
      double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != '\0') v = std::nan("");
      cols[i]->push_back(v);
    }
    if (i != cols.size()) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + " has " +
                               std::to_string(i) + " cells, the header has " +
                               std::to_string(cols.size()));
    }
  }
  return t;
}

}  // namespace auvdive
