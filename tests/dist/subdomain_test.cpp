// A run shared among ranks against the same run in one process: the state hash (every position,
// velocity, force and spring of every element) after the same steps must be the same bits,
// whatever the number of ranks this binary runs on (cmake/tests.cmake starts it at 1 to 4).
#include "dist/subdomain.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/io/checkpoint.h"
#include "core/measure.h"
#include "core/pore_water.h"
#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::dist {
namespace {

int worldRank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int worldSize() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

// The one-process hash after `steps` steps, computed on rank 0 and sent to all.
std::uint64_t oneProcessHash(test::Scene scene, std::int64_t steps) {
  std::uint64_t h = 0;
  if (worldRank() == 0) {
    core::advance(scene.model, scene.state, scene.ws, steps);
    h = core::stateHash(scene.state);
  }
  MPI_Bcast(&h, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  return h;
}

std::int64_t sumOverRanks(std::int64_t v, MPI_Comm comm = MPI_COMM_WORLD) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT64_T, MPI_SUM, comm);
  return v;
}

// The determinism pour (tests/core/test_scenes.h): 1 920 grains thrown down and along the
// periodic x axis into a box with walls, the longest axis x cut into one slab per rank. The
// grains on the base slide across the cuts and the seam with their wall and pair springs.
constexpr std::int64_t kPourSteps = 4000;
test::Scene pourScene() { return test::pour(24, 8, 10, 11, 1); }

TEST(Subdomain, PourIsBitIdenticalToOneProcess) {
  const std::uint64_t expected = oneProcessHash(pourScene(), kPourSteps);
  test::Scene scene = pourScene();
  Subdomain sub(MPI_COMM_WORLD, scene.model, scene.state);
  EXPECT_EQ(sub.bricks().shape(), std::to_string(worldSize()) + " x 1 x 1");  // slabs across x
  EXPECT_EQ(sumOverRanks(static_cast<std::int64_t>(sub.owned())), 1920);
  sub.advance(kPourSteps);
  EXPECT_EQ(sumOverRanks(static_cast<std::int64_t>(sub.owned())), 1920);
  EXPECT_GT(sub.dealings(), 3);  // the list was rebuilt, and the grains dealt, several times
  const std::uint64_t got = sub.hash();
  EXPECT_EQ(got, expected) << "on " << worldSize() << " ranks";
  if (worldSize() > 1) {
    // History crossed the cuts, and the periodic seam, with the grains that carried it.
    const std::int64_t moves = sumOverRanks(sub.movesWithSprings());
    const std::int64_t seam = sumOverRanks(sub.seamMovesWithSprings());
    if (worldRank() == 0) {
      std::printf("%d ranks: %lld grains changed owner with springs, %lld across the seam\n",
                  worldSize(), static_cast<long long>(moves), static_cast<long long>(seam));
    }
    EXPECT_GT(moves, 10);
    EXPECT_GT(seam, 0);
    EXPECT_GT(sumOverRanks(static_cast<std::int64_t>(sub.ghosts())), 0);
  }
}

TEST(Subdomain, GatheredStateIsTheOneProcessState) {
  // Not only the hash: the gathered state, candidate list and all, is the one process's.
  constexpr std::int64_t kSteps = 600;
  test::Scene one = pourScene();
  core::advance(one.model, one.state, one.ws, kSteps);
  test::Scene scene = pourScene();
  Subdomain sub(MPI_COMM_WORLD, scene.model, scene.state);
  sub.advance(kSteps);
  const core::State whole = sub.gather();
  if (worldRank() != 0) return;
  ASSERT_EQ(whole.size(), one.state.size());
  EXPECT_EQ(whole.x, one.state.x);
  EXPECT_EQ(whole.v, one.state.v);
  EXPECT_EQ(whole.force, one.state.force);
  EXPECT_EQ(whole.wall_spring, one.state.wall_spring);
  EXPECT_EQ(whole.contacts.offset, one.state.contacts.offset);
  EXPECT_EQ(whole.contacts.partner, one.state.contacts.partner);
  EXPECT_EQ(whole.contacts.spring, one.state.contacts.spring);
  EXPECT_EQ(whole.contacts.x_ref, one.state.contacts.x_ref);
  EXPECT_EQ(whole.step, kSteps);
}

TEST(Subdomain, RanksWithNoGrainsStepAlong) {
  // Slabs across the height, all but the lowest above the grains (which fall): every rank but
  // rank 0 owns nothing the whole run.
  constexpr std::int64_t kSteps = 1500;
  const std::uint64_t expected = oneProcessHash(pourScene(), kSteps);
  test::Scene scene = pourScene();
  const int n = worldSize();
  Bricks bricks = cutSlabs(scene.model, scene.state, 2, n);
  AxisCuts& z = bricks.axis[2];
  double z_top = 0.0;
  for (const core::Vec3& x : scene.state.x) z_top = std::max(z_top, x.z());
  for (int k = 1; k < n; ++k) z.cut[k] = z_top + 0.5e-3 + (z.hi - z_top) * (k - 1) / n;
  Subdomain sub(MPI_COMM_WORLD, scene.model, scene.state, &bricks);
  sub.advance(kSteps);
  if (sub.rank() > 0) {
    EXPECT_EQ(sub.owned(), 0u);
  }
  EXPECT_EQ(sub.hash(), expected) << "on " << n << " ranks";
}

TEST(Subdomain, CheckpointResumesOnAnyNumberOfRanks) {
  // Run on every rank, write the gathered state as a file, then resume it on each smaller number
  // of ranks (and on all of them): every continuation is the one-process run.
  constexpr std::int64_t kFirst = 900, kThen = 900;
  const std::uint64_t expected = oneProcessHash(pourScene(), kFirst + kThen);
  const std::string path = std::string(QS_BINARY_DIR) + "/dist_checkpoint_" +
                           std::to_string(worldSize()) + ".qs";
  {
    test::Scene scene = pourScene();
    Subdomain sub(MPI_COMM_WORLD, scene.model, scene.state);
    sub.advance(kFirst);
    const core::State whole = sub.gather();
    if (worldRank() == 0) app::writeSpecimen(whole, path);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const core::Model model = pourScene().model;
  for (int ranks = worldSize(); ranks >= 1; --ranks) {
    MPI_Comm part;
    MPI_Comm_split(MPI_COMM_WORLD, worldRank() < ranks ? 0 : MPI_UNDEFINED, worldRank(), &part);
    if (part == MPI_COMM_NULL) continue;
    const core::State whole = app::readSpecimen(path);
    Subdomain sub(part, model, whole);
    sub.advance(kThen);
    EXPECT_EQ(sub.hash(), expected) << "written on " << worldSize() << " ranks, resumed on "
                                    << ranks;
    MPI_Comm_free(&part);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (worldRank() == 0) std::remove(path.c_str());
}

// The pour into water: cells two grid pitches wide, real water's stiffness, a drained top,
// and water injected into a cell near a cut (as sand boiling injects it), so the pressure
// field is anything but uniform across the cuts.
test::Scene wetPourScene(double cell = 4.4e-3) {
  test::Scene s = pourScene();
  core::FluidModel& f = s.model.fluid;
  f.enabled = true;
  f.grid = core::coveringGrid(s.model.domain, cell, s.model.domain.hi.z());
  f.bulk_modulus = 2.2e8;
  f.density = 1000.0;
  f.permeability = core::Vec3::Constant(1.0e-3);
  f.scheme = core::FluidModel::Scheme::kImplicit;
  f.faces[5].condition = core::FaceCondition::kDrained;
  f.sources = {core::windowSource(core::Vec3i(6, 1, 0), 2.0e-7, 0.0, 1.0)};
  core::initFluid(s.model, s.state, s.ws);
  core::evaluateForces(s.model, s.state, s.ws);
  return s;
}

TEST(Subdomain, PourIntoWaterIsBitIdenticalToOneProcess) {
  constexpr std::int64_t kSteps = 2000;
  test::Scene one = wetPourScene();
  std::uint64_t expected = 0;
  double balance = 0.0, injected = 0.0;
  if (worldRank() == 0) {
    core::advance(one.model, one.state, one.ws, kSteps);
    expected = core::stateHash(one.state);
    balance = core::waterBalanceError(one.state.fluid);
    injected = one.state.fluid.source_inflow;
  }
  MPI_Bcast(&expected, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  test::Scene scene = wetPourScene();
  Subdomain sub(MPI_COMM_WORLD, scene.model, scene.state);
  sub.forgetFarCells();  // the hash below then shows that no rank reads beyond its halo
  EXPECT_EQ(sub.bricks().shape(), std::to_string(worldSize()) + " x 1 x 1");
  const std::vector<double>& cut = sub.bricks().axis[0].cut;
  for (std::size_t k = 1; k + 1 < cut.size(); ++k) {
    const double cells = cut[k] / 4.4e-3;  // on cell faces
    EXPECT_NEAR(cells, std::round(cells), 1e-9);
  }
  // The pressure solve is shared: every tile is solved by one rank. (12 cells across x: two
  // tiles, of 8 and 4 cells. On two ranks the cut follows the grains to the middle, 6 cells,
  // through the first tile, which the first rank solves, beside the second rank's grains.)
  const auto solved = static_cast<std::int64_t>(sub.solveTiles().size());
  EXPECT_EQ(sumOverRanks(solved),
            static_cast<std::int64_t>(core::pressureTiles(scene.model.fluid.grid).size()));
  if (worldSize() == 2) {
    EXPECT_EQ(solved, 1);
    EXPECT_NEAR(cut[1] / 4.4e-3, 6.0, 1e-9);
    EXPECT_EQ(sub.ownedCells(), 6u * 4u * 7u);
  }
  sub.advance(kSteps);
  EXPECT_EQ(sub.hash(), expected) << "on " << worldSize() << " ranks";
  const core::State whole = sub.gather();
  if (worldRank() == 0) {
    // The water is conserved as in one process: the same balance, to the bit, with the
    // source's rate times the time in.
    EXPECT_NEAR(injected, 2.0e-7 * whole.time, 1e-9 * injected);
    EXPECT_EQ(core::waterBalanceError(whole.fluid), balance);
    EXPECT_LT(std::abs(balance), 1e-12 * core::totalWaterVolume(whole.fluid));
  }
}

// Dealt again halfway, by the ranks' speeds (here made up, rank r as fast as r + 1), as a run
// deals them when a rank lags (app/cli/shared_run.cpp): the grains, their springs and the
// water go to the new bricks and the bits are the one process's.
TEST(Subdomain, PourIntoWaterDealtAgainBySpeedIsOneProcessBits) {
  constexpr std::int64_t kSteps = 2000;
  const std::uint64_t expected = oneProcessHash(wetPourScene(), kSteps);
  test::Scene scene = wetPourScene();
  auto sub = std::make_unique<Subdomain>(MPI_COMM_WORLD, scene.model, scene.state);
  sub->advance(kSteps / 2);
  const Subdomain::Load load = sub->load();
  ASSERT_EQ(load.speed.size(), static_cast<std::size_t>(worldSize()));
  EXPECT_GE(load.imbalance, 1.0);
  std::vector<double> speed(static_cast<std::size_t>(worldSize()));
  for (int r = 0; r < worldSize(); ++r) speed[r] = r + 1.0;
  core::State whole;
  core::Workspace measures;
  sub->gatherAll(scene.model, whole, measures);
  const Bricks bricks = cutBricks(scene.model, whole, worldSize(), speed);
  sub = std::make_unique<Subdomain>(MPI_COMM_WORLD, scene.model, whole, &bricks);
  sub->forgetFarCells();
  if (worldSize() > 1) {
    // The first rank, the slowest, owns fewer than the last.
    std::vector<std::int64_t> owned(static_cast<std::size_t>(worldSize()));
    const auto mine = static_cast<std::int64_t>(sub->owned());
    MPI_Allgather(&mine, 1, MPI_INT64_T, owned.data(), 1, MPI_INT64_T, MPI_COMM_WORLD);
    EXPECT_LT(owned.front(), owned.back());
  }
  sub->advance(kSteps / 2);
  EXPECT_EQ(sub->hash(), expected) << "on " << worldSize() << " ranks";
}

// The same pour on cells of 2.2 mm: 24 x 8 x 14 cells. Across the periodic x three tile
// widths, an odd number: the last two make one tile, 16 cells long, so that red and black
// alternate across the seam; two tiles up z. On 2 ranks the cut at 12 cells crosses the long
// tile, which the second rank solves; on 3 (cuts at 8 and 16) the middle rank solves nothing
// and the last the long tile; on 4 the bricks are 2 x 1 x 2 (x and z are the axes with a tile
// for each part), so tiles meet across cuts along two axes.
TEST(Subdomain, PressureSolveAcrossTilesOfEveryColourIsOneProcessBits) {
  constexpr std::int64_t kSteps = 1000;
  const std::uint64_t expected = oneProcessHash(wetPourScene(2.2e-3), kSteps);
  test::Scene scene = wetPourScene(2.2e-3);
  const core::CellGrid& g = scene.model.fluid.grid;
  ASSERT_EQ(g.n, core::Vec3i(24, 8, 14));
  ASSERT_EQ(core::pressureTiles(g).size(), 4u);
  const std::vector<int> colour = core::pressureTileColours(g);
  EXPECT_EQ(*std::max_element(colour.begin(), colour.end()), 1);
  Subdomain sub(MPI_COMM_WORLD, scene.model, scene.state);
  const std::string shapes[] = {"1 x 1 x 1", "2 x 1 x 1", "3 x 1 x 1", "2 x 1 x 2"};
  EXPECT_EQ(sub.bricks().shape(), shapes[worldSize() - 1]);
  // Each rank keeps the cells within three of those it sums (its brick's) and within one of
  // those it solves: layers of 8 x 14 cells beside its own. On 2 ranks the first keeps three
  // on either side, the second three above and five below (to one beside the long tile); on
  // 3 the first two keep three on either side, the last (8 cells wide, solving 16) twelve. The
  // others' cells are set to NaN: the hash below then shows that no rank reads them.
  const auto owned_cells = static_cast<std::int64_t>(sub.ownedCells());
  EXPECT_EQ(sumOverRanks(owned_cells), g.count());
  const auto solved = static_cast<std::int64_t>(sub.solveTiles().size());
  EXPECT_EQ(sumOverRanks(solved), 4);
  if (worldSize() == 2) {
    EXPECT_NEAR(sub.bricks().axis[0].cut[1] / 2.2e-3, 12.0, 1e-9);
    EXPECT_EQ(sub.haloCells(), (worldRank() == 0 ? 6u : 8u) * 8u * 14u);
    EXPECT_EQ(solved, 2);
  }
  if (worldSize() == 3) {
    EXPECT_EQ(sub.haloCells(), (worldRank() == 2 ? 12u : 6u) * 8u * 14u);
    EXPECT_EQ(solved, worldRank() == 1 ? 0 : 2);
  }
  if (worldSize() > 1) {
    EXPECT_GT(sub.haloCells(), 0u);
    EXPECT_LT(static_cast<std::int64_t>(sub.haloCells()), g.count() - owned_cells);
  }
  sub.forgetFarCells();
  sub.advance(kSteps);
  EXPECT_GT(sub.workspace().fluid.last_iterations, 0);
  EXPECT_EQ(sub.hash(), expected) << "on " << worldSize() << " ranks, bricks "
                                  << sub.bricks().shape();
}

// Nine grains in water about the corner where four cells meet in x and y, the middle one on
// it, falling onto a base: periodic in x, walls in y. On 4 ranks the bricks are 2 x 2 with their
// cuts through that corner, so the middle grain's volume goes to cells of four ranks.
test::Scene cornerScene() {
  constexpr double kCell = 4.4e-3;
  test::Scene s;
  // Two tiles of the pressure solve (core::kTileEdge cells) a side across x and y.
  constexpr double kSide = 2 * core::kTileEdge * kCell;
  s.model = test::pourBox(core::Vec3(kSide, kSide, 2 * kCell), 1);
  core::Model& m = s.model;
  core::Rng rng(5);
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      const core::Vec3 x(0.5 * kSide + i * 2.3e-3, 0.5 * kSide + j * 2.3e-3,
                         1.0e-3 + 0.2e-3 * (i + j + 2));
      core::addParticle(s.state, x, 1.0e-3, test::kQuartzDensity);
      for (int a = 0; a < 3; ++a) s.state.v.back()[a] = core::uniform(rng, -0.05, 0.05);
    }
  }
  m.dt = 0.25 * core::stableTimeStep(m.contact, s.state.radius, s.state.mass);
  core::FluidModel& f = m.fluid;
  f.enabled = true;
  f.grid = core::coveringGrid(m.domain, kCell, m.domain.hi.z());
  f.bulk_modulus = 2.2e8;
  f.permeability = core::Vec3::Constant(1.0e-4);
  f.faces[5].condition = core::FaceCondition::kDrained;
  core::prepareState(s.state, m.walls.size());
  core::initFluid(m, s.state, s.ws);
  core::evaluateForces(m, s.state, s.ws);
  return s;
}

TEST(Subdomain, SphereAtACornerGivesItsPiecesToCellsOfFourRanks) {
  constexpr std::int64_t kSteps = 800;
  const std::uint64_t expected = oneProcessHash(cornerScene(), kSteps);
  test::Scene scene = cornerScene();
  const int n = worldSize();
  const Bricks bricks = n == 4 ? cutGrid(scene.model, scene.state, core::Vec3i(2, 2, 1))
                               : cutBricks(scene.model, scene.state, n);
  if (n == 4) {
    // The middle grain (number 4) straddles both cuts: its cells belong to four ranks.
    const core::CellGrid& g = scene.model.fluid.grid;
    EXPECT_EQ(bricks.axis[0].cut[1], core::kTileEdge * 4.4e-3);
    EXPECT_EQ(bricks.axis[1].cut[1], core::kTileEdge * 4.4e-3);
    const core::SpherePieces& sp = scene.ws.fluid.pieces[4];
    std::vector<int> owners;
    core::forEachPiece(sp, [&](int k, double) {
      const core::Vec3i c = g.cell(sp.cell[k]);
      owners.push_back(bricks.owner(g.centre(c.x(), c.y(), c.z())));
    });
    std::sort(owners.begin(), owners.end());
    owners.erase(std::unique(owners.begin(), owners.end()), owners.end());
    EXPECT_EQ(owners, (std::vector<int>{0, 1, 2, 3}));
  }
  Subdomain sub(MPI_COMM_WORLD, scene.model, scene.state, &bricks);
  sub.forgetFarCells();
  sub.advance(kSteps);
  EXPECT_EQ(sub.hash(), expected) << "on " << n << " ranks, bricks " << bricks.shape();
}

}  // namespace
}  // namespace qs::dist
