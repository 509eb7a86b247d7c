// Inputs: what the procedure sets before each step, the loads that change in time (as MuJoCo
// keeps mjData::ctrl apart from its model). Model stays fixed for a run; State holds what the
// physics evolves; these are set from outside between steps. A default Inputs applies no load:
// a still plate, no confining pressure, the plate at its own weight.
#pragma once

namespace qs::core {

struct Inputs {
  // The loading plate's x velocity over the coming step, when the model prescribes it
  // (BoundaryModel::plate_prescribed_x), m/s.
  double plate_velocity_x = 0.0;
  // P_c on the y sides (seed eq. 4), when the model has them (BoundaryModel::side_pressure), Pa.
  double confining_pressure = 0.0;
  // Multiplier of the loading plate's weight (on top of BoundaryModel::weight_factor): its
  // "unit weight" raised to apply the vertical stress, -.
  double plate_weight_factor = 1.0;
};

}  // namespace qs::core
