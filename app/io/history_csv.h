// history.csv: a History as CSV, one line per row. The column names are the HistoryRow field
// names (sim/history.h); units as listed there and in docs/scenario.md.
#pragma once

#include <cstddef>
#include <string>

#include "app/sim/history.h"

namespace qs::app {

// The CSV header: time,phase,shear_displacement,...,u_j_k_l...,e_j_k_l... (the column names
// are the field names above; units as listed there and in docs/scenario.md).
std::string historyHeader(const History& history);
// One CSV line (no newline) with full precision.
std::string historyLine(const HistoryRow& row);

// The whole file: the header and every row.
std::string historyText(const History& history);

// history.csv of a run: written whole at first (write then rename), then the rows not yet in it
// appended; rewritten whole when the history was restarted (the test's clock went back).
class HistoryFile {
 public:
  HistoryFile(std::string path, const History& h);
  void update(const History& h);

 private:
  void rewrite(const History& h);
  std::string path_;
  std::size_t written_ = 0;
};

}  // namespace qs::app
