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
  forEachPiece(sp, [&](int m, double vol) {
    sum += vol * u[sp.cell[m]];
    v += vol;
  });
  return sum / v;
}


void addBoundaryLoads(const Model& model, State& state, const Workspace& ws,
                      const Inputs& inputs) {
  using WaterLoad = BoundaryModel::WaterLoad;
  const BoundaryModel& b = model.boundary;
  if (!hasBoundaryLoads(b)) return;
  const bool water = model.fluid.enabled && !state.fluid.pressure.empty();
  // The pressure each type's face fixes, at the end of the step (the forces' time).
  std::array<double, kElementTypeCount> face_u{};
  for (int t = 0; t < kElementTypeCount; ++t) {
    const int f = BoundaryModel::kFaceOf[t];
    if (water && f >= 0 && b.water_load[t] == WaterLoad::kFacePressure) {
      face_u[t] = facePressure(model.fluid.faces[f], state.time);
    }
  }
  const std::size_t n = state.size();
  const double pi = std::numbers::pi;
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    const ElementType t = state.type[i];
    const int ti = static_cast<int>(t);
    const double r = state.radius[i];
    const bool side = t == ElementType::kSideLow || t == ElementType::kSideHigh;
    const bool plate = t == ElementType::kLoadingPlate && b.plate_projected_area > 0.0;
    if (!(side && b.side_pressure) && !plate) continue;
    // The excess pore pressure the face passes on to this element.
    double u = 0.0;
    if (water && b.water_load[ti] == WaterLoad::kCellPressure) {
      u = elementPorePressure(model, state, ws, i);
    } else if (b.water_load[ti] == WaterLoad::kFacePressure) {
      u = face_u[ti];
    }
    if (side) {
      // Eq. 4 with the membrane passing u on: F_c = (P_c - u) * pi * r^2, pointing inward.
      const double f = (inputs.confining_pressure - u) * pi * r * r;
      state.force[i].y() += t == ElementType::kSideLow ? f : -f;
    } else if (b.water_load[ti] != WaterLoad::kNone) {
      // The platen passes u on: u * A_plate shared by projected area pi r^2 / sum(pi r^2).
      state.force[i].z() += u * (pi * r * r * (b.plate_area / b.plate_projected_area));
    }
  }
}

}  // namespace qs::core
