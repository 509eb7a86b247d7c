#include "app/view/quantity.h"

#include <cmath>

namespace qs::app {

const std::vector<QuantityInfo>& quantities() {
  using Q = Quantity;
  using R = QuantityInfo::Range;
  using M = render::ColorMap;
  // Diverging map for the signed pore pressure, sequential for the rest.
  // The effective stress in plasma: a liquefied specimen, carrying nothing, goes deep blue.
  static const std::vector<QuantityInfo> table = {
      {Q::kPressure, "pressure", "excess pore pressure", "Pa", ColorBy::kField, true, false,
       CellQuantity::kPressure, M::kCoolWarm, R::kVerticalStress},
      {Q::kRu, "ru", "r_u (pore pressure ratio)", "-", ColorBy::kField, true, false,
       CellQuantity::kRu, M::kViridis, R::kUnit},
      {Q::kVoidRatio, "void_ratio", "void ratio", "-", ColorBy::kField, true, false,
       CellQuantity::kVoidRatio, M::kViridis, R::kAuto},
      {Q::kEffectiveStress, "effective_stress", "vertical effective stress (grains)", "Pa",
       ColorBy::kField, false, true, CellQuantity::kPressure, M::kPlasma, R::kEffectiveStress},
      {Q::kSpeed, "speed", "speed", "m/s", ColorBy::kSpeed, false, false, CellQuantity::kPressure,
       M::kViridis, R::kAuto},
      {Q::kDisplacement, "displacement", "displacement", "m", ColorBy::kDisplacement, false, false,
       CellQuantity::kPressure, M::kViridis, R::kAuto},
      {Q::kType, "type", "element type", "-", ColorBy::kType, false, false,
       CellQuantity::kPressure, M::kViridis, R::kAuto},
      {Q::kSingle, "single", "single colour", "-", ColorBy::kSingle, false, false,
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

namespace {

// The effective stress the skeleton carries before the test loads it, which is also the excess
// pressure the water comes to carry when the test does what it shows (Pa; 0: none): cyclic
// torsion's vertical stress, the oedometer's step, and the grains' weight in water on the base
// in seepage and sand boiling (the excess pressure that floats them).
double referenceEffectiveStress(const Scenario& s) {
  switch (s.procedure) {
    case Procedure::kCyclicTorsion: return s.vertical_stress;
    case Procedure::kConsolidation: return s.load_stress;
    case Procedure::kSeepage:
    case Procedure::kSandBoiling: return estimatedBaseEffectiveStress(s);
    default: return 0.0;
  }
}

}  // namespace

bool defaultRange(const QuantityInfo& q, const Scenario& s, double& lo, double& hi) {
  switch (q.range) {
    case QuantityInfo::Range::kEffectiveStress: {
      const double scale = referenceEffectiveStress(s);
      if (!(scale > 0.0)) return false;
      lo = 0.0;
      hi = scale;
      return true;
    }
    case QuantityInfo::Range::kVerticalStress: {
      // The water comes to carry what the skeleton carried: +- that stress.
      const double scale = referenceEffectiveStress(s);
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
  if (q.per_grain) {
    std::vector<core::ContactForce> contacts;
    core::touchingContacts(sim.model, sim.state, sim.ws, contacts);
    return grainStressField(sim.model, sim.state, contacts,
                            sim.history.rows.empty() ? 0.0 : sim.history.rows.back().void_ratio);
  }
  if (!q.per_cell) return Field{};
  return cellField(sim.model, sim.state, q.cell, sim.control.sigma_v0, sim.control.u0);
}

double specimenSolidFraction(const core::Model& model, const core::State& state) {
  // The grains' bounding box (the domain's extent along a periodic axis): the walls and the
  // membrane may stand well inside the domain.
  if (state.size() == 0) return 0.0;
  core::Vec3 lo = core::Vec3::Constant(1e300), hi = -lo;
  double solid = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    const double r = state.radius[i];
    lo = lo.cwiseMin(state.x[i] - core::Vec3::Constant(r));
    hi = hi.cwiseMax(state.x[i] + core::Vec3::Constant(r));
    solid += (4.0 / 3.0) * M_PI * r * r * r;
  }
  for (int a = 0; a < 3; ++a) {
    if (model.domain.periodic[a]) {
      lo[a] = model.domain.lo[a];
      hi[a] = model.domain.hi[a];
    }
  }
  const double box = (hi - lo).prod();
  return box > 0.0 ? std::min(1.0, solid / box) : 0.0;
}

Field grainStressField(const core::Model& model, const core::State& state,
                       const std::vector<core::ContactForce>& contacts, double void_ratio) {
  Field f;
  f.name = "vertical effective stress";
  f.unit = "Pa";
  std::vector<core::Mat3> s;
  const double phi = void_ratio > 0.0 ? 1.0 / (1.0 + void_ratio) : specimenSolidFraction(model, state);
  core::grainStress(model, state, contacts, phi, s);
  f.per_particle.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) f.per_particle[i] = s[i](2, 2);
  return f;
}

double referenceContactForce(const Scenario& s, const core::State& state) {
  if (state.size() == 0) return 0.0;
  double r = 0.0;
  for (double ri : state.radius) r += ri;
  r /= state.size();
  return 4.0 * M_PI * r * r * referenceEffectiveStress(s) / (4.5 * 0.6);
}

}  // namespace qs::app
