// Thread count for the engine's OpenMP loops. Every parallel loop writes disjoint slots and sums
// per particle in a fixed order, so results do not depend on the count.
#pragma once

#include <omp.h>

#include "core/model.h"

namespace qs::core {

inline int threadCount(const Model& model) {
  return model.n_threads > 0 ? model.n_threads : omp_get_max_threads();
}

}  // namespace qs::core
