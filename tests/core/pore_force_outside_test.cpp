// A grain wholly beyond a drained face (thrown out of the bed above the drained top) is in water
// at rest: the water gives it buoyancy only, whatever the seepage in the cell below. Inside the
// grid the same grain feels the seepage force. An element of a type that is not in the water
// (the oedometer's free-draining plate) feels buoyancy only wherever it is, and its volume is in
// no cell.
#include <gtest/gtest.h>

#include <numbers>

#include "core/model.h"
#include "core/particles.h"
#include "core/pore_water.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {
namespace {

struct Rig {
  Model model;
  State state;
  Workspace ws;
};

// One column of two 4 mm cells, drained on top, closed elsewhere; the lower cell at 1 kPa.
Rig make(double z, ElementType type = ElementType::kInterior, std::uint8_t dry_types = 0) {
  Rig s;
  s.model.gravity = Vec3(0.0, 0.0, -9.81);
  s.model.domain.lo = Vec3::Zero();
  s.model.domain.hi = Vec3(0.004, 0.004, 0.05);
  s.model.fluid.enabled = true;
  s.model.fluid.grid.origin = Vec3::Zero();
  s.model.fluid.grid.width = Vec3(0.004, 0.004, 0.004);
  s.model.fluid.grid.n = Vec3i(1, 1, 2);
  s.model.fluid.faces[5].condition = FaceCondition::kDrained;
  s.model.fluid.dry_types = dry_types;
  addParticle(s.state, Vec3(0.002, 0.002, z), 1.0e-3, 2650.0, type);
  prepareState(s.state, 0);
  initFluid(s.model, s.state, s.ws);
  setCellPressure(s.model.fluid, s.state.fluid, 0, 1000.0);
  setCellPressure(s.model.fluid, s.state.fluid, 1, 500.0);
  for (auto& f : s.state.force) f.setZero();
  return s;
}

TEST(PoreForceOutside, GrainAboveTheDrainedTopFeelsBuoyancyOnly) {
  const double v = 4.0 / 3.0 * std::numbers::pi * 1.0e-9;
  const double buoyancy = 1000.0 * 9.81 * v;
  Rig above = make(0.008 + 1.5e-3);  // wholly above the grid top at z = 8 mm
  addFluidForces(above.model, above.state, above.ws);
  EXPECT_NEAR(above.state.force[0].z(), buoyancy, 1e-12 * buoyancy);
  EXPECT_EQ(above.state.force[0].x(), 0.0);
  // In the top cell the same grain is pushed up by the seepage towards the drained face too.
  Rig inside = make(0.006);
  addFluidForces(inside.model, inside.state, inside.ws);
  EXPECT_GT(inside.state.force[0].z(), buoyancy * 10.0);
}

TEST(PoreForceOutside, ElementOfADryTypeIsInNoCellAndFeelsBuoyancyOnly) {
  const double v = 4.0 / 3.0 * std::numbers::pi * 1.0e-9;
  const double buoyancy = 1000.0 * 9.81 * v;
  const auto plate = static_cast<std::uint8_t>(1u << static_cast<int>(ElementType::kLoadingPlate));
  Rig dry = make(0.006, ElementType::kLoadingPlate, plate);  // in the top cell
  const double vc = dry.model.fluid.grid.cellVolume();
  EXPECT_EQ(dry.state.fluid.pore_volume[1], vc);
  addFluidForces(dry.model, dry.state, dry.ws);
  EXPECT_NEAR(dry.state.force[0].z(), buoyancy, 1e-12 * buoyancy);
  EXPECT_NEAR(excessWaterForce(dry.model, dry.state, dry.ws).norm(), 0.0, 1e-30);
  // The same element of a type in the water takes its volume from the cell and the seepage.
  Rig wet = make(0.006, ElementType::kLoadingPlate, 0);
  EXPECT_NEAR(wet.state.fluid.pore_volume[1], vc - v, 1e-12 * vc);
  addFluidForces(wet.model, wet.state, wet.ws);
  EXPECT_GT(wet.state.force[0].z(), buoyancy * 10.0);
}

}  // namespace
}  // namespace qs::core
