// Helpers for the app tests: the program's path, a scratch folder, running a command, reading
// a CSV. Tests that need a packed specimen share one cache folder in the build tree, so the
// small demo specimen is packed once per build and reused.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/io/csv_table.h"

namespace qs::app::testing {

inline std::string program() { return std::string(QS_BINARY_DIR) + "/quicksand"; }
inline std::string specimenCache() { return std::string(QS_BINARY_DIR) + "/test-specimens"; }

inline std::string scratch(const std::string& name) {
  const std::string dir = std::string(QS_BINARY_DIR) + "/test-out/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs a shell command; returns its exit code (stdout+stderr into `log` if given).
inline int shell(const std::string& cmd, const std::string& log = "") {
  const std::string full = log.empty() ? cmd : cmd + " > " + log + " 2>&1";
  const int rc = std::system(full.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

using Csv = CsvTable;
inline Csv readCsv(const std::string& path) { return readCsvTable(path); }

}  // namespace qs::app::testing
