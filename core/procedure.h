// The seed's procedures as free functions on Model/State (no control flow over time here; the
// app's Simulation decides when each runs):
//  - placeLattice: the specimen preparation's initial grid, eight elements per cell (seed,
//    "Preparation of numerical specimen"), radii log-normal;
//  - assignElementTypes: types 1-4 from the packed specimen (seed Fig. 7);
//  - plateWeightFactor: the loading plate's unit weight scaled for the vertical stress.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/model.h"
#include "core/particles.h"
#include "core/state.h"

namespace qs::core {

// Elements at the corners of a grid of n_x * n_y * n_z cells, two per cell edge, so eight
// elements in each cell: sites at (a + 1/2)*spacing, a = 0..2n-1 per axis, measured from lo.
// Each element is shifted randomly in x and y by at most the free gap (spacing/2 - r) so the
// columns do not fall as a crystal; no two placed elements overlap.
struct LatticeSpec {
  std::array<int, 3> cells = {1, 1, 1};  // grid cells per axis (eight elements each)
  double spacing = 2.0e-3;               // distance between neighbouring sites, m
  Vec3 lo = Vec3::Zero();                // corner of the grid, m
  RadiusDistribution radii;
  double grain_density = 2650.0;         // kg/m^3
};
// Appends the elements (type 0) to the state; draws radii and shifts from rng.
void placeLattice(State& state, const LatticeSpec& spec, Rng& rng);

// Types from a packed specimen (seed Fig. 7). Precedence: base plate, loading plate, sides.
struct TypeRule {
  double base_z = 0.0;         // base wall level, m
  double base_tolerance = 0.0; // element touches the base when z - r <= base_z + tolerance, m
  double plate_level = 0.0;    // centres above this level form the loading plate, m
  double y_low = 0.0;          // y_0l, m
  double y_high = 0.0;         // y_0r, m
  double y_c = 0.0;            // side layer thickness, m
};
void assignElementTypes(State& state, const TypeRule& rule);

// Interior elements whose centres have gone beyond a side (y < y_low or y > y_high: out between
// the side elements, past where the membrane stood) join that side's elements (type 3 or 4):
// the membrane lies outside every grain, so a grain that reaches it is loaded as the rest of it
// (seed eq. 4) and moves the water's boundary from there. The indices that joined go to
// `joined` (cleared first), ascending.
void joinSides(State& state, const TypeRule& rule, std::vector<std::uint32_t>& joined);

// The elements at the bed's free surface: those that no other element covers from above (none
// whose centre is higher and whose disc overlaps theirs in plan, across the periodic axes of
// the domain), ascending. O(n^2): for a specimen's start, not per step.
std::vector<std::uint32_t> surfaceElements(const State& state, const Domain& domain);

// Highest z + r over the elements, m.
double specimenTop(const State& state);
// Sum of pi r^2 over the elements of a type, m^2; sum of mass, kg; sum of volume, m^3.
double projectedArea(const State& state, ElementType type);
double typeMass(const State& state, ElementType type);
double typeVolume(const State& state, ElementType type);

// Weight factor f of the loading plate such that its elements' net weight (f*m*g less the
// buoyancy rho_w*V*g the water puts on them) over the plate area is the vertical stress:
//     f = (sigma_v * A / g + rho_w * V_plate) / m_plate.
double plateWeightFactor(const State& state, double sigma_v, double plate_area, double g,
                         double water_density);

}  // namespace qs::core
