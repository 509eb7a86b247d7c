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
    case QuantityInfo::Range::kVerticalStress:
      if (s.procedure != Procedure::kCyclicTorsion) return false;
      lo = -s.vertical_stress;
      hi = s.vertical_stress;
      return true;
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
