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

  // Prescribed-force sides (seed eq. 4): type 3 elements are pushed in +y and type 4 in -y by
  // F_c = P_c*pi*r^2. With pass_pore_pressure the closed side face passes the excess pore
  // pressure u of the element's cell on, like the membrane of the laboratory test:
  // F_c = (P_c - u)*pi*r^2, so the total stress P_c is shared between skeleton and water.
  bool side_pressure = false;
  double confining_pressure = 0.0;  // P_c, Pa
  bool pass_pore_pressure = true;

  // Loading plate (type 2). plate_uplift: the closed top face passes u on as an upward force
  // u*plate_area, shared among the plate's elements by projected area pi*r_i^2 / plate_projected_area
  // (u of each element's own cell). plate_prescribed_x: the plate's x velocity is prescribed
  // (plate_velocity_x, set between steps by the procedure) and its elements do not spin.
  bool plate_uplift = false;
  double plate_area = 0.0;            // L_x * L_y of the plate, m^2
  double plate_projected_area = 0.0;  // sum of pi*r^2 over the type-2 elements, m^2
  bool plate_prescribed_x = false;
  double plate_velocity_x = 0.0;      // m/s over the coming step
};

// Holds the prescribed parts of an element's motion (loading plate: x velocity, no spin).
// Called by the integrator after each half kick.
inline void holdPrescribedMotion(const BoundaryModel& b, ElementType t, Vec3& v, Vec3& w) {
  if (b.plate_prescribed_x && t == ElementType::kLoadingPlate) {
    v.x() = b.plate_velocity_x;
    w.setZero();
  }
}

struct Model;
struct State;

// Adds the prescribed boundary loads (sides and loading-plate uplift above) to State::force.
// Reads the cell pressures of State::fluid when the model's water is enabled (u = 0 otherwise).
void addBoundaryLoads(const Model& model, State& state);

}  // namespace qs::core
