#include "app/view/quantity.h"

namespace qs::app {

const std::vector<QuantityInfo>& quantities() {
  using Q = Quantity;
  using R = QuantityInfo::Range;
  using M = render::ColorMap;
  // Diverging map for the signed pore pressure, sequential for the rest.
  static const std::vector<QuantityInfo> table = {
      {Q::kPressure, "pressure", "excess pore pressure", "Pa", ColorBy::kField, true,
       CellQuantity::kPressure, M::kCoolWarm, R::kVerticalStress},
      {Q::kRu, "ru", "r_u (pore pressure ratio)", "-", ColorBy::kField, true, CellQuantity::kRu,
       M::kViridis, R::kUnit},
      {Q::kVoidRatio, "void_ratio", "void ratio", "-", ColorBy::kField, true,
       CellQuantity::kVoidRatio, M::kViridis, R::kAuto},
      {Q::kSpeed, "speed", "speed", "m/s", ColorBy::kSpeed, false, CellQuantity::kPressure,
       M::kViridis, R::kAuto},
      {Q::kDisplacement, "displacement", "displacement", "m", ColorBy::kDisplacement, false,
       CellQuantity::kPressure, M::kViridis, R::kAuto},
      {Q::kType, "type", "element type", "-", ColorBy::kType, false, CellQuantity::kPressure,
       M::kViridis, R::kAuto},
      {Q::kSingle, "single", "single colour", "-", ColorBy::kSingle, false,
       CellQuantity::kPressure, M::kViridis, R::kAuto},
  };
  return table;
}

const QuantityInfo& quantityInfo(Quantity q) { return quantities()[static_cast<int>(q)]; }

const QuantityInfo* findQuantity(const std::string& name) {
  for (const QuantityInfo& q : quantities()) {
    if (name == q.name) return &q;
  }
  return nullptr;
}

std::string quantityNames() {
  std::string s;
  for (const QuantityInfo& q : quantities()) s += (s.empty() ? "" : ", ") + std::string(q.name);
  return s;
}

bool defaultRange(const QuantityInfo& q, const Scenario& s, double& lo, double& hi) {
  switch (q.range) {
    case QuantityInfo::Range::kVerticalStress: {
      // The stress the water comes to carry when the test does what it shows: cyclic torsion's
      // vertical stress, the oedometer's step, and for seepage and sand boiling the grains' weight
      // in water on the base (the excess pressure that floats them).
      double scale = 0.0;
      switch (s.procedure) {
        case Procedure::kCyclicTorsion: scale = s.vertical_stress; break;
        case Procedure::kConsolidation: scale = s.load_stress; break;
        case Procedure::kSeepage:
        case Procedure::kSandBoiling: scale = estimatedBaseEffectiveStress(s); break;
        default: return false;
      }
      if (!(scale > 0.0)) return false;
      lo = -scale;
      hi = scale;
      return true;
    }
    case QuantityInfo::Range::kUnit:
      lo = 0.0;
      hi = 1.0;
      return true;
    case QuantityInfo::Range::kAuto: break;
  }
  return false;
}

Field quantityField(const Simulation& sim, const QuantityInfo& q) {
  if (!q.per_cell) return Field{};
  return cellField(sim.model, sim.state, q.cell, sim.control.sigma_v0, sim.control.u0);
}

}  // namespace qs::app
