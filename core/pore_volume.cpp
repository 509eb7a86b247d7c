// Cell pore volumes (seed point 1): PV = V_cell - (solid volume in the cell), with each sphere's
// volume split exactly among the (at most 2 x 2 x 2) cells it overlaps.
//
// Speed. The split costs nothing for a sphere wholly inside one cell, a cap formula when one
// plane cuts it, one corner volume (sphere_box.h, three arctangents, shared with the cut-face
// areas) for two planes and ten arctangents for three. Each sphere's pieces are kept in the
// workspace with the centre they were computed at; a sphere that has not moved (base plate, a
// frozen skeleton, a settled grain at rest) is skipped. The moved spheres are grouped by their
// split mask and split batch by batch (the split has no branches but the one on the mask, so a
// batch runs without mispredictions). All of it runs per fixed chunk of particles, in parallel,
// and the chunks' per-cell sums are added in chunk order (pore_workspace.h), so the result does
// not depend on the thread count. A chunk's partial is cleared and added only over the box of
// cells its spheres reach (their extent, x - r to x + r on each axis), which for a chunk of
// nearby particles is a small block of the grid.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/boundary.h"
#include "core/parallel.h"
#include "core/pore_water.h"
#include "core/sphere_box.h"
#include "core/sphere_split_lanes.h"

namespace qs::core {

namespace {

// floor(t) for |t| < 1e9 (beyond, clamped: a cell index far outside the grid either way).
inline int floorIndex(double t) {
  t = smaller(larger(t, -1.0e9), 1.0e9);
  const int i = static_cast<int>(t);
  return i - (t < i ? 1 : 0);
}

// The cells of the pieces and the plane offsets (the split itself is done in batches by mask,
// see computePoreVolumes). Cells for all eight m (on an unsplit axis both entries are its one
// cell): the per-cell sum and the forces then run without branches. Returns the split mask.
int locateSphere(const CellGrid& g, const Vec3& inv_width, const Vec3& x, double r,
                 SpherePieces& sp, Vec3& plane) {
  int mask = 0;
  std::array<std::array<int, 2>, 3> at;  // per axis: the lower and upper cell's index term
  const int stride[3] = {1, g.n[0], g.n[0] * g.n[1]};
  for (int a = 0; a < 3; ++a) {
    // (A plane within round-off of the sphere's surface may or may not count: its piece is ~0.)
    int lo = floorIndex((x[a] - r - g.origin[a]) * inv_width[a]);
    int hi = floorIndex((x[a] + r - g.origin[a]) * inv_width[a]);
    const int n = g.n[a];
    if (!g.periodic[a]) {
      // The outer cells reach to infinity: nothing of the sphere is lost outside the grid.
      lo = std::clamp(lo, 0, n - 1);
      hi = std::clamp(hi, 0, n - 1);
    }
    hi = std::min(hi, lo + 1);  // cells >= a diameter wide: a second plane cuts nothing
    mask |= (hi > lo ? 1 : 0) << a;
    plane[a] = g.origin[a] + hi * g.width[a] - x[a];
    int c0 = lo, c1 = hi;
    if (c0 < 0 || c0 >= n) c0 = ((c0 % n) + n) % n;  // periodic wrap
    if (c1 < 0 || c1 >= n) c1 = ((c1 % n) + n) % n;
    at[a][0] = c0 * stride[a];
    at[a][1] = c1 * stride[a];
  }
  sp.x = x;
  sp.mask = mask;
  for (int m = 0; m < 8; ++m) {
    sp.cell[m] = at[0][m & 1] + at[1][(m >> 1) & 1] + at[2][(m >> 2) & 1];
  }
  return mask;
}

// locateSphere for a batch of spheres in SIMD lanes, in two parts: the per-axis arithmetic
// (cell range, split, plane offset) as one loop over the lanes, then the pieces' cells one
// sphere at a time. Every value is computed as locateSphere computes it (floorIndex, the clamps
// and the plane offset term for term), so the results are the same bits. A periodic wrap is one
// period's add or subtract; a sphere further out (never, for wrapped positions) is `far` and
// left to locateSphere.
struct LocateBatch {
  static constexpr int kCapacity = 32;
  template <class T>
  using Lane = std::array<T, kCapacity>;
  alignas(64) std::array<Lane<double>, 3> x;  // in: centres, m
  alignas(64) Lane<double> r;                 // in: radii, m
  alignas(64) std::array<Lane<double>, 3> plane;  // out: plane offsets, m
  alignas(64) std::array<Lane<std::int32_t>, 3> at_lo, at_hi;  // out: cell index terms
  alignas(64) Lane<std::int32_t> mask, far;
  alignas(64) Lane<std::int32_t> skip;  // in: 1 for a sphere the extent leaves out
  // out: per axis the least x - r and the greatest x + r of the lanes not skipped (NaNs left
  // out), and whether any of theirs is NaN (ChunkExtent::add, lane by lane).
  std::array<double, 3> lo, hi;
  std::int32_t bad;
};

struct LocateAxis {
  double origin, inv_width, width;
  std::int32_t n, stride;
  bool periodic;
};

[[gnu::target_clones("avx512f", "avx2", "default")]] void locateLanes(
    const std::array<LocateAxis, 3>& axes, int count, LocateBatch& b) {
  for (int k = 0; k < count; ++k) b.mask[k] = 0, b.far[k] = 0;
  for (int a = 0; a < 3; ++a) {
    const LocateAxis ax = axes[a];
    const double* const x = b.x[a].data();
#pragma omp simd
    for (int k = 0; k < count; ++k) {
      // floorIndex of both ends (larger/smaller as plain comparisons: the same results).
      double tl = (x[k] - b.r[k] - ax.origin) * ax.inv_width;
      double th = (x[k] + b.r[k] - ax.origin) * ax.inv_width;
      tl = tl > -1.0e9 ? tl : -1.0e9;
      tl = tl < 1.0e9 ? tl : 1.0e9;
      th = th > -1.0e9 ? th : -1.0e9;
      th = th < 1.0e9 ? th : 1.0e9;
      const std::int32_t il = static_cast<std::int32_t>(tl), ih = static_cast<std::int32_t>(th);
      std::int32_t lo = il - (tl < il ? 1 : 0);
      std::int32_t hi = ih - (th < ih ? 1 : 0);
      if (!ax.periodic) {
        lo = lo < 0 ? 0 : (lo > ax.n - 1 ? ax.n - 1 : lo);
        hi = hi < 0 ? 0 : (hi > ax.n - 1 ? ax.n - 1 : hi);
      }
      hi = hi < lo + 1 ? hi : lo + 1;
      b.mask[k] |= (hi > lo ? 1 : 0) << a;
      b.plane[a][k] = ax.origin + hi * ax.width - x[k];
      b.far[k] |= (lo < -ax.n) | (lo >= 2 * ax.n) | (hi < -ax.n) | (hi >= 2 * ax.n);
      const std::int32_t c0 = lo < 0 ? lo + ax.n : (lo >= ax.n ? lo - ax.n : lo);
      const std::int32_t c1 = hi < 0 ? hi + ax.n : (hi >= ax.n ? hi - ax.n : hi);
      b.at_lo[a][k] = c0 * ax.stride;
      b.at_hi[a][k] = c1 * ax.stride;
    }
    // (A min and max taken lane by lane and then over the lanes: exact, in any order.)
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lo = inf, hi = -inf;
    std::int32_t bad = 0;
#pragma omp simd reduction(min : lo) reduction(max : hi) reduction(| : bad)
    for (int k = 0; k < count; ++k) {
      const double l = b.skip[k] ? inf : x[k] - b.r[k], h = b.skip[k] ? -inf : x[k] + b.r[k];
      lo = l < lo ? l : lo;
      hi = h > hi ? h : hi;
      bad |= static_cast<std::int32_t>(!(l == l)) | static_cast<std::int32_t>(!(h == h));
    }
    b.lo[a] = lo, b.hi[a] = hi;
    b.bad = a == 0 ? bad : (b.bad | bad);
  }
}

// The centre rule: the whole sphere in its centre's cell (every cell entry written, as above).
void centreRulePieces(const CellGrid& g, const Vec3& x, double r, SpherePieces& sp) {
  sp.x = x;
  sp.mask = 0;
  sp.cell.fill(g.index(g.cellOf(x)));
  sp.value[0] = 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// A batch's splits (lanes 0 .. count - 1, all with split mask kMask) into the pieces of spheres
// order[0 .. count - 1], packed (SpherePieces): only the values the mask has.
template <int kMask>
void storeSplitsOf(const SplitBatch& b, int count, const std::int32_t* order,
                   std::vector<SpherePieces>& pieces) {
  for (int k = 0; k < count; ++k) {
    SpherePieces& sp = pieces[static_cast<std::size_t>(order[k])];
    const auto volume = [&](int m, double& v) { v = b.volume[m][k]; };
    forEachPieceOf<kMask>(sp, volume);
    const auto area = [&](int a, int m_lo, int, double& v) { v = b.area[a][cutFaceIndex(a, m_lo)][k]; };
    forEachCutFaceOf<kMask>(sp, area);
  }
}

void storeSplits(int mask, const SplitBatch& b, int count, const std::int32_t* order,
                 std::vector<SpherePieces>& pieces) {
  withSplitMask(mask, [&](auto m) __attribute__((always_inline)) { storeSplitsOf<m()>(b, count, order, pieces); });
}

// The extent of a chunk's spheres, per axis the least x - r and the greatest x + r (a NaN
// centre or radius: `bad`), and the box of cells it reaches. Each end is located as
// locateSphere and locateLanes locate a sphere's (floor of the same arithmetic, which is
// monotone), so the box holds every cell of the chunk's pieces. On a periodic axis a box that
// wraps takes the whole axis.
struct ChunkExtent {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  bool bad = false;
  // A batch's extent (LocateBatch::lo, hi, bad): the same as adding its spheres one by one.
  void add(const LocateBatch& b) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = b.lo[a] < lo[a] ? b.lo[a] : lo[a];
      hi[a] = b.hi[a] > hi[a] ? b.hi[a] : hi[a];
    }
    bad |= b.bad != 0;
  }
  ChunkBox box(const CellGrid& g, const Vec3& inv_width) const {
    ChunkBox b;
    if (!(lo[0] <= hi[0])) return b;  // no spheres
    for (int a = 0; a < 3; ++a) {
      int l = floorIndex((lo[a] - g.origin[a]) * inv_width[a]);
      int h = floorIndex((hi[a] - g.origin[a]) * inv_width[a]);
      if (!g.periodic[a]) {
        l = std::clamp(l, 0, g.n[a] - 1);
        h = std::clamp(h, 0, g.n[a] - 1);
      } else if (l < 0 || h >= g.n[a]) {
        l = 0, h = g.n[a] - 1;
      }
      if (bad) l = 0, h = g.n[a] - 1;
      b.lo[a] = l, b.hi[a] = h + 1;
    }
    return b;
  }
};

// The water's boundary moves with the side and plate elements (boundary.h): each adds its
// pass-on area times its outward travel, dv, to its cells, shared by its volume pieces. For the
// water such an element is then a body of net volume V - dv: it takes (1 - dv/V) of its
// cross-section from the cells' face solid areas too (whose cut-face forces pore_force.cpp
// scales alike, with the element's drag share; moved_fraction keeps dv/V for it). Serial, in
// particle order, over the elements the chunks listed (only boundary elements do anything).
void addMovedBoundaryVolume(const Model& model, const OpenFaces& open, State& state,
                            Workspace& ws) {
  FluidWorkspace& fw = ws.fluid;
  const BoundaryModel& b = model.boundary;
  const bool advect = model.fluid.grain_advection;
  std::vector<double>& pv = state.fluid.pore_volume;
  for (int k = 0; k < kSumChunks; ++k) {
    const std::size_t at = sumChunkBegin(ws, state.size(), k);
    const std::int32_t* listed = fw.passing_on.data() + at;
    for (std::int32_t j = 0; j < fw.n_passing_on[k]; ++j) {
      const std::size_t i = static_cast<std::size_t>(listed[j]);
      if (model.fluid.dry(state.type[i])) {
        fw.moved_fraction[at + j] = 0.0;
        continue;
      }
      const PassOn p = pressurePassOn(b, state.type[i], state.radius[i], i);
      const double dv = p.area * p.sign * (state.travel[i][p.axis] - p.reference);
      const SpherePieces& sp = fw.pieces[i];
      double v = 0.0;
      forEachPiece(sp, [&](int, double vol) { v += vol; });
      forEachPiece(sp, [&](int m, double vol) { pv[sp.cell[m]] += dv * (vol / v); });
      const double f = dv / v;
      forEachCutFace(sp, [&](int a, int m_lo, int, double area) {
        fw.face_solid_area[sp.cell[m_lo]][a] -= f * area;
      });
      if (advect && !open.beyond(state.x[i], state.radius[i])) {
        const Vec3 carried = f * state.v[i];
        forEachPiece(sp, [&](int m, double vol) { fw.cell_moment[sp.cell[m]] -= vol * carried; });
      }
      fw.moved_fraction[at + j] = f;
    }
  }
}

}  // namespace

void computePoreVolumes(const Model& model, State& state, Workspace& ws) {
  const FluidModel& fm = model.fluid;
  FluidState& fs = state.fluid;
  if (fs.pressure.size() != static_cast<std::size_t>(fm.grid.count())) {
    initFluid(model, state, ws);
    return;
  }
  prepareFluidWorkspace(model, state, ws);
  FluidWorkspace& fw = ws.fluid;
  const std::size_t n = state.size();
  const CellGrid& g = fm.grid;
  const int n_cells = g.count();
  const bool centre_rule = fm.centre_rule;
  const bool list_passing_on = model.boundary.moving_water_boundary;
  // The grains' velocities for the water they carry (pore_pressure.cpp): v^{n+1/2}, the one
  // that moved them over the step.
  const bool advect = fm.grain_advection;
  const OpenFaces open = openFaces(fm);
  const bool any_dry = fm.dry_types != 0;
  // (One process of a shared run: the copies of others' elements that reach none of the cells it
  // sums add nothing it keeps, Workspace::copy_kind.)
  const std::uint8_t* const copy_kind = ws.copy_kind.empty() ? nullptr : ws.copy_kind.data();
  const auto unneeded = [&](std::size_t i) {
    return copy_kind != nullptr && copy_kind[i] == kCopyReachingNothing;
  };
  const Vec3 inv_width = g.width.cwiseInverse();
  const double vc = g.cellVolume();
  const int stride[3] = {1, g.n[0], g.n[0] * g.n[1]};
  std::array<LocateAxis, 3> axes;
  for (int a = 0; a < 3; ++a) {
    axes[a] = {g.origin[a], inv_width[a], g.width[a], g.n[a], stride[a], g.periodic[a]};
  }
  // One thread takes the chunks in order and adds each chunk's partial to the cells' totals as
  // soon as it is summed, while it is in cache: the same additions in the same order as step 5
  // below (each cell's total from zero, the chunks that reach it in chunk order), so the same
  // bits, with one partial that every chunk reuses.
  const int n_threads = threadCount(model);
  const bool in_order = n_threads == 1;
  const std::size_t partials = (in_order ? 1u : static_cast<std::size_t>(kSumChunks)) * n_cells;
  if (fw.chunk_content.size() < partials) {
    fw.chunk_content.assign(partials, Eigen::Vector4d::Zero());
    fw.chunk_face_area.assign(partials, Vec3::Zero());
  }
  // The kept cells' runs along x of row `row`, [row_run_at[row], row_run_at[row + 1]).
  const auto forKeptRuns = [&](int row, auto&& f) {
    for (int j = fw.row_run_at[row]; j < fw.row_run_at[row + 1]; ++j) f(fw.cell_runs[j]);
  };
  if (in_order) {
    for (const CellRun& run : fw.cell_runs) {
      std::fill(fw.cell_content.begin() + run.begin(g.n[0]),
                fw.cell_content.begin() + run.end(g.n[0]), Eigen::Vector4d::Zero());
      std::fill(fw.face_solid_area.begin() + run.begin(g.n[0]),
                fw.face_solid_area.begin() + run.end(g.n[0]), Vec3::Zero());
    }
  }
  // Each thread's scratch for the splits, as long as the longest chunk (grown, never shrunk).
  std::size_t longest = 0;
  for (int k = 0; k < kSumChunks; ++k) {
    longest = std::max(longest, sumChunkBegin(ws, n, k + 1) - sumChunkBegin(ws, n, k));
  }
  if (fw.split_scratch.size() < static_cast<std::size_t>(n_threads)) fw.split_scratch.resize(n_threads);
  for (FluidWorkspace::SplitScratch& s : fw.split_scratch) {
    if (s.mask.size() >= longest) continue;
    s.plane.resize(longest);
    s.mask.resize(longest);
    s.order.resize(longest);
  }
  BlockDealer& chunks = fw.chunks;
  chunks.reset(kSumChunks);
#pragma omp parallel num_threads(n_threads)
  {
    LocateBatch locate;
    // Chunk by chunk (pore_workspace.h): each chunk's pieces stay in cache from locating to
    // summing. Each thread takes its own share of the chunks, the same share (and particles) in
    // every stage, so the pieces stay in its cache from step to step; a thread held up elsewhere
    // has its last chunks taken by the other (BlockDealer: a chunk's result does not depend on
    // which thread computes it).
    FluidWorkspace::SplitScratch& scratch = fw.split_scratch[omp_get_thread_num()];
    const auto sumChunk = [&](int k) {
      const std::size_t begin = sumChunkBegin(ws, n, k), end = sumChunkBegin(ws, n, k + 1);
      // (Indexed by particle less the chunk's first.)
      Vec3* const split_plane = scratch.plane.data();
      std::int8_t* const split_mask = scratch.mask.data();
      // 1. Which spheres moved, their cells and plane offsets (mask, or -1: unmoved / centre
      // rule).
      std::array<std::int32_t, 9> start{};
      // The cells the chunk's pieces lie in.
      ChunkBox box;
      ChunkExtent extent;
      if (centre_rule) {
        // (One cell a sphere: the box of those cells.)
        box.lo = {g.n[0], g.n[1], g.n[2]};
        for (std::size_t i = begin; i < end; ++i) {
          SpherePieces& sp = fw.pieces[i];
          split_mask[i - begin] = -1;
          fw.piece_mask[i] = 0;
          if (unneeded(i)) continue;
          if (!(sp.x == state.x[i])) centreRulePieces(g, state.x[i], state.radius[i], sp);
          const Vec3i p = g.cell(sp.cell[0]);
          for (int a = 0; a < 3; ++a) {
            box.lo[a] = std::min(box.lo[a], p[a]), box.hi[a] = std::max(box.hi[a], p[a] + 1);
          }
        }
        if (begin == end) box = ChunkBox{};
        start[0] = static_cast<std::int32_t>(end - begin);
      }
      for (std::size_t i0 = begin; i0 < end && !centre_rule; i0 += LocateBatch::kCapacity) {
        const int count = static_cast<int>(std::min<std::size_t>(LocateBatch::kCapacity, end - i0));
        for (int j = 0; j < count; ++j) {
          const Vec3& x = state.x[i0 + j];
          locate.x[0][j] = x[0], locate.x[1][j] = x[1], locate.x[2][j] = x[2];
          locate.r[j] = state.radius[i0 + j];
          locate.skip[j] = unneeded(i0 + j) ? 1 : 0;
        }
        locateLanes(axes, count, locate);
        extent.add(locate);
        for (int j = 0; j < count; ++j) {
          const std::size_t i = i0 + j;
          SpherePieces& sp = fw.pieces[i];
          // The split writes the values' lines in mask order, not particle order: fetched now,
          // in order, they are in cache by then.
          prefetchPieces(fw.pieces, i, false, true, locate.mask[j] == 7);
          int mask = -1;
          if (unneeded(i)) {
            // (Its pieces are left as they were, with the centre they were computed at.)
          } else if (sp.x == state.x[i] || locate.far[j]) {
            // Unmoved (the cached pieces are exact), or beyond one period (never, for wrapped
            // positions): located one at a time.
            if (!(sp.x == state.x[i])) {
              mask = locateSphere(g, inv_width, state.x[i], state.radius[i], sp, split_plane[i - begin]);
            }
          } else {
            mask = locate.mask[j];
            sp.x = state.x[i];
            sp.mask = mask;
            const std::int32_t at[3][2] = {{locate.at_lo[0][j], locate.at_hi[0][j]},
                                           {locate.at_lo[1][j], locate.at_hi[1][j]},
                                           {locate.at_lo[2][j], locate.at_hi[2][j]}};
            for (int m = 0; m < 8; ++m) {
              sp.cell[m] = at[0][m & 1] + at[1][(m >> 1) & 1] + at[2][(m >> 2) & 1];
            }
            split_plane[i - begin] = {locate.plane[0][j], locate.plane[1][j], locate.plane[2][j]};
          }
          split_mask[i - begin] = static_cast<std::int8_t>(mask);
          fw.piece_mask[i] = static_cast<std::int8_t>(sp.mask);
          ++start[mask + 1];
        }
      }
      // 2. Group them by mask (counting sort): every batch then takes one path through the
      // split, without mispredicted branches, and consecutive spheres overlap in the pipeline.
      std::int32_t* const order = scratch.order.data();
      start[0] = 0;
      for (int m = 0; m < 8; ++m) start[m + 1] += start[m];
      for (std::size_t i = begin; i < end; ++i) {
        const int mask = split_mask[i - begin];
        if (mask >= 0) order[start[mask]++] = static_cast<std::int32_t>(i);
      }
      // 3. The splits, a batch of one mask at a time in SIMD lanes (sphere_split_lanes.h: the
      // same bits as one sphere at a time, so neither the grouping nor the chunks change a
      // result). After the sort, start[m] is where mask m's spheres end.
      SplitBatch batch;
      for (int mask = 0; mask < 8; ++mask) {
        const std::int32_t group_end = start[mask];
        for (std::int32_t j0 = mask == 0 ? 0 : start[mask - 1]; j0 < group_end;
             j0 += SplitBatch::kCapacity) {
          const int count =
              static_cast<int>(std::min<std::int32_t>(SplitBatch::kCapacity, group_end - j0));
          for (int k = 0; k < count; ++k) {
            const std::size_t i = static_cast<std::size_t>(order[j0 + k]);
            const Vec3& p = split_plane[i - begin];
            batch.r[k] = state.radius[i];
            batch.px[k] = p[0], batch.py[k] = p[1], batch.pz[k] = p[2];
          }
          sphereSplitLanes(mask, count, batch);
          storeSplits(mask, batch, count, order + j0, fw.pieces);
        }
      }
      // 4. The chunk's solid per cell, and its solid area in each cell's + faces (for the
      // water's forces: pore_force.cpp), and its grains' velocity moments (for the water they
      // carry), in particle order.
      const std::size_t part = in_order ? 0 : static_cast<std::size_t>(k) * n_cells;
      Eigen::Vector4d* const content = fw.chunk_content.data() + part;
      Vec3* const face = fw.chunk_face_area.data() + part;
      if (!centre_rule) box = extent.box(g, inv_width);
      fw.chunk_box[k] = box;
      for (int z = box.lo[2]; z < box.hi[2]; ++z) {
        for (int y = box.lo[1]; y < box.hi[1]; ++y) {
          const int row = g.index(0, y, z);
          std::fill(content + row + box.lo[0], content + row + box.hi[0], Eigen::Vector4d::Zero());
          std::fill(face + row + box.lo[0], face + row + box.hi[0], Vec3::Zero());
        }
      }
      for (std::size_t i = begin; i < end; ++i) {
        if ((any_dry && fm.dry(state.type[i])) || unneeded(i)) continue;  // not in the water
        const SpherePieces& sp = fw.pieces[i];
        // (1, v): a piece adds its volume and its velocity moment in one go. (Made from its
        // four values at once: written into a zero vector's tail, it stalled the loop, its
        // reads waiting on the partial writes.)
        const bool carries = advect && !open.beyond(state.x[i], state.radius[i]);
        const Vec3 v = carries ? state.v[i] : Vec3::Zero();
        const Eigen::Vector4d unit_moment(1.0, v[0], v[1], v[2]);
        forEachPieceThenCutFace(
            sp, [&](int m, double vol) { content[sp.cell[m]] += vol * unit_moment; },
            [&](int a, int m_lo, int, double area) { face[sp.cell[m_lo]][a] += area; });
      }
      // The chunk's water-boundary elements, for addMovedBoundaryVolume (few or none).
      std::int32_t n_listed = 0;
      if (list_passing_on) {
        std::int32_t* const listed = fw.passing_on.data() + begin;
        for (std::size_t i = begin; i < end; ++i) {
          if (!unneeded(i) &&
              pressurePassOn(model.boundary, state.type[i], state.radius[i], i).area != 0.0) {
            listed[n_listed++] = static_cast<std::int32_t>(i);
          }
        }
      }
      fw.n_passing_on[k] = n_listed;
      if (!in_order) return;
      // (One thread: the chunk's partial to the kept cells' totals now.)
      for (int z = box.lo[2]; z < box.hi[2]; ++z) {
        for (int y = box.lo[1]; y < box.hi[1]; ++y) {
          const int row = y + g.n[1] * z;
          forKeptRuns(row, [&](const CellRun& run) {
            const int first = row * g.n[0];
            const int x0 = std::max(run.x0, box.lo[0]), x1 = std::min(run.x1, box.hi[0]);
            for (int x = x0; x < x1; ++x) {
              fw.cell_content[first + x] += content[first + x];
              fw.face_solid_area[first + x] += face[first + x];
            }
          });
        }
      }
    };
    if (in_order) {
      for (int k = 0; k < kSumChunks; ++k) sumChunk(k);
    } else {
      chunks.run(sumChunk);
    }
#pragma omp barrier
    // 5. Per cell (those this process keeps: FluidWorkspace::cell_runs), the chunks in order
    // (one thread: their totals, summed above).
    const int n_runs = static_cast<int>(fw.cell_runs.size());
    if (in_order) {
      for (const CellRun& run : fw.cell_runs) {
        for (int c = run.begin(g.n[0]); c < run.end(g.n[0]); ++c) {
          fs.pore_volume[c] = vc - fw.cell_content[c][0];
          fw.cell_moment[c] = fw.cell_content[c].tail<3>();
        }
      }
    } else {
#pragma omp for schedule(static)
      for (int k = 0; k < n_runs; ++k) {
        const CellRun& run = fw.cell_runs[k];
        const int y = run.row % g.n[1], z = run.row / g.n[1], first = run.row * g.n[0];
        const int x0 = run.x0, x1 = run.x1;
        std::array<Eigen::Vector4d, kCellBlock> content;
        std::fill(content.begin(), content.begin() + (x1 - x0), Eigen::Vector4d::Zero());
        addChunkPartials(fw.chunk_content, fw.chunk_box, n_cells, first, y, z, x0, x1,
                         content.data());
        for (int x = x0; x < x1; ++x) {
          fs.pore_volume[first + x] = vc - content[x - x0][0];
          fw.cell_moment[first + x] = content[x - x0].tail<3>();
        }
        Vec3* const face = fw.face_solid_area.data() + first;
        std::fill(face + x0, face + x1, Vec3::Zero());
        addChunkPartials(fw.chunk_face_area, fw.chunk_box, n_cells, first, y, z, x0, x1,
                         face + x0);
      }
    }
  }
  if (model.boundary.moving_water_boundary) addMovedBoundaryVolume(model, open, state, ws);
}

}  // namespace qs::core
