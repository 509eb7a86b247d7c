#include "app/io/bytes.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace qs::app {

std::string readWholeFile(const std::string& path, const char* what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": " + what + " not found");
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path + ": not a regular file, so not a quicksand " + what);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": " + what + " cannot be read");
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

}  // namespace qs::app
