// Pore-water model parameters and state (seed eqs. 1-3). Placeholder until the pore-water
// issue fills it in: with `enabled = false` the step skips the three pore-water stages.
#pragma once

namespace qs::core {

struct FluidModel {
  bool enabled = false;
};

struct FluidState {};

struct FluidWorkspace {};

}  // namespace qs::core
