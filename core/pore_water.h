// Pore-water stages of the step (seed eqs. 1-3), in the order step() calls them, each at the
// positions after the drift (time state.time). See pore_model.h for the data and
// docs/pore_water.md for the formulation.
#pragma once

#include <cstdint>
#include <vector>

#include "core/exchange.h"
#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

// Seed point 1. Exact solid volume of every sphere in every cell it overlaps (sphere_box.h; or
// the whole sphere in its centre's cell with FluidModel::centre_rule), summed per cell in
// particle order: writes FluidState::pore_volume and the per-particle pieces in the workspace.
// A sphere whose centre has not moved since its pieces were computed is not recomputed.
// A state whose fluid arrays are not sized for the grid is initialised first (initFluid).
void computePoreVolumes(const Model& model, State& state, Workspace& ws);

// Seed points 2 and 4, eqs. 1 and 3. Advances the water from FluidState::time to state.time:
// Darcy flow between face neighbours and through the drained faces, sources, then the excess
// pressure from the water content and the current pore volume (pore_pressure.cpp derives it).
// Writes pressure, water_volume, face_flow, low_face_flow, the cumulative inflows and time.
void updatePorePressure(const Model& model, State& state, Workspace& ws);
// The same on n_threads threads (the same bits for any count); a run shared among processes
// shares the implicit pressure solve through `exchange` (exchange.h).
void updatePorePressure(const Model& model, State& state, Workspace& ws, int n_threads,
                        Exchange* exchange = nullptr);

// The implicit pressure solve's tiles of cells (pore_workspace.h: kTileEdge), in index order:
// x fastest, then y, then z; their colours (red and black, 0 and 1; neighbour tiles differ);
// and the solve's order of the tiles (those with mine[t] set, all without): by colour, then
// index.
std::vector<CellBox> pressureTiles(const CellGrid& grid);
std::vector<int> pressureTileColours(const CellGrid& grid);
std::vector<std::int32_t> solveOrder(const std::vector<std::int32_t>& colour,
                                     const std::vector<std::uint8_t>* mine);

// Seed point 3, eq. 2. Adds to State::force the water's force on every element: the excess
// pressure gradient carried by the skeleton, -grad u V_i/(1 - n) (gradient-force plus drag), and
// buoyancy -rho_w V_i g (pore_force.cpp explains the split).
void addFluidForces(const Model& model, State& state, Workspace& ws);

// The excess pressure's force on all the elements together (addFluidForces' without buoyancy),
// from the pressures, pieces and cell drags of the last fluid-force stage, N. Counts boundary
// elements that carry water room (BoundaryModel::moving_water_boundary) as grains. Zero before
// the first stage.
Vec3 excessWaterForce(const Model& model, const State& state, const Workspace& ws);

// Builds the workspace for the grid (faces, conductances, the pressure stencil, per-particle
// pieces); a no-op when it is already built for this grid and particle count.
void prepareFluidWorkspace(const Model& model, const State& state, Workspace& ws);

// Darcy conductance factor of each cell (1, or the Kozeny-Carman ratio at its porosity), -.
double permeabilityFactor(const FluidModel& fluid, double porosity);

// Unit weight of water gamma_w = rho_w |g|, N/m^3.
double waterUnitWeight(const Model& model);

}  // namespace qs::core
