#include "core/procedure.h"

#include "core/domain.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace qs::core {

void placeLattice(State& state, const LatticeSpec& spec, Rng& rng) {
  const int nx = 2 * spec.cells[0], ny = 2 * spec.cells[1], nz = 2 * spec.cells[2];
  const std::size_t n = static_cast<std::size_t>(nx) * ny * nz;
  const std::vector<double> r = logNormalRadii(spec.radii, n, rng);
  std::size_t i = 0;
  for (int c = 0; c < nz; ++c) {
    for (int b = 0; b < ny; ++b) {
      for (int a = 0; a < nx; ++a, ++i) {
        const double gap = 0.5 * spec.spacing - r[i];
        if (gap < 0.0) throw std::invalid_argument("lattice spacing smaller than a diameter");
        const double sx = uniform(rng, -gap, gap);
        const double sy = uniform(rng, -gap, gap);
        const Vec3 x = spec.lo + spec.spacing * Vec3(a + 0.5, b + 0.5, c + 0.5) + Vec3(sx, sy, 0.0);
        addParticle(state, x, r[i], spec.grain_density);
      }
    }
  }
}

void assignElementTypes(State& state, const TypeRule& rule) {
  for (std::size_t i = 0; i < state.size(); ++i) {
    const Vec3& x = state.x[i];
    const double r = state.radius[i];
    ElementType t = ElementType::kInterior;
    if (x.z() - r <= rule.base_z + rule.base_tolerance) {
      t = ElementType::kBasePlate;
    } else if (x.z() > rule.plate_level) {
      t = ElementType::kLoadingPlate;
    } else if (x.y() < rule.y_low + rule.y_c) {
      t = ElementType::kSideLow;
    } else if (x.y() > rule.y_high - rule.y_c) {
      t = ElementType::kSideHigh;
    }
    state.type[i] = t;
  }
}

void joinSides(State& state, const TypeRule& rule, std::vector<std::uint32_t>& joined) {
  joined.clear();
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.type[i] != ElementType::kInterior) continue;
    const double y = state.x[i].y();
    if (y < rule.y_low) {
      state.type[i] = ElementType::kSideLow;
    } else if (y > rule.y_high) {
      state.type[i] = ElementType::kSideHigh;
    } else {
      continue;
    }
    joined.push_back(static_cast<std::uint32_t>(i));
  }
}

std::vector<std::uint32_t> surfaceElements(const State& state, const Domain& domain) {
  const PeriodicImage box(domain);
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < state.size(); ++i) {
    bool covered = false;
    for (std::size_t j = 0; j < state.size() && !covered; ++j) {
      if (state.x[j].z() <= state.x[i].z() || j == i) continue;
      Vec3 d = box.image(state.x[j] - state.x[i]);
      d.z() = 0.0;
      const double reach = state.radius[i] + state.radius[j];
      covered = d.squaredNorm() < reach * reach;
    }
    if (!covered) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

double specimenTop(const State& state) {
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < state.size(); ++i) top = std::max(top, state.x[i].z() + state.radius[i]);
  return top;
}

double projectedArea(const State& state, ElementType type) {
  double a = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.type[i] == type) a += std::numbers::pi * state.radius[i] * state.radius[i];
  }
  return a;
}

double typeMass(const State& state, ElementType type) {
  double m = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.type[i] == type) m += state.mass[i];
  }
  return m;
}

double typeVolume(const State& state, ElementType type) {
  double v = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    const double r = state.radius[i];
    if (state.type[i] == type) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  return v;
}

double plateWeightFactor(const State& state, double sigma_v, double plate_area, double g,
                         double water_density) {
  const double m = typeMass(state, ElementType::kLoadingPlate);
  if (!(m > 0.0)) throw std::invalid_argument("the loading plate has no elements");
  return (sigma_v * plate_area / g + water_density * typeVolume(state, ElementType::kLoadingPlate)) / m;
}

}  // namespace qs::core
