// Boundary loads and constraints that act per element type (seed Fig. 7):
//   type 1 base plate (immovable), type 2 loading plate (weight scaled to give the vertical
//   stress, prescribed shear motion), types 3/4 side elements loaded by the cell pressure
//   (eq. 4). Type 0 is an interior element.
#pragma once

#include <array>
#include <cstdint>

#include "core/vec.h"

namespace qs::core {

enum class ElementType : std::uint8_t {
  kInterior = 0,
  kBasePlate = 1,
  kLoadingPlate = 2,
  kSideLow = 3,   // y(i) < y_0l + y_c
  kSideHigh = 4,  // y(i) > y_0r - y_c
};
inline constexpr int kElementTypeCount = 5;

struct BoundaryModel {
  // Multiplier of the gravitational weight per element type (the loading plate's "unit weight"
  // is raised to apply the vertical stress), -.
  std::array<double, kElementTypeCount> weight_factor = {1.0, 1.0, 1.0, 1.0, 1.0};
  // Elements of this type have their velocity and spin held at zero (the base plate), -.
  std::array<bool, kElementTypeCount> fixed = {false, false, false, false, false};
};

}  // namespace qs::core
