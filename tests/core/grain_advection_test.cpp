// The water the grains carry through the fixed cell faces (FluidModel::grain_advection):
// against Darcy's law in a bed compressed at a known rate (the flux relative to the grains, not
// through the fixed face, is what the gradient drives), the carried water as the transpose of
// the drag (the coupling conserves energy), and a bed translating rigidly that keeps its water.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/particles.h"
#include "core/pore_water.h"
#include "core/rng.h"

namespace qs::core {
namespace {

constexpr double kPi = std::numbers::pi;

double sphereVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// A region of nx x ny x nz cells of width w from the origin, periodic along x, water on.
Model cellBox(int nx, int ny, int nz, double w) {
  Model m;
  m.domain.lo = Vec3::Zero();
  m.domain.hi = Vec3(nx * w, ny * w, nz * w);
  m.domain.periodic = {true, false, false};
  m.fluid.enabled = true;
  m.fluid.grid.width = Vec3::Constant(w);
  m.fluid.grid.n = Vec3i(nx, ny, nz);
  m.fluid.grid.periodic = m.domain.periodic;
  m.n_threads = 1;
  return m;
}

// Grains of radius r scattered uniformly over the region (overlapping: the water needs no
// contacts) until the solid fraction reaches `solid`.
State scatteredBed(const Model& m, double r, double solid, std::uint64_t seed) {
  State s;
  Rng rng(seed);
  const Vec3 hi = m.domain.hi;
  const int n = static_cast<int>(solid * hi.prod() / sphereVolume(r));
  for (int i = 0; i < n; ++i) {
    addParticle(s, Vec3(uniform(rng, 0.0, hi.x()), uniform(rng, 0.0, hi.y()),
                        uniform(rng, 0.0, hi.z())), r, 2650.0);
  }
  prepareState(s, 0);
  return s;
}

// Moves the grains by their velocities over h (wrapped along the periodic x) and advances the
// water: a kinematic skeleton.
void moveAndAdvance(const Model& m, State& s, Workspace& ws, double h) {
  const double lx = m.domain.hi.x();
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.x[i] += h * s.v[i];
    s.x[i].x() -= lx * std::floor(s.x[i].x() / lx);
  }
  s.time += h;
  computePoreVolumes(m, s, ws);
  updatePorePressure(m, s, ws);
}

// Mean over each horizontal layer of faces l | l + 1 of the Darcy discharge the pressures drive,
// -(K/gamma_w) du/dz, and of the face's solid fraction S/A.
struct LayerFlux {
  std::vector<double> darcy, solid_fraction;
};
LayerFlux layerFlux(const Model& m, const State& s, const Workspace& ws) {
  const CellGrid& g = m.fluid.grid;
  const double k_over_gamma = m.fluid.permeability.z() / waterUnitWeight(m);
  const int per_layer = g.n.x() * g.n.y();
  LayerFlux out;
  for (int l = 0; l + 1 < g.n.z(); ++l) {
    double q = 0.0, sf = 0.0;
    for (int k = 0; k < g.n.y(); ++k) {
      for (int j = 0; j < g.n.x(); ++j) {
        const int c = g.index(j, k, l), d = g.index(j, k, l + 1);
        q += k_over_gamma * (s.fluid.pressure[c] - s.fluid.pressure[d]) / g.width.z();
        sf += ws.fluid.face_solid_area[c].z() / g.faceArea(2);
      }
    }
    out.darcy.push_back(q / per_layer);
    out.solid_fraction.push_back(sf / per_layer);
  }
  return out;
}

// A bed over a closed base, drained at the top, compressed towards the base at the strain rate
// e' (v_z = -e' z): the mixture does not cross a fixed plane, so Darcy's discharge relative to
// the grains is q = e' z and the excess pressure u(z) = gamma_w e' (H^2 - z^2) / (2K) (steady:
// c_v = K E_w/(gamma_w n) makes H^2/c_v ~ 30 steps here). The cell model with the carried water
// gives that flux at every face within 5 % and the base pressure within 3 %; driving the flux
// through the fixed faces instead (the seed's eq. 3 alone) gives the solid's share of it,
// (S/A) e' z = (1 - n) e' z, as the docs say.
TEST(GrainAdvection, CompressedBedDrivesDarcysRelativeFlux) {
  const int nz = 8;
  const double w = 4e-3, r = 0.5e-3, rate = 1.0;  // m, m, 1/s
  for (const bool advect : {true, false}) {
    Model m = cellBox(3, 3, nz, w);
    m.fluid.faces[5].condition = FaceCondition::kDrained;
    m.fluid.grain_advection = advect;
    State s = scatteredBed(m, r, 0.4, 7);
    Workspace ws;
    initFluid(m, s, ws);
    for (std::size_t i = 0; i < s.size(); ++i) s.v[i] = Vec3(0.0, 0.0, -rate * s.x[i].z());
    const double h = 1e-6;
    for (int k = 0; k < 300; ++k) moveAndAdvance(m, s, ws, h);  // strain 3e-4: the bed stays

    const LayerFlux lf = layerFlux(m, s, ws);
    const double gamma_w = waterUnitWeight(m), kz = m.fluid.permeability.z();
    for (int l = 0; l + 1 < nz; ++l) {
      const double z = (l + 1) * w;
      const double expected = advect ? rate * z : lf.solid_fraction[l] * rate * z;
      EXPECT_NEAR(lf.darcy[l], expected, 0.05 * rate * z)
          << (advect ? "carried" : "fixed-face") << " flux across the faces at z = " << z;
    }
    if (advect) {
      const CellGrid& g = m.fluid.grid;
      const double height = nz * w;
      double base = 0.0;
      for (int c = 0; c < g.n.x() * g.n.y(); ++c) base += s.fluid.pressure[c] / 9.0;
      const double z0 = 0.5 * w;
      const double theory = gamma_w * rate * (height * height - z0 * z0) / (2.0 * kz);
      EXPECT_NEAR(base, theory, 0.03 * theory) << "base cells' excess pressure";
    }
    // Carried or not, the water is conserved: what left through the top is in the balance.
    EXPECT_NEAR(waterBalanceError(s.fluid), 0.0, 1e-13 * totalWaterVolume(s.fluid));
  }
}

// The power the drag puts into the grains, sum_i drag_i . v_i, is what the carried water takes
// from the water's stored energy, -sum_f C_f (u_d - u_c) over the internal faces and the open
// ones: the carried flux is the transpose of the drag. Random grains, velocities and pressures,
// a drained top at 300 Pa and a drained side, both volume rules.
TEST(GrainAdvection, CarriedWaterIsTheTransposeOfTheDrag) {
  for (const bool centre_rule : {false, true}) {
    Model m = cellBox(3, 4, 5, 4e-3);
    m.fluid.centre_rule = centre_rule;
    m.fluid.faces[5].condition = FaceCondition::kDrained;
    m.fluid.faces[5].values = {300.0};
    m.fluid.faces[2].condition = FaceCondition::kDrained;
    m.fluid.permeability = Vec3::Constant(1e-9);  // the pressures stay as set over the step
    State s = scatteredBed(m, 0.7e-3, 0.35, 3);
    Rng rng(5);
    for (Vec3& v : s.v) v = Vec3(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    Workspace ws;
    initFluid(m, s, ws);
    for (int c = 0; c < m.fluid.grid.count(); ++c) {
      setCellPressure(m.fluid, s.fluid, c, uniform(rng, -2000.0, 2000.0));
    }
    s.time += 1e-7;
    computePoreVolumes(m, s, ws);
    updatePorePressure(m, s, ws);
    addFluidForces(m, s, ws);

    const FluidWorkspace& fw = ws.fluid;
    const CellGrid& g = m.fluid.grid;
    const std::vector<double>& u = s.fluid.pressure;
    double drag_power = 0.0;  // grain by grain, from their pieces
    for (std::size_t i = 0; i < s.size(); ++i) {
      forEachPiece(fw.pieces[i], [&](int k, double vol) {
        drag_power += vol * fw.force_factor[fw.pieces[i].cell[k]].dot(s.v[i]);
      });
    }
    double carried = 0.0;  // sum of C (u_to - u_from)
    for (std::size_t f = 0; f < fw.faces.size(); ++f) {
      carried += fw.face_advection[f] * (u[fw.faces[f].d] - u[fw.faces[f].c]);
    }
    for (int c = 0; c < g.count(); ++c) {
      const Vec3i p = g.cell(c);
      const double n = centre_rule ? s.fluid.pore_volume[c] / g.cellVolume() : 1.0;
      if (p.z() == g.n.z() - 1) {
        carried += g.faceArea(2) * n * fw.carried_velocity[c].z() * (300.0 - u[c]);
      }
      if (p.y() == 0) carried += -g.faceArea(1) * n * fw.carried_velocity[c].y() * (0.0 - u[c]);
    }
    EXPECT_GT(std::fabs(drag_power), 1e-6);  // W: not a trivial balance
    EXPECT_NEAR(drag_power, -carried, 1e-10 * std::fabs(drag_power))
        << (centre_rule ? "centre rule" : "exact pieces");
  }
}

// A bed translating rigidly along the periodic x through nearly impermeable water keeps its
// water: the carried water matches the solid's exact flux to second order in the step, so each
// cell's excess pressure stays within kilopascals at 5 um a step and falls fourfold when the
// step is halved; without the carried water the grains move through water that stays put, and
// the cells they leave and enter swing by hundreds of megapascals.
double translationSwing(bool advect, double h) {
  Model m = cellBox(4, 3, 3, 4e-3);
  m.fluid.grain_advection = advect;
  m.fluid.permeability = Vec3::Constant(1e-12);
  State s = scatteredBed(m, 0.6e-3, 0.4, 9);
  for (Vec3& v : s.v) v = Vec3(0.05, 0.0, 0.0);
  Workspace ws;
  initFluid(m, s, ws);
  double swing = 0.0;
  const int steps = static_cast<int>(std::lround(0.04 / h));  // 2 mm: half a cell
  for (int k = 0; k < steps; ++k) {
    moveAndAdvance(m, s, ws, h);
    for (double p : s.fluid.pressure) swing = std::max(swing, std::fabs(p));
  }
  return swing;
}

TEST(GrainAdvection, RigidlyTranslatingBedCarriesItsWater) {
  const double coarse = translationSwing(true, 1e-4), fine = translationSwing(true, 5e-5);
  const double fixed_face = translationSwing(false, 1e-4);
  std::printf("largest |u| over the translation: carried %.3g Pa (half the step: %.3g Pa), "
              "fixed-face %.3g Pa\n", coarse, fine, fixed_face);
  EXPECT_LT(coarse, 2e4);
  EXPECT_GT(coarse / fine, 3.0) << "second order in the step";
  EXPECT_GT(fixed_face, 1e8);
}

}  // namespace
}  // namespace qs::core
