// Rebuildable scratch of the pore-water stages: the per-particle cell pieces (with the positions
// they were computed at, so an unmoved sphere costs nothing), the face conductances, the pressure
// matrix (a 7-point stencil: neighbours found once, values rewritten in place each step) and the
// conjugate-gradient vectors. A default-constructed FluidWorkspace is valid: the first stage call
// builds it.
//
// Sums over particles into cells (solid volumes, solid areas in the faces) are scattered chunk by
// chunk: the particles are cut into kSumChunks fixed index ranges, each scattered in particle
// order into its own per-cell partial, and each cell adds the partials in chunk order. The
// chunks run in parallel, yet the bits depend neither on the thread count nor on the schedule.
// The particles are sorted spatially, so a chunk touches a small box of cells: only that box of
// its partial is cleared and added (the zeros beyond it would change no sum).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/block_dealer.h"
#include "core/split_mask.h"
#include "core/vec.h"

namespace qs::core {

// Fixed number of particle chunks of the per-cell sums (the most threads they keep busy).
// Changing it changes the bits of every fluid run.
constexpr int kSumChunks = 32;

// First particle of chunk k of n (chunk kSumChunks: n).
inline std::size_t chunkBegin(std::size_t n, int k) {
  return n * static_cast<std::size_t>(k) / kSumChunks;
}

// The cells a sphere overlaps and its volume in each (at most 2 per axis: cells are at least a
// diameter wide), indexed by m: bit a set for the upper cell along a split axis a. Also, per
// split axis a, its cross-section in that axis's cell face, split among the cells by the other
// two axes' planes (index k: bit 0 for the lower-numbered other axis, bit 1 for the higher).
// Laid out in whole cache lines: the first holds what locating a sphere writes (centre, mask,
// cells), the next the values, packed: the pieces' volumes in ascending m (m a subset of the
// mask), then the cut faces' areas in ascending (a, k) (forEachPiece and forEachCutFace give
// them), 2^s + s 2^(s - 1) values for s split axes: 1, 3, 8 or 20. A sphere cut by at most two
// planes (most) thus has all of it in two lines; only one cut by three reaches the last two.
struct alignas(64) SpherePieces {
  Vec3 x = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  // centre computed at, m
  std::int32_t mask = 0;               // split axes (bit a)
  std::array<std::int32_t, 8> cell{};  // cell index of piece m (m a subset of mask)
  alignas(64) std::array<double, 24> value{};  // m^3, then m^2
};
static_assert(sizeof(SpherePieces) == 256, "prefetchPieces takes a sphere's pieces as four lines");

// Values a sphere with split mask `mask` keeps: its pieces (the volumes come first), its cut
// faces.
constexpr int pieceCount(int mask) { return 1 << __builtin_popcount(mask); }
constexpr int cutFaceCount(int mask) { return __builtin_popcount(mask) * pieceCount(mask) / 2; }
static_assert(pieceCount(7) + cutFaceCount(7) <= std::tuple_size_v<decltype(SpherePieces::value)>,
              "a sphere cut by three planes keeps 8 volumes and 12 areas");
static_assert(pieceCount(3) + cutFaceCount(3) <= 8, "two planes' values fill one line");

// The cells a chunk's pieces may lie in: per axis [lo, hi) of cell coordinates (empty: lo ==
// hi on every axis).
struct ChunkBox {
  std::array<std::int32_t, 3> lo{}, hi{};
  bool holdsRow(int y, int z) const { return y >= lo[1] && y < hi[1] && z >= lo[2] && z < hi[2]; }
};

// Adds to sum[x - x0], for each cell (x, y, z) with x in [x0, x1) (its index row_first + x),
// the chunks' partials part[k n_cells + row_first + x] of the chunks whose box holds it, in
// chunk order: each cell's sum is the one a loop over the chunks per cell gives (the other
// chunks' partials there are zero), but only the boxes are visited.
template <class T>
inline void addChunkPartials(const std::vector<T>& part,
                             const std::array<ChunkBox, kSumChunks>& boxes, int n_cells,
                             int row_first, int y, int z, int x0, int x1, T* sum) {
  for (int k = 0; k < kSumChunks; ++k) {
    const ChunkBox& b = boxes[k];
    if (!b.holdsRow(y, z)) continue;
    const int lo = std::max(x0, b.lo[0]), hi = std::min(x1, b.hi[0]);
    const T* const p = part.data() + static_cast<std::size_t>(k) * n_cells + row_first;
    for (int x = lo; x < hi; ++x) sum[x - x0] += p[x];
  }
}
// Cells per block of those sums.
constexpr int kCellBlock = 64;

// Prefetches the lines of sphere i's pieces: its first (centre, mask, cells), its values' first
// (a sphere's values when at most two planes cut it), and with `three` the other two, for loops
// that walk the pieces in order and ask for a sphere kPrefetchAhead ahead of the one they work
// on.
constexpr std::size_t kPrefetchAhead = 8;
template <class Pieces>
inline void prefetchPieces(const Pieces& pieces, std::size_t i, bool cells, bool values,
                           bool three) {
  const char* const line = reinterpret_cast<const char*>(&pieces[std::min(i, pieces.size() - 1)]);
  if (cells) __builtin_prefetch(line);
  if (values) __builtin_prefetch(line + 64);
  if (three) {
    __builtin_prefetch(line + 128);
    __builtin_prefetch(line + 192);
  }
}

// The pieces a sphere has (m a subset of its mask), in ascending m: f(m, volume).
template <int kMask, class Sp, class F>
[[gnu::always_inline]] inline void forEachPieceOf(Sp& sp, F& f) {
  int j = 0;
  for (int m = 0; m < 8; ++m) {
    if (!(m & ~kMask)) f(m, sp.value[j++]);
  }
}

template <class F>
[[gnu::always_inline]] inline void forEachPiece(const SpherePieces& sp, F&& f) {
  withSplitMask(sp.mask, [&](auto mask) __attribute__((always_inline)) { forEachPieceOf<mask()>(sp, f); });
}

// The cell faces that cut a sphere, in ascending (a, k): f(a, m_lo, m_hi, area), area the
// sphere's cross-section in a face of axis a, k as in SpherePieces, m_lo / m_hi the pieces on
// either side of it. A face exists where a is a split axis and k's bits (the lower-numbered
// other axis in bit 0, the higher in bit 1) lie on split axes. (Sp may be const: area is then
// its value, else a reference to set.)
template <int kMask, class Sp, class F>
[[gnu::always_inline]] inline void forEachCutFaceOf(Sp& sp, F& f) {
  constexpr int kLo[3] = {1, 0, 0}, kHi[3] = {2, 2, 1};  // the other two axes of a
  int j = pieceCount(kMask);
  for (int a = 0; a < 3; ++a) {
    if (!((kMask >> a) & 1)) continue;
    for (int k = 0; k < 4; ++k) {
      const int m_lo = ((k & 1) << kLo[a]) | (((k >> 1) & 1) << kHi[a]);
      if (!(m_lo & ~kMask)) f(a, m_lo, m_lo | (1 << a), sp.value[j++]);
    }
  }
}

template <class F>
[[gnu::always_inline]] inline void forEachCutFace(const SpherePieces& sp, F&& f) {
  withSplitMask(sp.mask, [&](auto mask) __attribute__((always_inline)) { forEachCutFaceOf<mask()>(sp, f); });
}

// forEachPiece and then forEachCutFace under one switch on the mask (a loop over spheres in
// particle order meets the masks at random, and each switch is a mispredicted jump).
template <class P, class F>
[[gnu::always_inline]] inline void forEachPieceThenCutFace(const SpherePieces& sp, P&& piece,
                                                           F&& face) {
  withSplitMask(sp.mask, [&](auto mask) __attribute__((always_inline)) {
    forEachPieceOf<mask()>(sp, piece);
    forEachCutFaceOf<mask()>(sp, face);
  });
}

// Which face of axis a, k (SpherePieces) a cut face is: its index k from m_lo.
constexpr int cutFaceIndex(int a, int m_lo) {
  constexpr int kLo[3] = {1, 0, 0}, kHi[3] = {2, 2, 1};
  return ((m_lo >> kLo[a]) & 1) | (((m_lo >> kHi[a]) & 1) << 1);
}

// The pressure solve's preconditioner orders the cells by tiles (pore_pressure.cpp): boxes of
// kTileEdge cells a side from the grid's origin (the last along an axis shorter; across a
// periodic axis, where the last meets the first, an odd number of three or more has its last
// two made one, up to twice as long), red and black by the parity of the tile's indices, so
// that neighbour tiles differ, across the seam too; the order is colour, then tile, then the
// tile's cells z, y, x. Tiles of one colour are independent in its sweeps, so processes solving
// different tiles compute what one process does, and a shared solve sends its tiles' borders
// twice a sweep at most (dist/subdomain.h: a tile is solved whole by one process). Changing it
// changes the bits of every implicit fluid run.
constexpr int kTileEdge = 8;

// Cells [lo, hi) along each axis.
struct CellBox {
  Vec3i lo = Vec3i::Zero(), hi = Vec3i::Zero();
};

// A row of a tile: its cells along x, and where its neighbours come in the solve's order. Per
// direction -y, +y, -z, +z the neighbour row's kind, and for the -x neighbour of the row's
// first cell and the +x neighbour of its last (within the row, -x is earlier and +x later):
// kNone (no face), kEarlier or kLater.
struct TileRow {
  enum Kind : std::int8_t { kNone, kEarlier, kLater };
  std::int32_t first = 0;  // its first cell
  std::int32_t length = 0;
  std::array<Kind, 4> side{};
  Kind x_lo = kNone, x_hi = kNone;
};

// One internal face between cells c and d = c's + neighbour along `axis`.
struct CellFace {
  std::int32_t c = 0, d = 0;
  std::int32_t axis = 0;
};

// A run of cells along x within one row (y, z) of the grid: cells row n_x + [x0, x1).
struct CellRun {
  std::int32_t row = 0, x0 = 0, x1 = 0;
  // Its cells' indices [begin, end) in a grid n_x cells wide.
  int begin(int n_x) const { return row * n_x + x0; }
  int end(int n_x) const { return row * n_x + x1; }
};

struct FluidWorkspace {
  bool built = false;
  // The cells the per-cell stages visit (Workspace::kept_cells, every cell when that is empty)
  // as runs of at most kCellBlock cells, in index order; built for runs_kept_count kept cells.
  std::vector<CellRun> cell_runs;
  std::size_t runs_kept_count = 0;
  Vec3 grid_origin = Vec3::Zero(), grid_width = Vec3::Zero();  // the grid it was built for, m
  Vec3i grid_n = Vec3i::Zero();
  bool centre_rule = false;                                       // and the volume rule

  std::vector<SpherePieces> pieces;  // per particle
  std::vector<std::int8_t> piece_mask;    // per particle: its pieces' mask (what to prefetch)
  // Per thread, for the chunk it splits (indexed from the chunk's first particle): each
  // particle's plane offsets (m) and split mask this step (-1: none), and the particles to
  // split, by mask. Reused chunk after chunk, they stay in the core's cache.
  struct SplitScratch {
    std::vector<Vec3> plane;
    std::vector<std::int8_t> mask;
    std::vector<std::int32_t> order;
  };
  std::vector<SplitScratch> split_scratch;
  std::vector<std::int32_t> passing_on;   // per chunk's range: its water-boundary elements
  std::array<std::int32_t, kSumChunks> n_passing_on{};  // per chunk: how many
  // Per listed element (at its place in passing_on): the water room it carries over its volume,
  // dv / V (pore_volume.cpp, addMovedBoundaryVolume), -.
  std::vector<double> moved_fraction;
  std::array<ChunkBox, kSumChunks> chunk_box{};  // per chunk: the cells of its pieces
  // Per chunk per cell: the solid volume (m^3) and the pieces' velocity moments, the sum of
  // V_m v_i (m^4/s), in one 4-vector (one packed add for all four), and the solid area in its
  // + faces, m^2. Sized by the pore-volume stage: a partial for each chunk, or with one thread
  // one partial that every chunk reuses (it adds each chunk to the cells' totals as it ends).
  std::vector<Eigen::Vector4d> chunk_content;
  std::vector<Vec3> chunk_face_area;
  std::vector<Eigen::Vector4d> cell_content;  // per cell: the chunks' content totals (one thread)
  std::vector<std::int32_t> row_run_at;       // per grid row: its first entry of cell_runs
  BlockDealer chunks;                  // the chunks, dealt to the threads (pore volume)
  BlockDealer sphere_blocks;           // the fluid forces' blocks of spheres

  std::vector<CellFace> faces;              // internal faces (periodic wrap included)
  std::vector<double> face_conductance;     // per face: A / dx (times K/gamma_w: m^3/(s Pa)), m
  std::vector<double> boundary_conductance; // per cell per bounded face (6 per cell): A/(dx/2), m
  std::array<double, 3> mobility{};         // K_a / gamma_w this step, m^2/(s Pa)
  std::vector<double> cell_permeability_factor;  // Kozeny-Carman factor per cell, -

  // Backward-Euler pressure matrix, per cell: the diagonal, and per direction k (2a: -a, 2a + 1:
  // +a) the neighbour (the cell itself where there is none), the internal face to it (-1: none)
  // and minus the off-diagonal value, the face's h T (0: none).
  std::array<std::vector<std::int32_t>, 6> neighbour;
  std::array<std::vector<std::int32_t>, 6> face_of;
  // The solve's tiles (pressureTiles), their colours (0 .. n_colours - 1, those present
  // numbered in order) and their rows: tile t's rows are tile_rows[tile_row_at[t]] to
  // tile_rows[tile_row_at[t + 1] - 1], in the tile's order (z, then y; its cells along x).
  std::vector<CellBox> tiles;
  std::vector<std::int32_t> tile_colour;
  int n_colours = 0;
  std::vector<TileRow> tile_rows;
  std::vector<std::int32_t> tile_row_at;
  std::vector<std::int32_t> all_tiles;  // every tile in the solve's order: what one process solves
  std::array<Eigen::VectorXd, 6> coupling;  // m^3/Pa
  Eigen::VectorXd diagonal;                 // m^3/Pa
  std::vector<std::uint8_t> on_region_face;  // per cell: bit f set if it touches region face f
  // Conjugate gradients (pore_pressure.cpp, solvePressure): the SSOR factor diagonal D/omega, its
  // inverse, and the iteration vectors; per tile, its part of this iteration's two dot products.
  Eigen::VectorXd factor_diagonal, inv_factor_diagonal;
  Eigen::VectorXd rhs, solution, residual, solved_residual, direction, product, back_solved,
      forward_solved;
  Eigen::VectorXd mismatch_scale;  // per cell: E_w / PV, Pa/m^3
  std::vector<double> tile_pq, tile_rr;
  std::vector<double> tile_inflow;  // per tile: this step's boundary inflow, m^3

  // This step's water delivered straight into cells by the sources and the inflow faces, in
  // that order: cell, volume (m^3) and whether it came through a face (boundary inflow) or from a
  // source. Rewritten every step (its capacity kept: no allocation in steady state).
  struct CellInflow {
    std::int32_t cell = 0;
    bool through_face = false;
    double volume = 0.0;
  };
  std::vector<CellInflow> inflows;

  std::vector<Vec3> face_solid_area;  // per cell, per axis a: the spheres' area in its +a face, m^2
  // Per cell: the grains' volume-weighted velocity sum, V_m v_i over the pieces in it (boundary
  // elements at their net volume, none beyond an open face), m^4/s; and that over the volume
  // that shares the cell's drag (pore_force.cpp), the velocity the water is carried at, m/s.
  std::vector<Vec3> cell_moment;
  std::vector<Vec3> carried_velocity;
  // Per internal face: the water the grains carry through it, along +axis, m^3/s; per cell,
  // what they carry out of it through its internal faces, m^3/s.
  std::vector<double> face_advection;
  std::vector<double> carried_net;
  std::vector<Vec3> gradient;        // per cell: grad u, Pa/m
  std::vector<Vec3> force_factor;    // per cell: drag per unit solid volume, N/m^3
  // per cell: the force factor and the excess pressure side by side, (N/m^3, Pa), which the
  // force on a sphere reads for each of its pieces and cut faces: one line a cell, not two
  std::vector<Eigen::Vector4d> factor_pressure;
  int last_iterations = 0;         // CG iterations (implicit) or sub-steps (explicit), last step
  std::int64_t total_iterations = 0;
  // Implicit: whether the last step's solve stopped at FluidModel::solver_max_iterations short of
  // the tolerance, and how many steps' did.
  bool last_solve_capped = false;
  std::int64_t capped_steps = 0;
};

}  // namespace qs::core
