// Scenario: what a scenario file says, as plain data in SI units. The file is TOML, read and
// written by io/scenario_file.h, whose key table is the one list of keys (type, range, field)
// that the parser, the `--set` overrides and the resolved `scenario.toml` writer all use; every
// key, its unit, default and range are documented in docs/scenario.md.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

namespace qs::app {

enum class Procedure { kPacking, kCyclicTorsion, kSandBoiling, kSeepage, kConsolidation };

// Procedures whose specimen has a free surface, where cells can empty (sand boiling, seepage).
inline bool freeSurface(Procedure p) {
  return p == Procedure::kSandBoiling || p == Procedure::kSeepage;
}
// Procedures with a loading plate on top of the specimen (a rigid raft of its top grains).
inline bool hasPlate(Procedure p) {
  return p == Procedure::kCyclicTorsion || p == Procedure::kConsolidation;
}

struct Cell { int j = 1, k = 1, l = 1; };

// The cell width water.cells aims at when the file leaves it out, in mean radii: wide enough to
// hold several grains (the cell's porosity is a mean over them: at least a diameter), narrow
// enough to resolve the pressure field over a specimen a few dozen grains high.
inline constexpr double kCellRadii = 4.5;
// Cells of about kCellRadii mean radii over a length (at least one).
inline int defaultCellCount(double length, double radius_mean) {
  const int n = static_cast<int>(std::lround(length / (kCellRadii * radius_mean)));
  return n < 1 ? 1 : n;
}  // 1-based cell indices, as in the seed paper

// A time history: [t, value] points, t ascending (two equal times make a step), linear between
// them and held at the end values outside them (core/pore_model.h, historyValue).
using History2 = std::vector<std::array<double, 2>>;

// The water's condition at one face of the grid during one phase ([faces] in docs/scenario.md).
struct FaceSpec {
  // kSeepageRamp: the [seepage] ramp of the base's pressure (Scenario::seepage_ramp_time).
  enum class Kind { kClosed, kDrained, kPressure, kInflow, kSeepageRamp };
  Kind kind = Kind::kClosed;
  double pressure = 0.0;  // kDrained: the face's fixed excess pressure, Pa
  History2 history;       // kPressure: [t, u] (s, Pa); kInflow: [t, q] into the specimen (s, m^3/s)
  bool given = false;     // set by the file or --set; else the procedure's default (validate)
};
// The faces that take a condition, by name: the y sides (y = 0: side_low, elements of type 3;
// y = L_y: side_high, type 4), the base (z = 0) and the top. x is periodic.
inline constexpr std::array<const char*, 4> kFaceNames = {"side_low", "side_high", "base", "top"};
using FaceSet = std::array<FaceSpec, 4>;  // by kFaceNames

// Water injected into (or, at negative rates, withdrawn from) one cell, at the volume rate of a
// history [t, q] (s, m^3/s) on the test's clock.
struct SourceSpec {
  Cell cell;
  History2 rate;
};

struct Scenario {
  // [scenario]
  std::string name = "scenario";      // short name (default output folder out/<name>)
  std::string description;            // one line for `quicksand scenarios`
  Procedure procedure = Procedure::kPacking;
  std::string source;                 // the file it was read from (not a key)

  // [specimen]: the seed's grid placement and the grains.
  std::array<int, 3> lattice = {5, 5, 14};  // placement cells per axis, eight elements each
  double spacing = 2.7e-3;            // distance between neighbouring placed elements, m
  double radius_mean = 1.0e-3;        // log-normal mean radius, m
  double radius_sd = 0.15e-3;         // log-normal standard deviation, m
  double radius_min = 0.7e-3;         // cut-off, m
  double radius_max = 1.3e-3;         // cut-off, m
  double grain_density = 2650.0;      // kg/m^3
  std::uint64_t seed = 1;             // random seed of the radii
  std::string cache_dir = "out/specimens";  // where packed specimens are kept and looked up

  // [contact]
  double youngs_modulus = 7.0e7;      // grain E for the wave-theory springs, Pa
  double poisson_ratio = 0.25;        // -
  double damping = 0.2;               // fraction of critical, normal and tangential, -
  double friction = 0.5;              // Coulomb coefficient in the test, -
  double wall_friction = 0.0;         // Coulomb coefficient against walls, -

  // [time]
  double dt = 4.0e-6;                 // s (half the two-body limit: a grain with several contacts is stiffer)
  double end_time = 1.0;              // simulated end time of the scenario, s (after packing)
  double output_interval = 1.0e-3;    // history rows, s
  std::int64_t checkpoint_steps = 5000;  // steps between checkpoints
  double vtk_interval = 1.0e-2;       // with --vtk, s
  int threads = 1;                    // worker threads; 0 = all cores (1: the machine is shared)

  // [water]: the test's water.
  // Pore-water cells over the specimen per axis; 0: cells about kCellRadii mean radii wide (x
  // and y resolved when the scenario is read, z when the test begins from the specimen's top).
  std::array<int, 3> cells = {0, 0, 0};
  double bulk_modulus = 2.2e9;        // E_w, Pa
  double water_density = 1000.0;      // kg/m^3
  std::array<double, 3> permeability = {1.0e-4, 1.0e-4, 1.0e-4};  // K_x,K_y,K_z, m/s
  // Kozeny-Carman permeability; -1: the procedure's default (on where cells can empty:
  // freeSurface), resolved when the scenario is read.
  int kozeny_carman = -1;
  bool implicit = true;               // backward Euler (true) or the seed's explicit update
  int grain_advection = -1;           // the water the grains carry through the cell faces
                                      // (-1: by procedure, on for the oedometer)
  // The implicit solve's stopping rule in the test (core::FluidModel): the largest cell's
  // pressure mismatch, Pa, and the most iterations a step.
  double solver_tolerance = 1.0e-3;
  int solver_max_iterations = 5000;
  std::vector<SourceSpec> sources;    // sources in cells during the test

  // [faces]: the water's conditions at the grid's faces in each phase of the test (the first
  // phase: cyclic torsion's consolidation, sand boiling's rest; then the loading or injection).
  FaceSet faces_consolidation;
  FaceSet faces_test;

  // [packing]
  bool packing_water = true;          // false: the elements settle dry (no pore-water stages)
  double packing_friction = 0.5;      // large coefficient for a loose packing, -
  double packing_bulk_modulus = 2.0e7; // softer water while settling, Pa
  double packing_permeability = 1.0;  // larger K while settling, m/s
  double packing_ke_threshold = 1.0e-11; // kinetic energy per element that counts as settled, J
  double packing_u_threshold = 5.0;   // |excess pressure| that counts as dissipated, Pa
  double packing_min_time = 0.15;     // s
  double packing_max_time = 0.5;      // s

  // [cyclic]
  double confining_pressure = 20.0e3; // P_c, Pa
  double vertical_stress = 20.0e3;    // sigma_v from the loading plate, Pa
  double amplitude = 0.02e-3;         // shear displacement amplitude, m
  double period = 0.05;               // s
  int cycles = 10;                    // -
  double side_thickness = 2.0e-3;     // y_c: side layer thickness, m
  double plate_thickness = 5.0e-3;    // loading plate: centres within this of the top, m
  double consolidation_time = 0.03;   // drained consolidation under P_c, sigma_v before loading, s
  double liquefied_r_u = 0.9;         // r_u that the caption calls liquefied, -

  // [seepage]: upward seepage through a settled bed (the quick condition). The base face
  // "seepage" (its default in this procedure) raises its excess pressure linearly from 0 when
  // the rest ends to final_gradient's head over the grid (u = i gamma_w H, H the grid's
  // height) ramp_time later, and holds it there.
  double seepage_rest_time = 0.02;    // rest before the ramp, s
  double seepage_ramp_time = 0.4;     // s
  double seepage_final_gradient = 1.5;  // i at the end of the ramp, -

  // [consolidation]: a step load on the loading plate over a laterally confined bed (the
  // oedometer), drained through the top.
  double seating_stress = 20.0e3;     // vertical stress before the step (ramped over the first half), Pa
  double load_stress = 20.0e3;        // the step added at load_time, Pa
  double load_time = 0.04;            // s
  double oedometer_plate_thickness = 5.0e-3;  // centres within this of the top form the plate, m

  // [boiling]
  Cell injection = {3, 3, 2};         // 1-based injection cell
  double injection_rate = 2.0e-7;     // water volume injected per second, m^3/s
  double injection_start = 0.02;      // s after the test begins
  double injection_end = 1.0;         // s after the test begins
  double kz_factor = 10.0;            // K_z raised by this factor, -
  std::vector<Cell> strip;            // cells whose elements' displacements are recorded

  // [output]
  std::vector<Cell> probes = {{3, 3, 2}, {3, 3, 3}, {3, 3, 4}};  // history columns u_/e_j_k_l
};

// The first cell a scenario names (output.probes, water.sources, boiling.strip,
// boiling.injection_cell, in that order) outside a grid of n cells per axis: its key and cell;
// false when every one lies inside.
inline bool cellOutside(const Scenario& s, const std::array<int, 3>& n, std::string& key,
                        Cell& cell) {
  const auto outside = [&](const Cell& c) { return c.j > n[0] || c.k > n[1] || c.l > n[2]; };
  const auto check = [&](const char* name, const Cell& c) {
    if (!outside(c)) return false;
    key = name;
    cell = c;
    return true;
  };
  for (const Cell& c : s.probes) {
    if (check("output.probes", c)) return true;
  }
  for (const SourceSpec& sp : s.sources) {
    if (check("water.sources", sp.cell)) return true;
  }
  for (const Cell& c : s.strip) {
    if (check("boiling.strip", c)) return true;
  }
  return check("boiling.injection_cell", s.injection);
}

// What the scenario's grains come to before they are placed: their number (eight per lattice
// cell), their solid volume, the lattice's eight elements per cell at the radii's mean cube (log-normal, ~ r_mean (r_mean² + 3 sd²)), m³,
// and the vertical effective stress their weight in water puts on the base, Pa.
inline std::uint64_t placedElements(const Scenario& s) {
  return 8ull * static_cast<std::uint64_t>(s.lattice[0]) * static_cast<std::uint64_t>(s.lattice[1]) *
         static_cast<std::uint64_t>(s.lattice[2]);
}
inline double estimatedSolidVolume(const Scenario& s) {
  const double r3 = s.radius_mean * (s.radius_mean * s.radius_mean + 3.0 * s.radius_sd * s.radius_sd);
  return static_cast<double>(placedElements(s)) * 4.0 / 3.0 * std::numbers::pi * r3;
}
inline double estimatedBaseEffectiveStress(const Scenario& s) {
  const double area = 4.0 * s.lattice[0] * s.lattice[1] * s.spacing * s.spacing;
  return (s.grain_density - s.water_density) * 9.81 * estimatedSolidVolume(s) / area;
}

}  // namespace qs::app
