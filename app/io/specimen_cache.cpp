#include "app/io/specimen_cache.h"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include "app/io/checkpoint.h"
#include "core/particles.h"
#include "engine_hash.h"

namespace qs::app {

namespace {

// FNV-1a over a text key built field by field.
struct Key {
  std::string text;
  void add(const char* name, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    text += std::string(name) + "=" + buf + "\n";
  }
  std::uint64_t hash() const {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char ch : text) {
      h ^= ch;
      h *= 1099511628211ULL;
    }
    return h;
  }
};

}  // namespace

std::string specimenCacheFile(const Scenario& s) {
  Key k;
  k.text = specimenFormat() + "\n" + QS_ENGINE_HASH + "\n";
  k.add("order.slabs", core::kOrderSlabs);
  for (int a = 0; a < 3; ++a) k.add("specimen.lattice", s.lattice[a]);
  k.add("specimen.spacing", s.spacing);
  k.add("specimen.radius_mean", s.radius_mean);
  k.add("specimen.radius_sd", s.radius_sd);
  k.add("specimen.radius_min", s.radius_min);
  k.add("specimen.radius_max", s.radius_max);
  k.add("specimen.grain_density", s.grain_density);
  k.text += "specimen.seed=" + std::to_string(s.seed) + "\n";  // all 64 bits
  k.add("contact.youngs_modulus", s.youngs_modulus);
  k.add("contact.poisson_ratio", s.poisson_ratio);
  k.add("contact.damping", s.damping);
  k.add("contact.wall_friction", s.wall_friction);
  k.add("packing.water", s.packing_water);
  k.add("packing.friction", s.packing_friction);
  k.add("packing.bulk_modulus", s.packing_bulk_modulus);
  k.add("packing.permeability", s.packing_permeability);
  k.add("packing.ke_threshold", s.packing_ke_threshold);
  k.add("packing.u_threshold", s.packing_u_threshold);
  k.add("packing.min_time", s.packing_min_time);
  k.add("packing.max_time", s.packing_max_time);
  k.add("time.dt", s.dt);
  k.add("water.density", s.water_density);
  char buf[64];
  std::snprintf(buf, sizeof buf, "packed-%016llx.qs", static_cast<unsigned long long>(k.hash()));
  return s.cache_dir + "/" + buf;
}

Simulation openSimulation(const Scenario& scenario) {
  if (scenario.procedure != Procedure::kPacking) {
    const std::string cache = specimenCacheFile(scenario);
    if (std::filesystem::exists(cache)) {
      const core::State packed = readSpecimen(cache);
      Simulation sim = makeSimulation(scenario, &packed);
      sim.log.insert(sim.log.begin(), "packed specimen from " + cache);
      return sim;
    }
  }
  return makeSimulation(scenario);
}

void cachePackedSpecimen(Simulation& sim) {
  if (!sim.packed_pending) return;
  const std::string file = specimenCacheFile(sim.scenario);
  std::filesystem::create_directories(sim.scenario.cache_dir);
  writeSpecimen(sim.packed, file);
  sim.log.push_back("packed specimen cached in " + file);
  sim.packed_pending = false;
  sim.packed = core::State{};
}

}  // namespace qs::app
