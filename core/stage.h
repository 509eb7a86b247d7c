// The stages of one step, in the order step() runs them. The enum names the stage timers
// (Workspace::stage_seconds) that `quicksand bench` prints. Where step() folds passes together
// (step.cpp), a stage's timer holds the folded work: the drift packs the pair pass's records and
// checks the skin (kIntegrate), and without boundary loads the last force stage (kContacts, or
// kFluidForces with water) adds gravity and the second half kick. With water on two threads
// or more, the pore volumes come first and the pore pressure runs beside the contacts
// (kContacts: their wall time less kPorePressure's).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace qs::core {

enum class Stage : std::size_t {
  kIntegrate,     // velocity-Verlet half kicks and the drift
  kNeighbours,    // Verlet-skin check and, when needed, the cell-list rebuild
  kContacts,      // particle-particle and particle-wall contact forces
  kPoreVolume,    // exact sphere-box volumes -> cell pore volumes
  kPorePressure,  // water content, excess pore pressure, Darcy flow
  kFluidForces,   // pressure-gradient, drag and buoyancy forces on the elements
  kBoundaries,    // gravity, prescribed forces and motions (plates, cell pressure)
  kExchange,      // a run shared among processes: copies of the neighbours' elements (dist/)
  kCount
};

inline constexpr std::size_t kStageCount = static_cast<std::size_t>(Stage::kCount);

inline constexpr std::array<std::string_view, kStageCount> kStageNames = {
    "integrate", "neighbours", "contacts", "pore-volume", "pore-pressure", "fluid-forces",
    "boundaries", "exchange"};

}  // namespace qs::core
