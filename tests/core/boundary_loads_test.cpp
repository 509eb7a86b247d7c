// Boundary loads of the test (seed eq. 4 with the closed faces passing u on) and the prescribed
// loading-plate motion, against their formulas.
#include <gtest/gtest.h>

#include <numbers>

#include "core/boundary.h"
#include "core/integrate.h"
#include "core/model.h"
#include "core/particles.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {
namespace {

constexpr double kPi = std::numbers::pi;

struct Rig {
  Model model;
  State state;
};

// Four elements in a 2x1x1 grid of cells with pressures 1000 Pa and 3000 Pa.
Rig make() {
  Rig s;
  s.model.domain.lo = Vec3::Zero();
  s.model.domain.hi = Vec3(0.02, 0.01, 0.01);
  s.model.fluid.enabled = true;
  s.model.fluid.grid.origin = Vec3::Zero();
  s.model.fluid.grid.width = Vec3(0.01, 0.01, 0.01);
  s.model.fluid.grid.n = Vec3i(2, 1, 1);
  addParticle(s.state, Vec3(0.005, 0.002, 0.005), 1.0e-3, 2650.0, ElementType::kSideLow);
  addParticle(s.state, Vec3(0.015, 0.008, 0.005), 1.5e-3, 2650.0, ElementType::kSideHigh);
  addParticle(s.state, Vec3(0.005, 0.005, 0.009), 1.0e-3, 2650.0, ElementType::kLoadingPlate);
  addParticle(s.state, Vec3(0.015, 0.005, 0.009), 2.0e-3, 2650.0, ElementType::kLoadingPlate);
  prepareState(s.state, 0);
  s.state.fluid.pressure = {1000.0, 3000.0};
  for (auto& f : s.state.force) f.setZero();
  return s;
}

TEST(BoundaryLoads, SidesFeelConfiningPressureLessPorePressure) {
  Rig s = make();
  BoundaryModel& b = s.model.boundary;
  b.side_pressure = true;
  Inputs in;
  in.confining_pressure = 20.0e3;
  using enum BoundaryModel::WaterLoad;
  b.water_load[static_cast<int>(ElementType::kSideLow)] = kCellPressure;
  b.water_load[static_cast<int>(ElementType::kSideHigh)] = kCellPressure;
  addBoundaryLoads(s.model, s.state, Workspace{}, in);
  // Type 3 pushed in +y with (P_c - u) pi r^2, type 4 in -y.
  EXPECT_NEAR(s.state.force[0].y(), (20.0e3 - 1000.0) * kPi * 1.0e-6, 1e-12);
  EXPECT_NEAR(s.state.force[1].y(), -(20.0e3 - 3000.0) * kPi * 2.25e-6, 1e-12);
  EXPECT_EQ(s.state.force[0].x(), 0.0);
  EXPECT_EQ(s.state.force[0].z(), 0.0);
  // Dry (nothing passed on): eq. 4 as printed.
  for (auto& f : s.state.force) f.setZero();
  b.water_load[static_cast<int>(ElementType::kSideHigh)] = kNone;
  addBoundaryLoads(s.model, s.state, Workspace{}, in);
  EXPECT_NEAR(s.state.force[1].y(), -20.0e3 * kPi * 2.25e-6, 1e-12);
  // A drained side (+y at 500 Pa): the face's pressure, not the cells'.
  for (auto& f : s.state.force) f.setZero();
  b.water_load[static_cast<int>(ElementType::kSideHigh)] = kFacePressure;
  s.model.fluid.faces[3].condition = FaceCondition::kDrained;
  s.model.fluid.faces[3].values = {500.0};
  addBoundaryLoads(s.model, s.state, Workspace{}, in);
  EXPECT_NEAR(s.state.force[1].y(), -(20.0e3 - 500.0) * kPi * 2.25e-6, 1e-12);
  EXPECT_NEAR(s.state.force[0].y(), (20.0e3 - 1000.0) * kPi * 1.0e-6, 1e-12);  // still closed
}

TEST(BoundaryLoads, PlateUpliftIsPorePressureTimesAreaSharedByProjectedArea) {
  Rig s = make();
  BoundaryModel& b = s.model.boundary;
  b.water_load[static_cast<int>(ElementType::kLoadingPlate)] = BoundaryModel::WaterLoad::kCellPressure;
  b.plate_area = 0.02 * 0.01;
  b.plate_projected_area = kPi * (1.0e-6 + 4.0e-6);
  addBoundaryLoads(s.model, s.state, Workspace{});
  const double share2 = kPi * 1.0e-6 / b.plate_projected_area;
  const double share3 = kPi * 4.0e-6 / b.plate_projected_area;
  EXPECT_NEAR(s.state.force[2].z(), 1000.0 * b.plate_area * share2, 1e-12);
  EXPECT_NEAR(s.state.force[3].z(), 3000.0 * b.plate_area * share3, 1e-12);
  // Uniform u: the plate as a whole is pushed up by exactly u * A.
  s.state.fluid.pressure = {2500.0, 2500.0};
  for (auto& f : s.state.force) f.setZero();
  addBoundaryLoads(s.model, s.state, Workspace{});
  EXPECT_NEAR(s.state.force[2].z() + s.state.force[3].z(), 2500.0 * b.plate_area, 1e-12);
  EXPECT_EQ(s.state.force[0].y(), 0.0);  // sides untouched without side_pressure
  // A top that fixes the pressure (a history at 1200 Pa at t = 0.5 s): the plate is pushed up
  // by that face pressure over its area, whatever the cells hold.
  b.water_load[static_cast<int>(ElementType::kLoadingPlate)] = BoundaryModel::WaterLoad::kFacePressure;
  FaceBoundary& top = s.model.fluid.faces[5];
  top.condition = FaceCondition::kPressureHistory;
  top.times = {0.0, 1.0};
  top.values = {400.0, 2000.0};
  s.state.time = 0.5;
  for (auto& f : s.state.force) f.setZero();
  addBoundaryLoads(s.model, s.state, Workspace{});
  EXPECT_NEAR(s.state.force[2].z() + s.state.force[3].z(), 1200.0 * b.plate_area, 1e-12);
  EXPECT_NEAR(s.state.force[2].z(), 1200.0 * b.plate_area * share2, 1e-12);
}

TEST(BoundaryLoads, LoadingPlateFollowsPrescribedVelocityWithoutSpin) {
  Rig s = make();
  s.model.fluid.enabled = false;
  s.model.gravity = Vec3(0.0, 0.0, -9.81);
  s.model.dt = 1.0e-5;
  s.model.boundary.plate_prescribed_x = true;
  Inputs in;
  in.plate_velocity_x = 0.02;
  s.model.n_threads = 1;
  for (std::size_t i = 0; i < s.state.size(); ++i) {
    s.state.force[i] = Vec3(5.0, 0.0, -1.0);  // an x force the plate must ignore
    s.state.torque[i] = Vec3(0.0, 1.0, 0.0);
  }
  const Vec3 x2 = s.state.x[2], x0 = s.state.x[0];
  kickDrift(s.model, s.state, in);
  kick(s.model, s.state, in);
  EXPECT_NEAR(s.state.x[2].x() - x2.x(), 0.02 * 1.0e-5, 1e-15);
  EXPECT_EQ(s.state.v[2].x(), 0.02);
  EXPECT_EQ(s.state.w[2].norm(), 0.0);
  EXPECT_LT(s.state.v[2].z(), 0.0);  // z stays free
  // A side element is not prescribed.
  EXPECT_GT(s.state.x[0].x() - x0.x(), 0.0);
  EXPECT_GT(s.state.w[0].norm(), 0.0);
}

}  // namespace
}  // namespace qs::core
