// Pore-water model (seed eqs. 1-3): the cell grid, the water's parameters and hydraulic
// boundaries (FluidModel, fixed for a run), and the water's state per cell (FluidState, plain
// data saved with State). The stages that advance it are in pore_water.h; docs/pore_water.md
// explains the formulation.
//
// Cells (j, k, l) are boxes of widths x_a, y_a, z_a on a regular grid; index = j + n_x (k + n_y l).
// On a periodic axis the grid must span the periodic domain exactly, and water leaving the + face
// of the last cell enters the - face of the first. On a bounded axis the first and last cells
// reach out to infinity for the pore-volume count, so a sphere poking out of the grid (into a
// wall, or above the top) still has all of its volume counted.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/boundary.h"
#include "core/domain.h"
#include "core/pore_workspace.h"
#include "core/vec.h"

namespace qs::core {

struct Model;
struct State;
struct Workspace;

struct CellGrid {
  Vec3 origin = Vec3::Zero();                 // lower corner of cell (0,0,0), m
  Vec3 width = Vec3::Constant(1.0e-2);        // x_a, y_a, z_a, m
  Vec3i n = Vec3i::Ones();                    // cells per axis
  std::array<bool, 3> periodic = {false, false, false};  // per axis; must match the domain's

  int count() const { return n.x() * n.y() * n.z(); }
  int index(int j, int k, int l) const { return j + n.x() * (k + n.y() * l); }
  int index(const Vec3i& c) const { return index(c.x(), c.y(), c.z()); }
  // The (j, k, l) of a cell index.
  Vec3i cell(int index) const {
    return Vec3i(index % n.x(), (index / n.x()) % n.y(), index / (n.x() * n.y()));
  }
  // The cell holding x, clamped into the grid on every axis.
  Vec3i cellOf(const Vec3& x) const {
    Vec3i c;
    for (int a = 0; a < 3; ++a) {
      const int i = static_cast<int>(std::floor((x[a] - origin[a]) / width[a]));
      c[a] = std::clamp(i, 0, n[a] - 1);
    }
    return c;
  }
  Vec3 centre(int j, int k, int l) const {
    return origin + Vec3(j + 0.5, k + 0.5, l + 0.5).cwiseProduct(width);
  }
  double cellVolume() const { return width.prod(); }
  // Area of a face normal to axis a, m^2.
  double faceArea(int a) const { return cellVolume() / width[a]; }
};

// A grid of cells about `width` wide over the domain: on x and y the domain's length divided
// into whole cells (exactly, as a periodic axis needs); on z from the domain's floor up to at
// least z_top. Periodicity copied from the domain.
CellGrid coveringGrid(const Domain& domain, double width, double z_top);

// A quantity given at times (ascending; two equal times make a step, the later value applying
// from that time on), linear between them and held at the end values outside them.
// historyValue: its value at t; historyIntegral: its exact integral over [t0, t1] (a volume,
// for a rate in m^3/s), segment by segment, so that a step's water is exactly what the history
// delivers. An empty history is zero.
double historyValue(const std::vector<double>& times, const std::vector<double>& values, double t);
double historyIntegral(const std::vector<double>& times, const std::vector<double>& values,
                       double t0, double t1);

// Hydraulic condition of one face of the region (ignored on periodic axes).
enum class FaceCondition {
  kClosed,           // no flow (undrained)
  kDrained,          // fixed excess pressure values[0] (0 Pa if empty) at the face
  kPressureHistory,  // excess pressure at the face, the history (times, values), Pa
  kInflowHistory,    // volume rate into the region through the face, the history (times,
                     // values), m^3/s (negative: out), shared among the face's cells by area
};

struct FaceBoundary {
  FaceCondition condition = FaceCondition::kClosed;
  std::vector<double> times;   // s, ascending (the histories)
  std::vector<double> values;  // Pa (drained, pressure history) or m^3/s (inflow history)
};

// Drained and pressure-history faces fix the excess pressure at the face (the water passes
// through them); closed and inflow faces fix the flow.
inline bool fixesPressure(const FaceBoundary& face) {
  return face.condition == FaceCondition::kDrained ||
         face.condition == FaceCondition::kPressureHistory;
}

// Excess pressure the face imposes at time t (s), Pa; 0 for a face that fixes the flow.
double facePressure(const FaceBoundary& face, double t);

// Water injected into one cell at the volume rate of a history (times, rates): m^3/s, negative
// for a withdrawal, held at the end values outside the times (end a finite injection with 0).
struct WaterSource {
  Vec3i cell = Vec3i::Zero();  // (j, k, l)
  std::vector<double> times;   // s, ascending
  std::vector<double> rates;   // m^3/s
};
// A source of constant rate over [t_start, t_end] and none outside it.
WaterSource windowSource(const Vec3i& cell, double rate, double t_start, double t_end);

struct FluidModel {
  bool enabled = false;       // false: dry DEM, the pore-water stages are skipped
  CellGrid grid;
  double bulk_modulus = 2.2e9;  // E_w, Pa
  double density = 1000.0;      // rho_w, kg/m^3 (gamma_w = rho_w |g|)
  Vec3 permeability = Vec3::Constant(1.0e-4);  // K_x, K_y, K_z (Darcy's coefficient), m/s

  // Kozeny-Carman: K = K_given * f(n)/f(n_ref), f(n) = n^3/(1-n)^2, n clamped into
  // [0.05, kozeny_porosity_max] so that water-only cells stay finite.
  bool kozeny_carman = false;
  double kozeny_reference_porosity = 0.4;  // n_ref at which K = K_given, -
  double kozeny_porosity_max = 0.9;        // -

  enum class Scheme {
    kImplicit,  // backward Euler, conjugate gradients (stable at any step)
    kExplicit,  // the seed's forward update, sub-cycled to its stable limit automatically
  };
  Scheme scheme = Scheme::kImplicit;
  double solver_tolerance = 1.0e-3;  // implicit: max_c |residual_c| E_w / PV_c, Pa (1 mPa: far below
                                     // the pressures of grains jostling, ~1 Pa; water is conserved
                                     // exactly whatever the tolerance)
  int solver_max_iterations = 5000;  // implicit: conjugate-gradient iterations per step
  double explicit_safety = 0.9;      // explicit: fraction of the stable sub-step used

  std::array<FaceBoundary, 6> faces;  // -x, +x, -y, +y, -z, +z
  std::vector<WaterSource> sources;
  bool centre_rule = false;  // true: a whole sphere counts in its centre's cell (the pre-seed rule)

  // The drag share of the fluid force scales with 1/(1 - n); in nearly empty cells (water above
  // the bed) n is capped here so that a lone grain does not carry a whole cell's gradient, -.
  double force_porosity_max = 0.9;

  // Darcy's law gives the water's discharge relative to the grains. true: the flow through a
  // fixed cell face is that discharge plus the water the grains carry through it, the face's
  // fluid area times the mean velocity of the two cells' grains (pore_pressure.cpp); false: the
  // seed's eq. 3 alone, which drains a consolidating soil 1 + e times too fast.
  bool grain_advection = true;

  // Element types that are not in the water (bit t for ElementType t): a free-draining porous
  // plate above an open top face, as the oedometer's. Their volume is in no cell, they feel
  // buoyancy only and carry no water, so the water drains from the soil's top at the face's
  // pressure instead of through the plate at the soil's permeability.
  std::uint8_t dry_types = 0;
  bool dry(ElementType t) const { return (dry_types >> static_cast<int>(t)) & 1u; }
};

// The solid volume among which a cell's drag is shared (pore_force.cpp): the solid in the cell,
// floored at (1 - force_porosity_max) of its volume for cells that are mostly water, m^3.
inline double dragSharingVolume(const FluidModel& fluid, double pore_volume) {
  const double vc = fluid.grid.cellVolume();
  return std::max(vc - pore_volume, (1.0 - fluid.force_porosity_max) * vc);
}

// Beyond an open (drained or prescribed) face of the region the water is at the face's pressure
// and at rest: a sphere wholly beyond one (a grain thrown out of the bed above a drained top)
// feels buoyancy only and carries no water, as a dry type's element does. (The outer cells reach to infinity for the volumes,
// so without this it would keep the top cell's seepage force however far it rose.)
struct OpenFaces {
  Vec3 lo = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::infinity());
  bool beyond(const Vec3& x, double r) const {
    return (x.array() - r >= hi.array()).any() || (x.array() + r <= lo.array()).any();
  }
};
OpenFaces openFaces(const FluidModel& fluid);

// Whether a sphere at x of radius r and type t is out of the water: beyond an open face, or of
// a dry type. It then feels buoyancy only and carries no water.
inline bool outOfWater(const FluidModel& fluid, const OpenFaces& open, const Vec3& x, double r,
                       ElementType t) {
  return open.beyond(x, r) || fluid.dry(t);
}

// Per cell, plain data (checkpointed with State). Cell vectors have grid.count() entries.
struct FluidState {
  std::vector<double> pressure;     // excess pore pressure u, Pa
  std::vector<double> pore_volume;  // PV: cell volume minus the solid volume in it, m^3
  std::vector<double> water_volume; // W: water content as its volume at zero excess pressure, m^3
  // Flow across the +x, +y, +z face of each cell during the last step, m^3/s, positive along +a
  // (on a bounded axis the last layer's entry is the outflow through the region's face).
  std::array<std::vector<double>, 3> face_flow;
  // Inflow across the -x, -y, -z face of the region into each first-layer cell during the last
  // step, m^3/s, positive along +a; zero elsewhere and on periodic axes.
  std::array<std::vector<double>, 3> low_face_flow;
  // Per cell, per axis a: the spheres' solid area in its +a face at the positions of the last
  // pore-volume stage whose step the water completed, m^2. The water the grains carry over a
  // step takes the mean of the face's area at the step's two ends (pore_pressure.cpp).
  std::vector<Vec3> face_solid_area;
  double boundary_inflow = 0.0;  // water in through drained faces since initFluid, m^3
  double source_inflow = 0.0;    // water in from sources since initFluid, m^3
  double initial_water = 0.0;    // total water content at initFluid, m^3
  double time = 0.0;             // simulated time the water was last advanced to, s
};

// Porosity n = PV / V_cell and void ratio e = PV / (V_cell - PV) of a cell, -.
double cellPorosity(const FluidModel& fluid, const FluidState& state, int cell);
double cellVoidRatio(const FluidModel& fluid, const FluidState& state, int cell);

// Total water content over the region, m^3.
double totalWaterVolume(const FluidState& state);

// Water balance: stored - initial - boundary inflow - source inflow, m^3. Zero up to round-off.
double waterBalanceError(const FluidState& state);

// Checks the grid against the domain and particle sizes (throws std::invalid_argument), sizes the
// arrays, computes the pore volumes for the current positions and fills every cell with water at
// u = 0 (W = PV). Sets the fluid time to state.time.
void initFluid(const Model& model, State& state, Workspace& ws);

// Sets the water content of a cell so that its excess pressure is u (Pa) at its current pore
// volume; counts the change as neither boundary nor source inflow (call before a run, then reset
// the balance with resetWaterBalance).
void setCellPressure(const FluidModel& fluid, FluidState& state, int cell, double u);

// Makes the current water content the initial one and zeroes the cumulative inflows.
void resetWaterBalance(FluidState& state);

}  // namespace qs::core
