// Boundary loads of the test (seed Fig. 7, eq. 4), with closed hydraulic faces passing the excess
// pore pressure of the adjacent cells on to the elements that form the boundary.
#include "core/boundary.h"

#include <numbers>

#include "core/model.h"
#include "core/parallel.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

double elementPorePressure(const Model& model, const State& state, const Workspace& ws, std::size_t i) {
  if (!model.fluid.enabled || state.fluid.pressure.empty()) return 0.0;
  const std::vector<double>& u = state.fluid.pressure;
  const std::vector<SpherePieces>& pieces = ws.fluid.pieces;
  if (pieces.size() != state.size()) {
    const CellGrid& g = model.fluid.grid;
    return u[g.index(g.cellOf(state.x[i]))];
  }
  const SpherePieces& sp = pieces[i];
  double sum = 0.0, v = 0.0;
  forEachPiece(sp, [&](int m) {
    sum += sp.volume[m] * u[sp.cell[m]];
    v += sp.volume[m];
  });
  return sum / v;
}

void addBoundaryLoads(const Model& model, State& state, const Workspace& ws) {
  const BoundaryModel& b = model.boundary;
  if (!b.side_pressure && !b.plate_uplift) return;
  const std::size_t n = state.size();
  const double pi = std::numbers::pi;
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    const ElementType t = state.type[i];
    const double r = state.radius[i];
    if (b.side_pressure && (t == ElementType::kSideLow || t == ElementType::kSideHigh)) {
      // Eq. 4 with the membrane passing u on: F_c = (P_c - u) * pi * r^2, pointing inward.
      const double u = b.pass_pore_pressure ? elementPorePressure(model, state, ws, i) : 0.0;
      const double f = (b.confining_pressure - u) * pi * r * r;
      state.force[i].y() += t == ElementType::kSideLow ? f : -f;
    } else if (b.plate_uplift && t == ElementType::kLoadingPlate) {
      // The platen passes u on: u * A_plate shared by projected area pi r^2 / sum(pi r^2).
      const PassOn p = pressurePassOn(b, t, r);
      state.force[i][p.axis] += p.sign * elementPorePressure(model, state, ws, i) * p.area;
    }
  }
}

}  // namespace qs::core
