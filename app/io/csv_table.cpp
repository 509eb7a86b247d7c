#include "app/io/csv_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "app/sim/error.h"

namespace qs::app {

int CsvTable::col(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const int c = col(name);
  if (c < 0) throw InputError(path + ": no column '" + name + "'");
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(c < static_cast<int>(r.size()) ? r[c] : NAN);
  return v;
}

CsvTable readCsvTable(const std::string& path) {
  CsvTable t;
  t.path = path;
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the CSV file");
  std::string line, cell;
  if (!std::getline(in, line)) return t;
  std::stringstream h(line);
  while (std::getline(h, cell, ',')) t.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::vector<double> row;
    while (std::getline(r, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      row.push_back(end != cell.c_str() ? v : NAN);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace qs::app
