// Stress in the skeleton from the contact forces (Love-Weber), and the shear force on the base
// plate (seed Fig. 8(d)).
//
// Love-Weber: the mean stress in a volume V of an assembly in equilibrium is
//     sigma_ab = (1/V) * sum_c f_a^c l_b^c,
// the sum over contacts c with the contact force f^c and the branch vector l^c between the two
// centres. With f = force on i from j and d = x_j - x_i (minimum image) a compressed pair has
// f = -F n, d = L n, so sigma = -(1/V) sum f (x) d is positive in compression, the soil-mechanics
// sign used throughout quicksand. Each contact counts with the part of its branch vector that
// lies in the region (the average over planes of the traction across them, so that the region's
// boundary cuts no contact in or out whole): for a region whose faces cross the specimen, the
// vertical stress is then exactly what equilibrium across those planes transmits. (Counting a
// contact whole when its contact point lies in the region read sigma_zz 1-3 % high in the
// 576-element demo, where a region spans a few grains: a contact near the region's top or
// bottom face and carrying more than the mean had its whole branch counted.)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

using Mat3 = Eigen::Matrix3d;

// Region [lo, hi] (m) whose contacts are averaged; its volume is V.
struct StressRegion {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  double volume() const { return (hi - lo).prod(); }
};

// Love-Weber stress (Pa, compression positive) from the particle-particle contacts of the last
// force evaluation (Workspace::pair, pair_touching), each with the part of its branch vector in
// the region. On a periodic axis that the region spans whole, every branch lies in it.
Mat3 contactStress(const Model& model, const State& state, const Workspace& ws,
                   const StressRegion& region);

// Force (N) that the rest of the specimen exerts on the base plate (type 1 elements) through
// particle-particle contacts, from the last force evaluation. Its x component divided by the
// plate area is the base shear stress.
Vec3 basePlateForce(const Model& model, const State& state, const Workspace& ws);

// The normal force (N, >= 0) the elements press against wall k with: per touching element the
// contact law's normal spring and dashpot (contact_force.cpp), no tension, at the current
// positions and velocities. The grains' force on the base of a column.
double wallNormalForce(const Model& model, const State& state, std::size_t k);

// One touching particle-particle contact of the last force evaluation: the pair (i, j), i < j,
// the force on i from j (N) and the branch vector d = x_j - x_i (minimum image, m).
struct ContactForce {
  std::uint32_t i, j;
  Vec3 force;
  Vec3 branch;
};

// The touching contacts of the last force evaluation (Workspace::pair, pair_touching), in the
// contact list's order. Empty when the workspace does not match the state's contact list.
void touchingContacts(const Model& model, const State& state, const Workspace& ws,
                      std::vector<ContactForce>& out);

// The normal force (N, >= 0) element i presses against wall k with (0 when apart): the contact
// law's normal spring and dashpot at the current positions and velocities, no tension.
double wallContactForce(const Model& model, const State& state, std::size_t k, std::size_t i);

// The stress each element carries (Pa, compression positive): Love-Weber over the element's
// share of the specimen,
//     sigma_i = -(1/V_i) sum_c f_c (x) (x_c - x_i),   V_i = (4/3) pi r_i^3 / solid_fraction,
// the sum over its contacts c with the force f_c on it and the contact point x_c, taken on the
// branch at r_i / (r_i + r_j) from x_i (so each branch is split between its two elements), and
// over the walls it touches (normal force at its distance from the wall). Weighted by V_i, the
// elements' tensors sum to V * contactStress over a region holding every branch, with
// V = sum V_i: the specimen's stress is the average of its grains'. Force chains show as the
// grains whose sigma_i exceeds the average several times over.
void grainStress(const Model& model, const State& state, const std::vector<ContactForce>& contacts,
                 double solid_fraction, std::vector<Mat3>& out);

// sigma_v = sigma_zz; p = trace/3.
inline double verticalStress(const Mat3& s) { return s(2, 2); }
inline double meanStress(const Mat3& s) { return s.trace() / 3.0; }

}  // namespace qs::core
