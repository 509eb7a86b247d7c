// State: everything that changes during a run and is needed to continue it bit for bit.
// Plain arrays indexed by particle; the tangential spring history lives with the candidate-pair
// list it is aligned to (ContactList), so a saved State resumes with identical forces.
#pragma once

#include <cstdint>
#include <vector>

#include "core/boundary.h"
#include "core/pore_model.h"
#include "core/rng.h"
#include "core/vec.h"

namespace qs::core {

// Candidate pairs (i < j) in compressed rows by i, partners ascending, each with its tangential
// spring displacement xi (m; displacement of j relative to i at the contact, in the contact
// plane). A pair that is not touching has xi = 0. The list is a superset of the touching pairs;
// which superset it is never changes a result, because forces are summed per particle in
// ascending partner order and non-touching pairs contribute nothing. The positions the list was
// built at are kept with it: a resumed run rebuilds it at the step the unbroken run does.
struct ContactList {
  std::vector<std::uint32_t> offset;   // n_particles + 1 row starts
  std::vector<std::uint32_t> partner;  // j of each pair
  std::vector<Vec3> spring;            // xi of each pair, m
  std::vector<Vec3> x_ref;             // positions at the list's build, m

  std::size_t size() const { return partner.size(); }
};

struct State {
  double time = 0.0;        // simulated time, s
  std::int64_t step = 0;    // steps taken

  // Per particle, fixed once created.
  std::vector<double> radius;        // m
  std::vector<double> mass;          // kg
  std::vector<double> inertia;       // moment of inertia of a solid sphere, 0.4*m*r^2, kg m^2
  std::vector<ElementType> type;     // role in the boundary conditions

  // Per particle, changing.
  std::vector<Vec3> x;               // centre, wrapped into the periodic box, m
  std::vector<Vec3> v;               // velocity, m/s
  std::vector<Vec3> w;               // angular velocity, rad/s
  std::vector<Vec3> force;           // total force of the last evaluation, N
  std::vector<Vec3> torque;          // total torque of the last evaluation, N m
  std::vector<Vec3> travel;          // unwrapped displacement since creation (or since a test began), m

  ContactList contacts;              // candidate pairs with tangential springs
  std::vector<Vec3> wall_spring;     // tangential spring per (wall w, particle i) at w*n + i, m

  FluidState fluid;                  // pore water
  Rng rng;                           // for anything random during a run

  std::size_t size() const { return x.size(); }
};

// Appends a particle at rest; mass and inertia from the radius (m) and grain density (kg/m^3).
void addParticle(State& state, const Vec3& x, double radius, double density,
                 ElementType type = ElementType::kInterior);

// Sizes the per-particle and per-wall arrays after particles were added or walls changed,
// clearing the contact history. Call before the first step.
void prepareState(State& state, std::size_t n_walls);

}  // namespace qs::core
