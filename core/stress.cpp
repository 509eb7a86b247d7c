#include "core/stress.h"

namespace qs::core {

Mat3 contactStress(const Model& model, const State& state, const Workspace& ws,
                   const StressRegion& region) {
  Mat3 sum = Mat3::Zero();
  const ContactList& cl = state.contacts;
  if (ws.pair_touching.size() != cl.size() || ws.pair.size() < cl.size()) return sum;
  const PeriodicImage box(model.domain);
  for (std::size_t i = 0; i + 1 < cl.offset.size(); ++i) {
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      if (!ws.pair_touching[p]) continue;
      const std::uint32_t j = cl.partner[p];
      const Vec3 d = box.image(state.x[j] - state.x[i]);
      // Contact point: on the line of centres, split in proportion to the radii.
      Vec3 c = state.x[i] + d * (state.radius[i] / (state.radius[i] + state.radius[j]));
      wrapPosition(model.domain, c);
      if ((c.array() < region.lo.array()).any() || (c.array() > region.hi.array()).any()) continue;
      sum -= ws.pair[ws.pair_slot[p]].force * d.transpose();
    }
  }
  const double v = region.volume();
  return v > 0.0 ? Mat3(sum / v) : Mat3::Zero();
}

Vec3 basePlateForce(const Model& model, const State& state, const Workspace& ws) {
  (void)model;
  Vec3 f = Vec3::Zero();
  const ContactList& cl = state.contacts;
  if (ws.pair_touching.size() != cl.size() || ws.pair.size() < cl.size()) return f;
  for (std::size_t i = 0; i + 1 < cl.offset.size(); ++i) {
    const bool base_i = state.type[i] == ElementType::kBasePlate;
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      if (!ws.pair_touching[p]) continue;
      const bool base_j = state.type[cl.partner[p]] == ElementType::kBasePlate;
      if (base_i == base_j) continue;
      // pair force is the force on i from j; on j it is the opposite.
      const Vec3& fp = ws.pair[ws.pair_slot[p]].force;
      f += base_i ? fp : Vec3(-fp);
    }
  }
  return f;
}

}  // namespace qs::core
