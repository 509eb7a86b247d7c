// Plane walls: a point, an inward unit normal and a prescribed velocity (fixed walls have zero).
// A wall pushes on particles on its inward side; it is rigid and has infinite mass.
#pragma once

#include "core/vec.h"

namespace qs::core {

struct Wall {
  Vec3 point = Vec3::Zero();           // a point of the plane at time 0, m
  Vec3 normal = Vec3::UnitZ();         // unit normal pointing into the region, -
  Vec3 velocity = Vec3::Zero();        // prescribed translation velocity, m/s
  bool active = true;                  // inactive walls exert nothing (e.g. y walls after packing)

  // The plane's point at simulated time t (s).
  Vec3 pointAt(double t) const { return point + velocity * t; }
};

}  // namespace qs::core
