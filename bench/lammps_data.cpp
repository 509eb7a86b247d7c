#include "bench/lammps_data.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <numeric>
#include <sstream>
#include <vector>

#include "app/sim/error.h"

namespace qs::app {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}
}  // namespace

LammpsData readLammpsData(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the data file");
  LammpsData data;
  std::string line;
  long n_atoms = -1;
  int line_no = 0;
  bool have[3] = {false, false, false};
  auto fail = [&](const std::string& what) {
    throw InputError(path + ":" + std::to_string(line_no) + ": " + what);
  };
  // Header: the first line is a title; then everything up to the first section keyword.
  std::getline(in, line);
  ++line_no;
  std::string section;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line.substr(0, line.find('#')));
    if (t.empty()) continue;
    if (t == "Atoms" || t.rfind("Atoms ", 0) == 0 || t == "Velocities" || t == "Masses") {
      section = t.substr(0, t.find(' '));
      break;
    }
    std::istringstream ss(t);
    if (t.find("atoms") != std::string::npos && t.find("types") == std::string::npos) {
      if (!(ss >> n_atoms) || n_atoms < 0) fail("bad atom count: '" + t + "'");
      continue;
    }
    static const char* kAxes[3][2] = {{"xlo", "xhi"}, {"ylo", "yhi"}, {"zlo", "zhi"}};
    for (int a = 0; a < 3; ++a) {
      if (t.find(kAxes[a][0]) != std::string::npos) {
        double lo, hi;
        if (!(ss >> lo >> hi) || !(hi > lo)) fail("bad box bounds: '" + t + "'");
        data.lo[a] = lo;
        data.hi[a] = hi;
        have[a] = true;
      }
    }
  }
  if (n_atoms < 0) fail("no 'atoms' count in the header");
  for (int a = 0; a < 3; ++a) {
    if (!have[a]) fail("the header lacks the box bounds of axis " + std::string(1, "xyz"[a]));
  }
  // Sections: read Atoms, skip the others.
  std::vector<long> ids;
  auto& pk = data.packing;
  while (!section.empty()) {
    std::string next;
    while (std::getline(in, line)) {
      ++line_no;
      const std::string t = trim(line.substr(0, line.find('#')));
      if (t.empty()) continue;
      if (std::isalpha(static_cast<unsigned char>(t[0]))) {
        next = t.substr(0, t.find(' '));
        break;
      }
      if (section != "Atoms") continue;
      std::istringstream ss(t);
      long id, type;
      double d, rho, x, y, z;
      if (!(ss >> id >> type >> d >> rho >> x >> y >> z)) {
        fail("an Atoms line needs 'id type diameter density x y z', got '" + t + "'");
      }
      if (!(d > 0.0)) fail("atom " + std::to_string(id) + ": diameter " + std::to_string(d) +
                           " is not positive");
      if (!(rho > 0.0)) fail("atom " + std::to_string(id) + ": density " +
                             std::to_string(rho) + " is not positive");
      ids.push_back(id);
      pk.x.emplace_back(x, y, z);
      pk.radius.push_back(0.5 * d);
      pk.density.push_back(rho);
    }
    section = next;
  }
  if (static_cast<long>(pk.x.size()) != n_atoms) {
    throw InputError(path + ": header says " + std::to_string(n_atoms) + " atoms, the Atoms "
                     "section has " + std::to_string(pk.x.size()));
  }
  // Order by atom id so every reader sees the same numbering.
  std::vector<std::size_t> order(ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return ids[a] < ids[b]; });
  core::Packing sorted;
  for (auto k : order) {
    sorted.x.push_back(pk.x[k]);
    sorted.radius.push_back(pk.radius[k]);
    sorted.density.push_back(pk.density[k]);
  }
  data.packing = std::move(sorted);
  return data;
}

}  // namespace qs::app
