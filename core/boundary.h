// Boundary loads and constraints that act per element type (seed Fig. 7):
//   type 1 base plate (immovable), type 2 loading plate (weight scaled to give the vertical
//   stress, prescribed shear motion), types 3/4 side elements loaded by the cell pressure
//   (eq. 4). Type 0 is an interior element.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>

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
  // The loading plate is rigid, as the laboratory's top cap: its elements translate together
  // with the plate's velocity (their momentum-weighted mean), which the total force on them
  // changes, and do not spin. Without it each heavy plate element (weight_factor of a thousand)
  // is a grain of its own and punches down between the grains below.
  bool plate_rigid = false;

  // The closed boundary is made of these elements, so the water's boundary moves with them (as
  // the membrane and the platen of the laboratory test): each side and loading-plate element
  // adds to the pore volume of its cells its pass-on area times its outward travel (State::travel,
  // zeroed when the test begins), shared among the cells by its volume pieces. An undrained
  // specimen then keeps its volume: a side element pushed out by u > P_c makes room for water and
  // u falls; the plate pressed down raises u in every cell below it. The pass-on forces are then
  // exactly -dE/dx of the water's stored energy (dE = -sum_c u_c dPV_c), as the cut-face forces
  // of pore_force.cpp are, so the coupling cannot pump energy into the boundary. Without it a
  // side element feels u but its motion changes no cell's water, and one pushed out by u > P_c
  // leaves the specimen.
  bool moving_water_boundary = false;
  // The plate's vertical travel at which its share of that volume is zero (where it was when the
  // top closed and the plate began to pass u on), m.
  double plate_travel_reference = 0.0;
};

// The area over which a boundary element passes the excess pore pressure on, and the axis and
// sign of its outward normal: type 3 pi r^2 along -y, type 4 pi r^2 along +y (with
// side_pressure and pass_pore_pressure), type 2 pi r^2 * plate_area / plate_projected_area along
// +z (with plate_uplift), from the plate's reference travel. Area 0 for every other element.
struct PassOn {
  double area = 0.0;  // m^2
  int axis = 0;
  double sign = 0.0;  // +1 or -1: the outward direction along axis
  double reference = 0.0;  // travel along axis at which the element displaces no water, m
};
inline PassOn pressurePassOn(const BoundaryModel& b, ElementType t, double r) {
  const double a = std::numbers::pi * r * r;
  if (b.side_pressure && b.pass_pore_pressure) {
    if (t == ElementType::kSideLow) return {a, 1, -1.0};
    if (t == ElementType::kSideHigh) return {a, 1, 1.0};
  }
  if (b.plate_uplift && t == ElementType::kLoadingPlate && b.plate_projected_area > 0.0) {
    return {a * (b.plate_area / b.plate_projected_area), 2, 1.0, b.plate_travel_reference};
  }
  return {};
}

// Holds the prescribed parts of an element's motion (loading plate: x velocity, no spin).
// Called by the integrator after each half kick.
inline void holdPrescribedMotion(const BoundaryModel& b, ElementType t, Vec3& v, Vec3& w) {
  if (b.plate_rigid && t == ElementType::kLoadingPlate) w.setZero();
  if (b.plate_prescribed_x && t == ElementType::kLoadingPlate) {
    v.x() = b.plate_velocity_x;
    w.setZero();
  }
}

struct Model;
struct State;

struct Workspace;

// Adds the prescribed boundary loads (sides and loading-plate uplift above) to State::force.
// The u an element feels is that of its cells weighted by its volume pieces in them (the pore-
// volume stage's, in ws; the centre's cell when there are none), u = 0 without water.
void addBoundaryLoads(const Model& model, State& state, const Workspace& ws);

// The excess pore pressure element i feels, as addBoundaryLoads takes it, Pa.
double elementPorePressure(const Model& model, const State& state, const Workspace& ws, std::size_t i);

}  // namespace qs::core
