// Boundary loads of the test (seed Fig. 7, eq. 4), with closed hydraulic faces passing the excess
// pore pressure of the adjacent cells on to the elements that form the boundary.
#include "core/boundary.h"

#include <numbers>

#include "core/model.h"
#include "core/parallel.h"
#include "core/state.h"

namespace qs::core {

namespace {
// Excess pore pressure of the cell holding x (clamped to the grid), Pa; 0 without water.
double cellPressure(const Model& model, const State& state, const Vec3& x) {
  if (!model.fluid.enabled || state.fluid.pressure.empty()) return 0.0;
  const CellGrid& g = model.fluid.grid;
  const Vec3i c = g.cellOf(x);
  return state.fluid.pressure[g.index(c[0], c[1], c[2])];
}
}  // namespace

void addBoundaryLoads(const Model& model, State& state) {
  const BoundaryModel& b = model.boundary;
  if (!b.side_pressure && !b.plate_uplift) return;
  const std::size_t n = state.size();
  const double pi = std::numbers::pi;
  const double plate_share = b.plate_projected_area > 0.0 ? b.plate_area / b.plate_projected_area : 0.0;
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    const ElementType t = state.type[i];
    const double r = state.radius[i];
    if (b.side_pressure && (t == ElementType::kSideLow || t == ElementType::kSideHigh)) {
      // Eq. 4 with the membrane passing u on: F_c = (P_c - u) * pi * r^2, pointing inward.
      const double u = b.pass_pore_pressure ? cellPressure(model, state, state.x[i]) : 0.0;
      const double f = (b.confining_pressure - u) * pi * r * r;
      state.force[i].y() += t == ElementType::kSideLow ? f : -f;
    } else if (b.plate_uplift && t == ElementType::kLoadingPlate) {
      // The platen passes u on: u * A_plate shared by projected area pi r^2 / sum(pi r^2).
      const double u = cellPressure(model, state, state.x[i]);
      state.force[i].z() += u * pi * r * r * plate_share;
    }
  }
}

}  // namespace qs::core
