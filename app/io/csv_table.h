// A CSV file of numbers with a header line (history.csv, strip.csv, summary files), read whole:
// the validation and the ensembles read the runs' outputs back with it.
#pragma once

#include <string>
#include <vector>

namespace qs::app {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;  // a cell that is not a number reads as NaN
  // The index of a column, -1 if there is none of that name.
  int col(const std::string& name) const;
  // A whole column; throws InputError naming the file when there is none of that name.
  std::vector<double> column(const std::string& name) const;
  std::string path;
};

// Throws InputError when the file cannot be read.
CsvTable readCsvTable(const std::string& path);

}  // namespace qs::app
