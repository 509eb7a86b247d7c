#include "app/io/memory_budget.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "app/sim/error.h"

namespace qs::app {

namespace {

// Measured with /usr/bin/time on `run packing` at lattices 10³, 20³ and 30³ (8 000 to 216 000
// elements): 65 MB plus 1.7 kB per element while the elements are still apart. A dense packing
// holds about twice the contact springs and neighbour pairs, hence 3 kB; a water cell holds some
// twenty doubles of state and workspace, counted as 1 kB.
constexpr std::uint64_t kFixedBytes = 96ull << 20;
constexpr std::uint64_t kBytesPerElement = 3072;
constexpr std::uint64_t kBytesPerCell = 1024;

std::uint64_t readNumber(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word)) return 0;
  if (word == "max") return 0;
  try {
    return std::stoull(word);
  } catch (const std::exception&) {
    return 0;
  }
}

std::string gib(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GiB", static_cast<double>(bytes) / (1ull << 30));
  return buf;
}

}  // namespace

std::uint64_t estimatedBytes(const Scenario& s) {
  // The packing's grid has the default cells over the placed box whatever water.cells says; a
  // test's given cells may be more.
  std::uint64_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    cells *= static_cast<std::uint64_t>(defaultCellCount(2.0 * s.lattice[a] * s.spacing, s.radius_mean));
  }
  if (s.cells[0] > 0 && s.cells[1] > 0 && s.cells[2] > 0) {
    cells = std::max<std::uint64_t>(cells, static_cast<std::uint64_t>(s.cells[0]) * s.cells[1] * s.cells[2]);
  }
  return kFixedBytes + placedElements(s) * kBytesPerElement + cells * kBytesPerCell;
}

std::uint64_t availableBytes() {
  std::uint64_t available = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);) {
    if (line.rfind("MemAvailable:", 0) == 0) {
      std::istringstream in(line.substr(13));
      std::uint64_t kb = 0;
      in >> kb;
      available = kb * 1024;
    }
  }
  const std::uint64_t limit = readNumber("/sys/fs/cgroup/memory.max");
  if (limit > 0) {
    const std::uint64_t used = readNumber("/sys/fs/cgroup/memory.current");
    const std::uint64_t left = limit > used ? limit - used : 0;
    available = available > 0 ? std::min(available, left) : left;
  }
  return available;
}

void checkMemoryFits(const Scenario& s) {
  const std::uint64_t need = estimatedBytes(s);
  const std::uint64_t have = availableBytes();
  if (have == 0 || need <= have) return;
  throw InputError(s.source + ": key 'specimen.lattice' = [" + std::to_string(s.lattice[0]) + ", " +
                   std::to_string(s.lattice[1]) + ", " + std::to_string(s.lattice[2]) + "]: " +
                   std::to_string(placedElements(s)) +
                   " elements would need about " + gib(need) + " of memory; this machine has " + gib(have) +
                   " available (expected a smaller specimen)");
}

}  // namespace qs::app
