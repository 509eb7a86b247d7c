#include "core/time_step.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/contact_law.h"

namespace qs::core {

void checkTimeStep(const Model& model, const State& state) {
  const double limit = stableTimeStep(model.contact, state.radius, state.mass);
  char buf[160];
  if (!(model.dt > 0.0) || !std::isfinite(model.dt)) {
    std::snprintf(buf, sizeof buf,
                  "time step %.9g s must be positive and finite (stable limit %.9g s)", model.dt,
                  limit);
    throw std::invalid_argument(buf);
  }
  if (model.dt > limit) {
    std::snprintf(buf, sizeof buf, "time step %.9g s exceeds the stable limit %.9g s", model.dt,
                  limit);
    throw std::invalid_argument(buf);
  }
}

}  // namespace qs::core
