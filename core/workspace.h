// Workspace: what can be rebuilt at any step boundary (cell list, reverse pair index, per-pair
// forces, scratch buffers, stage timers). A fresh Workspace is always valid to step with: the
// first step rebuilds what it needs.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/block_dealer.h"
#include "core/inputs.h"
#include "core/near_tuner.h"
#include "core/pore_model.h"
#include "core/stage.h"
#include "core/vec.h"

namespace qs::core {

struct CellList {
  Vec3i n = Vec3i::Zero();          // cells per axis
  Vec3 origin = Vec3::Zero();       // lower corner of cell (0,0,0), m
  Vec3 size = Vec3::Zero();         // cell widths, m
  std::vector<std::uint32_t> start;     // n.prod() + 1 offsets into `particles`
  std::vector<std::uint32_t> particles; // particle indices, ascending within a cell
  std::vector<std::uint32_t> cell_of;   // cell of each particle
  std::vector<std::uint32_t> fill;      // counting-sort scratch
};

// What one touching pair (i, j), i < j, puts on j (row i sums what it puts on i directly).
struct PairResult {
  Vec3 force;     // force on i from j (j receives -force), N
  Vec3 torque_j;  // torque on j, N m
};

// Per-particle copies packed for the pair pass: the overlap test reads one 32-byte record of
// partner j, and only touching pairs read its 64-byte kinematics record (one cache line).
struct alignas(32) PackedPosition {
  double x, y, z, r;  // centre (m) and radius (m)
};
struct alignas(64) PackedMotion {
  double vx, vy, vz, m;  // velocity (m/s) and mass (kg)
  double wx, wy, wz, pad;  // angular velocity (rad/s)
};
// Particle i's two records, from its centre x, radius r, velocity v, mass m and spin w.
inline void packPartner(PackedPosition* pp, PackedMotion* pm, std::size_t i, const Vec3& x,
                        double r, const Vec3& v, double m, const Vec3& w) {
  pp[i] = {x[0], x[1], x[2], r};
  pm[i] = {v[0], v[1], v[2], m, w[0], w[1], w[2], 0.0};
}

// Per-thread scratch of the pair pass: the touching pairs of a run of rows, gathered into
// structure-of-arrays form so the contact law runs over them in SIMD lanes (contact_force.cpp).
// kCapacity pairs keep all of it (about 17 KB) in the first-level cache.
struct PairBatch {
  static constexpr int kCapacity = 64;
  template <class T>
  using Lane = std::array<T, kCapacity>;
  alignas(64) Lane<std::uint32_t> pair, row, partner;
  // In: separation (j - i, minimum image), its square, radii, masses, velocities, spins, spring.
  alignas(64) Lane<double> dx, dy, dz, dist2, ri, rj, mi, mj;
  alignas(64) Lane<double> vix, viy, viz, wix, wiy, wiz, vjx, vjy, vjz, wjx, wjy, wjz;
  alignas(64) Lane<double> sx, sy, sz;  // the spring, updated in place
  // Out: force on i, n x force, and the two lever arms.
  alignas(64) Lane<double> fx, fy, fz, tx, ty, tz, ai, aj;
};

// What one stage of step() hands a later one in the same step (step.cpp), each flag cleared by its
// reader, so a fresh Workspace or evaluateForces hands nothing over:
//  - the drift (kickDrift with the workspace) packs the pair pass's partner records and checks
//    the skin and the near list's gap, element by element, while their new positions are at hand;
//  - step() asks the last force stage's pass over the elements to end their step too
//    (finishElements: gravity and the second half kick, with the step's inputs) where the model
//    allows it (canFinishElementwise), and that stage says when it did.
struct StepHandOff {
  bool partners_packed = false;  // packed_* hold the drifted positions and velocities
  bool skin_checked = false;     // skin_exceeded says whether the list needs rebuilding
  bool skin_exceeded = false;
  bool near_checked = false;     // near_exceeded says whether a particle left its near gap
  bool near_exceeded = false;
  bool finish_elements = false;    // the last force stage is to end the elements' step...
  bool elements_finished = false;  // ...and did
  Inputs inputs;                   // the step's inputs, for finishElements
};

struct Workspace {
  bool neighbours_valid = false;  // false: index State::contacts before the next evaluation
  CellList cells;

  // Rebuild scratch, swapped with State::contacts after the history is carried over.
  std::vector<std::uint32_t> new_offset;
  std::vector<std::uint32_t> new_partner;
  std::vector<Vec3> new_spring;
  std::vector<std::uint32_t> row_count;

  // Reverse index: for each particle j, the pairs (i, j) with i < j, ascending i: rev_pair[q] is
  // the pair at reverse position q, pair_slot[p] the reverse position of pair p.
  std::vector<std::uint32_t> rev_offset;
  std::vector<std::uint32_t> rev_pair;
  std::vector<std::uint32_t> pair_slot;

  // Per pair, at its reverse position (pair[pair_slot[p]]): written by the pair pass (zero while
  // not touching), read in one contiguous sweep per particle by the gather.
  std::vector<PairResult> pair;
  std::vector<PackedPosition> packed_position;
  std::vector<PackedMotion> packed_motion;
  std::vector<std::uint8_t> pair_touching;  // 1 if the pair was in contact at the last evaluation

  // The near list: the candidate pairs that were closer than near_gap to touching when it was
  // filtered (a full pass of the pair pass), row i's at near_pair[offset[i] ..) in ascending
  // order, near_count[i] of them; x_near holds the positions they were filtered at. While no
  // particle has moved near_gap / 2 (less a margin: NearHalfGap) since, no other pair can touch,
  // so the pair pass visits only these: the same touching pairs in the same order, the same bits.
  std::vector<std::uint32_t> near_pair;  // cl.size() + padding for the pass's look-ahead
  std::vector<std::uint32_t> near_count;
  std::vector<Vec3> x_near;
  // The gather's side of it: pair_near[p] says whether pair p is on the list; particle j's
  // reverse positions of listed pairs are rev_near[rev_offset[j] ..], ascending,
  // rev_near_count[j] of them (built by the filtering pass's gather).
  std::vector<std::uint8_t> pair_near;
  std::vector<std::uint32_t> rev_near;
  std::vector<std::uint32_t> rev_near_count;
  // kTuned: step() measures whether the near list pays here (NearListTuner); kAlways, kNever:
  // fixed, to compare. near_on: whether this step's passes use it (step() sets it).
  enum class NearList { kTuned, kAlways, kNever } near_list = NearList::kTuned;
  NearListTuner near_tuner;
  bool near_on = true;
  double near_gap = 0.0;                 // m; adapted to how long the lists last
  bool near_ready = false;               // near_* belong to the current candidate list
  std::int64_t near_age = 0;             // passes over the near list since it was filtered
  std::int64_t n_near_passes = 0, n_near_filters = 0;  // since construction, for the bench
  std::vector<PairBatch> pair_batch;        // one per thread
  BlockDealer pair_rows, pair_gathers;      // the pair pass's and the gather's blocks
  BlockDealer drift_blocks;                 // the drift's (kickDrift with the workspace)

  StepHandOff handoff;  // what this step's stages hand each other (step.cpp)

  FluidWorkspace fluid;
  // The particle chunks of the per-cell sums (pore_workspace.h) are fixed ranges of particle
  // numbers. One process of a run shared among processes (dist/) holds a part of the particles,
  // numbered apart from their global numbers: it gives the first of its particles in each
  // global chunk here (kSumChunks + 1 entries), so its sums run chunk by chunk as one process's
  // do. Empty: chunk k starts at chunkBegin(n, k).
  std::vector<std::size_t> sum_chunk_start;
  // The cells the water's per-cell stages compute (ascending): one process of a shared run
  // keeps only the cells near those it sums or solves current (dist/subdomain.h). Empty: every
  // cell.
  std::vector<std::int32_t> kept_cells;
  // One process of a shared run: per particle, kOwnElement, or for a copy of another process's
  // element (whose forces are its owner's to compute) kCopy, or kCopyReachingNothing where its
  // sphere reaches none of the cells this process sums (its pieces are not needed either).
  // Empty: every particle is the process's own.
  std::vector<std::uint8_t> copy_kind;

  std::array<double, kStageCount> stage_seconds{};  // wall time per stage since reset, s
  std::int64_t n_rebuilds = 0;
};

// Workspace::copy_kind's values.
constexpr std::uint8_t kOwnElement = 0, kCopy = 1, kCopyReachingNothing = 2;

// First particle of chunk k of the per-cell sums, for n particles.
inline std::size_t sumChunkBegin(const Workspace& ws, std::size_t n, int k) {
  return ws.sum_chunk_start.empty() ? chunkBegin(n, k) : ws.sum_chunk_start[k];
}

}  // namespace qs::core
