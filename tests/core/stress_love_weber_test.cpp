// Love-Weber stress from contact forces against a lattice whose stress is known in closed form,
// and the base-plate force.
#include <gtest/gtest.h>

#include "core/contact_law.h"
#include "core/particles.h"
#include "core/step.h"
#include "core/stress.h"
#include "core/rng.h"

namespace qs::core {
namespace {

// Columns of equal spheres on a square a x a grid, touching only along z with spacing
// d = 2r - delta: every contact carries F = k_n delta, and there is one contact per a*a*d of
// volume, so sigma_zz = F d / (a^2 d) = F / a^2 and every other component is zero.
// nx * ny * nz spheres of radius r in columns a apart, d = 2r - delta apart along z, in a box
// periodic on every axis, no gravity, no dashpots; forces evaluated.
struct ColumnLattice {
  static constexpr double r = 1.0e-3, delta = 1.0e-5, a = 2.5e-3, d = 2.0 * r - delta;
  Model model;
  State state;
  Workspace ws;
  ColumnLattice(int nx, int ny, int nz) {
    model.domain.lo = Vec3::Zero();
    model.domain.hi = Vec3(nx * a, ny * a, nz * d);
    model.domain.periodic = {true, true, true};
    model.gravity.setZero();
    model.contact.damping_normal = 0.0;
    model.contact.damping_tangential = 0.0;
    model.n_threads = 1;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) addParticle(state, Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * d), r, 2650.0);
    prepareState(state, 0);
    evaluateForces(model, state, ws);
  }
};

TEST(StressLoveWeber, ColumnLatticeMatchesClosedForm) {
  const int nx = 4, ny = 3, nz = 6;
  ColumnLattice lattice(nx, ny, nz);
  const double r = lattice.r, delta = lattice.delta, a = lattice.a, d = lattice.d;
  const Model& model = lattice.model;
  const State& state = lattice.state;
  const Workspace& ws = lattice.ws;
  const double f = normalStiffness(model.contact, r, r) * delta;
  StressRegion region;
  region.lo = Vec3::Zero();
  region.hi = model.domain.hi;
  const Mat3 s = contactStress(model, state, ws, region);
  EXPECT_NEAR(s(2, 2), f / (a * a), 1e-9 * f / (a * a));
  EXPECT_NEAR(meanStress(s), f / (a * a) / 3.0, 1e-9 * f / (a * a));
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q)
      if (p != 2 || q != 2) {
        EXPECT_NEAR(s(p, q), 0.0, 1e-12 * f / (a * a));
      }
  // Half the height holds half the contacts in half the volume: the same stress. The slab is
  // placed between contact layers (contacts sit at z = k*d), so none lies on its faces.
  region.lo.z() = 0.5 * d;
  region.hi.z() = 3.5 * d;
  EXPECT_NEAR(contactStress(model, state, ws, region)(2, 2), f / (a * a), 1e-9 * f / (a * a));
  // A slab whose faces cut through branches (z = 0.3 d to 3.9 d): every horizontal plane in it
  // is crossed by one branch per column, so the average over planes is F / a^2 still. (Counting
  // the three contacts whose contact points lie in it whole would give 3 F d / (a^2 3.6 d), 17 %
  // low.) And a region narrower than the box in x and y, cutting the lattice mid-cell.
  region.lo = Vec3(0.3 * a, 0.2 * a, 0.3 * d);
  region.hi = Vec3(3.3 * a, 2.2 * a, 3.9 * d);
  EXPECT_NEAR(contactStress(model, state, ws, region)(2, 2), f / (a * a), 1e-9 * f / (a * a));
}

// A sphere pressed obliquely onto a fixed base-plate sphere: the force on the plate is the
// contact force the upper sphere exerts, along the line of centres (pointing down, -x here).
TEST(StressLoveWeber, BasePlateForceIsTheContactForceOnThePlate) {
  Model model;
  model.domain.lo = Vec3(-0.01, -0.01, -0.01);
  model.domain.hi = Vec3(0.01, 0.01, 0.01);
  model.gravity.setZero();
  model.n_threads = 1;
  State state;
  const double r = 1.0e-3;
  const Vec3 n = Vec3(1.0, 0.0, 1.0).normalized();
  addParticle(state, Vec3::Zero(), r, 2650.0, ElementType::kBasePlate);
  addParticle(state, -(2.0 * r - 2.0e-5) * n, r, 2650.0);  // below-left of the plate sphere
  addParticle(state, Vec3(0.005, 0.0, 0.0), r, 2650.0);   // far away
  prepareState(state, 0);
  Workspace ws;
  evaluateForces(model, state, ws);
  const Vec3 f = basePlateForce(model, state, ws);
  const double fn = normalStiffness(model.contact, r, r) * 2.0e-5;
  // The lower-left sphere pushes the plate sphere up and to the right (+n).
  EXPECT_NEAR(f.x(), fn * n.x(), 1e-9 * fn);
  EXPECT_NEAR(f.z(), fn * n.z(), 1e-9 * fn);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  EXPECT_NEAR((f - state.force[0]).norm(), 0.0, 1e-9 * fn);
}

// The grains' normal force on a wall (the seepage's base load) is the wall contact's normal
// force of the contact law, spring and dashpot, and no tension: with nothing else acting it is
// the force the evaluation puts on each sphere along the wall's normal.
TEST(StressLoveWeber, WallNormalForceIsTheWallContactsSpringAndDashpot) {
  Model model;
  model.domain.lo = Vec3(-0.01, -0.01, 0.0);
  model.domain.hi = Vec3(0.01, 0.01, 0.01);
  model.gravity.setZero();
  model.n_threads = 1;
  model.contact.damping_normal = 0.3;
  Wall base;
  base.point = Vec3::Zero();
  base.normal = Vec3::UnitZ();
  model.walls = {base};
  const double r = 1.0e-3, delta = 2.0e-5;
  for (double v : {-0.01, 0.0, 0.002}) {  // approaching, at rest, leaving
    SCOPED_TRACE(v);
    State state;
    addParticle(state, Vec3(0.0, 0.0, r - delta), r, 2650.0);
    addParticle(state, Vec3(0.005, 0.0, 4.0 * r), r, 2650.0);  // clear of the wall
    state.v[0] = Vec3(0.0, 0.0, v);
    prepareState(state, 1);
    Workspace ws;
    evaluateForces(model, state, ws);
    const double f = wallNormalForce(model, state, 0);
    EXPECT_NEAR(f, std::max(0.0, state.force[0].z()), 1e-9 * f + 1e-15);
    EXPECT_EQ(state.force[1].z(), 0.0);
    if (v == 0.0) {
      EXPECT_NEAR(f, normalStiffness(model.contact, r, 0.0) * delta, 1e-9 * f);
    }
  }
  // A leaving sphere whose dashpot outweighs its spring pulls on nothing.
  State state;
  addParticle(state, Vec3(0.0, 0.0, r - 1e-9), r, 2650.0);
  state.v[0] = Vec3(0.0, 0.0, 1.0);
  prepareState(state, 1);
  EXPECT_EQ(wallNormalForce(model, state, 0), 0.0);
  EXPECT_EQ(wallNormalForce(model, state, 3), 0.0);  // no such wall
}

// The same column lattice, grain by grain: each sphere has a contact above and below, each with
// F at r - delta/2 from its centre along z, and its share of the box is V_s / solid fraction =
// a^2 d, so every grain carries sigma_zz = 2 F (d/2) / (a^2 d) = F / a^2, the lattice's stress.
TEST(GrainStress, ColumnLatticeGrainsCarryTheLatticeStress) {
  ColumnLattice l(3, 3, 4);
  std::vector<ContactForce> contacts;
  touchingContacts(l.model, l.state, l.ws, contacts);
  ASSERT_EQ(contacts.size(), l.state.size());  // one below each grain
  const double sigma = normalStiffness(l.model.contact, l.r, l.r) * l.delta / (l.a * l.a);
  // Each grain's share of the box: a column's cross-section times the layer height.
  const double share = l.a * l.a * l.d, grain = (4.0 / 3.0) * M_PI * l.r * l.r * l.r;
  std::vector<Mat3> s;
  grainStress(l.model, l.state, contacts, grain / share, s);
  ASSERT_EQ(s.size(), l.state.size());
  for (const Mat3& g : s) {
    EXPECT_NEAR(g(2, 2), sigma, 1e-9 * sigma);
    EXPECT_NEAR(g(0, 0), 0.0, 1e-12 * sigma);
    EXPECT_NEAR(g(0, 2), 0.0, 1e-12 * sigma);
  }
}

// On an unequal, jittered, overlapping packing (a periodic box squeezed so that most pairs touch)
// the grains' tensors weighted by their shares sum to the box's Love-Weber stress times its
// volume (each branch split between its two grains), to round-off.
TEST(GrainStress, GrainsAverageToTheSpecimenStress) {
  const int n = 6;
  const double pitch = 1.9e-3;
  Model model;
  model.domain.lo = Vec3::Zero();
  model.domain.hi = Vec3::Constant(n * pitch);
  model.domain.periodic = {true, true, true};
  model.gravity.setZero();
  model.n_threads = 1;
  State state;
  Rng rng(5);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 x = (Vec3(i, j, k) + Vec3::Constant(0.5)) * pitch +
                       Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)) * 0.1e-3;
        addParticle(state, x, uniform(rng, 0.9e-3, 1.05e-3), 2650.0);
        state.v.back() = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)) * 0.01;
      }
  prepareState(state, 0);
  Workspace ws;
  evaluateForces(model, state, ws);
  std::vector<ContactForce> contacts;
  touchingContacts(model, state, ws, contacts);
  ASSERT_GT(contacts.size(), 2u * state.size());
  const double phi = 0.6;
  std::vector<Mat3> s;
  grainStress(model, state, contacts, phi, s);
  Mat3 sum = Mat3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = state.radius[i];
    sum += s[i] * ((4.0 / 3.0) * M_PI * r * r * r / phi);
  }
  StressRegion whole;
  whole.lo = model.domain.lo;
  whole.hi = model.domain.hi;
  const Mat3 box = contactStress(model, state, ws, whole) * whole.volume();
  const double scale = box.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  EXPECT_LT((sum - box).cwiseAbs().maxCoeff(), 1e-10 * scale);
}

// A sphere pressed onto the base wall by delta: the wall's force F = k_n delta acts at
// r - delta below the centre, so sigma_zz = F (r - delta) solid_fraction / V_s.
TEST(GrainStress, AWallContactCountsAtItsContactPoint) {
  const double r = 1.0e-3, delta = 2.0e-6;
  Model model;
  model.domain.lo = Vec3(0, 0, 0);
  model.domain.hi = Vec3(0.01, 0.01, 0.01);
  model.contact.damping_normal = 0.0;
  Wall base;
  base.normal = Vec3::UnitZ();
  model.walls.push_back(base);
  State state;
  addParticle(state, Vec3(0.005, 0.005, r - delta), r, 2650.0);
  prepareState(state, model.walls.size());
  const double f = normalStiffness(model.contact, r, 0.0) * delta;
  ASSERT_NEAR(wallContactForce(model, state, 0, 0), f, 1e-12 * f);
  std::vector<Mat3> s;
  grainStress(model, state, {}, 0.5, s);
  const double v = (4.0 / 3.0) * M_PI * r * r * r;
  EXPECT_NEAR(s[0](2, 2), f * (r - delta) * 0.5 / v, 1e-12 * f * r / v);
  EXPECT_NEAR(s[0](0, 0), 0.0, 1e-20);
}

}  // namespace
}  // namespace qs::core
