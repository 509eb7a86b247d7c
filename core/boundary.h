// Boundary loads and constraints that act per element type (seed Fig. 7):
//   type 1 base plate (immovable), type 2 loading plate (weight scaled to give the vertical
//   stress, prescribed shear motion), types 3/4 side elements loaded by the cell pressure
//   (eq. 4). Type 0 is an interior element.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/inputs.h"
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
  // F_c = P_c*pi*r^2, P_c the confining pressure of the step's Inputs.
  bool side_pressure = false;

  // How the water's face next to each boundary passes its pressure on (water_load, per element
  // type; the sides 3, 4 and the loading plate 2 use it). A closed face stops the water, not its
  // pressure: like the membrane and the platen of the laboratory test it passes the excess pore
  // pressure u of the element's cells on (kCellPressure), so that the total stress is shared
  // between skeleton and water: a side element feels F_c = (P_c - u)*pi*r^2, the plate an
  // upward u*plate_area shared among its elements by projected area pi*r_i^2 /
  // plate_projected_area. A face that fixes the pressure (drained, pressure history) lets the
  // water through, and its elements feel that face pressure instead (kFacePressure): the
  // seepage force of the fluid stage already carries the drop from the cells to the face onto
  // the skeleton, so passing the cells' u on as well would count it twice.
  enum class WaterLoad : std::uint8_t { kNone, kCellPressure, kFacePressure };
  std::array<WaterLoad, kElementTypeCount> water_load = {};
  // The face of the water's grid each boundary type faces (-y, +y, +z: 2, 3, 5), -1: none.
  static constexpr std::array<int, kElementTypeCount> kFaceOf = {-1, -1, 5, 2, 3};

  double plate_area = 0.0;            // L_x * L_y of the plate, m^2
  double plate_projected_area = 0.0;  // sum of pi*r^2 over the type-2 elements, m^2
  bool plate_prescribed_x = false;    // at the step's Inputs::plate_velocity_x
  // The loading plate is rigid, as the laboratory's top cap: its elements translate together
  // with the plate's velocity (their momentum-weighted mean), which the total force on them
  // changes, and do not spin. Without it each heavy plate element (weight_factor of a thousand)
  // is a grain of its own and punches down between the grains below.
  bool plate_rigid = false;

  // A closed boundary (kCellPressure) is made of these elements, so the water's boundary moves
  // with them (as the membrane and the platen of the laboratory test): each side and
  // loading-plate element adds to the pore volume of its cells its pass-on area times its
  // outward travel (State::travel, zeroed when the test begins), shared among the cells by its
  // volume pieces. An undrained specimen then keeps its volume: a side element pushed out by
  // u > P_c makes room for water and u falls; the plate pressed down raises u in every cell
  // below it. The boundary's water forces are then exactly -dE/dx of the water's stored energy
  // (dE = -sum_c u_c dPV_c), as the cut-face forces of pore_force.cpp are, so the coupling cannot
  // pump energy into the boundary: the pass-on force along the outward normal, and along every
  // axis the force of the moved volume carried across cell faces (boundary.cpp,
  // movedVolumeForce). Without it a side element feels u but its motion changes no cell's water,
  // and one pushed out by u > P_c leaves the specimen.
  bool moving_water_boundary = false;
  // Per element: its travel along its outward axis at which it displaces no water (where it
  // was when its face closed), m. Empty: zero for every element.
  std::vector<double> water_boundary_reference;
};

// The area over which a boundary element passes the excess pore pressure of its cells on, and
// the axis and sign of its outward normal: type 3 pi r^2 along -y, type 4 pi r^2 along +y (with
// side_pressure), type 2 pi r^2 * plate_area / plate_projected_area along +z, from the plate's
// reference travel; each only where its face is closed (WaterLoad::kCellPressure), from element
// i's reference travel. Area 0 for every other element.
struct PassOn {
  double area = 0.0;  // m^2
  int axis = 0;
  double sign = 0.0;  // +1 or -1: the outward direction along axis
  double reference = 0.0;  // travel along axis at which the element displaces no water, m
};
inline PassOn pressurePassOn(const BoundaryModel& b, ElementType t, double r, std::size_t i) {
  const double a = std::numbers::pi * r * r;
  if (b.water_load[static_cast<int>(t)] != BoundaryModel::WaterLoad::kCellPressure) return {};
  const double ref = b.water_boundary_reference.empty() ? 0.0 : b.water_boundary_reference[i];
  if (b.side_pressure) {
    if (t == ElementType::kSideLow) return {a, 1, -1.0, ref};
    if (t == ElementType::kSideHigh) return {a, 1, 1.0, ref};
  }
  if (t == ElementType::kLoadingPlate && b.plate_projected_area > 0.0) {
    return {a * (b.plate_area / b.plate_projected_area), 2, 1.0, ref};
  }
  return {};
}

// Whether any boundary element takes a load beyond gravity (eq. 4 or the water's pressure).
inline bool hasBoundaryLoads(const BoundaryModel& b) {
  for (BoundaryModel::WaterLoad w : b.water_load) {
    if (w != BoundaryModel::WaterLoad::kNone) return true;
  }
  return b.side_pressure;
}

// Holds the prescribed parts of an element's motion (loading plate: x velocity, no spin).
// Called by the integrator after each half kick.
inline void holdPrescribedMotion(const BoundaryModel& b, const Inputs& in, ElementType t, Vec3& v,
                                 Vec3& w) {
  if (b.plate_rigid && t == ElementType::kLoadingPlate) w.setZero();
  if (b.plate_prescribed_x && t == ElementType::kLoadingPlate) {
    v.x() = in.plate_velocity_x;
    w.setZero();
  }
}

// The weight multiplier of an element type: the model's, and the plate's Inputs on top.
inline double weightFactor(const BoundaryModel& b, const Inputs& in, ElementType t) {
  const double f = b.weight_factor[static_cast<int>(t)];
  return t == ElementType::kLoadingPlate ? f * in.plate_weight_factor : f;
}

struct Model;
struct State;

struct Workspace;

// Adds the prescribed boundary loads (the sides' eq. 4 and the water's load above) to
// State::force. The u an element of a closed face feels is that of its cells weighted by its
// volume pieces in them (the pore-volume stage's, in ws; the centre's cell when there are none),
// u = 0 without water; at a face that fixes the pressure, the face's pressure at state.time.
void addBoundaryLoads(const Model& model, State& state, const Workspace& ws,
                      const Inputs& inputs = Inputs{});

// The excess pore pressure element i feels, as addBoundaryLoads takes it, Pa.
double elementPorePressure(const Model& model, const State& state, const Workspace& ws, std::size_t i);

}  // namespace qs::core
