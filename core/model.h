// Model: everything fixed for a run (parameters, SI units). Plain data; behaviour lives in free
// functions (step.h). See docs/design.md for the physics each part stands for.
#pragma once

#include <vector>

#include "core/boundary.h"
#include "core/contact_law.h"
#include "core/domain.h"
#include "core/pore_model.h"
#include "core/vec.h"
#include "core/wall.h"

namespace qs::core {

struct Model {
  Domain domain;                          // calculation region and its periodic axes
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);   // acceleration of gravity, m/s^2
  double dt = 1.0e-5;                     // time step, s (checked against stableTimeStep)
  double skin = 0.4e-3;                   // Verlet skin added to r_i + r_j, m
  ContactLaw contact;                     // particle-particle and particle-wall contacts
  std::vector<Wall> walls;                // plane walls
  BoundaryModel boundary;                 // per-type weights, fixed types
  FluidModel fluid;                       // pore water (disabled: dry DEM)
  int n_threads = 0;                      // worker threads; 0 = OpenMP's default
};

}  // namespace qs::core
