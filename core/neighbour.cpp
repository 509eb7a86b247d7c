#include "core/neighbour.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/parallel.h"

namespace qs::core {

bool needsRebuild(const Model& model, const State& state) {
  if (!hasCandidateList(state)) return true;
  const std::size_t n = state.size();
  const std::vector<Vec3>& x_ref = state.contacts.x_ref;
  const HalfSkin half_skin(model);
  int moved = 0;
#pragma omp parallel for schedule(static) num_threads(threadCount(model)) reduction(max : moved)
  for (std::size_t i = 0; i < n; ++i) {
    if (half_skin.exceeded(state.x[i], x_ref[i])) moved = 1;
  }
  return moved != 0;
}

namespace {

// Bins every particle into the cell grid (counting sort, so each cell lists its particles in
// ascending index order). Periodic axes span the domain; bounded axes span only the particles'
// extent, so a few particles in a large region cost a few cells, and the grid is coarsened until
// it has at most a few cells per particle. Cells stay at least one cut-off wide.
void binParticles(const Model& model, const State& state, double cutoff, CellList& cells) {
  const Domain& dom = model.domain;
  const std::size_t n = state.size();
  Vec3 lo = dom.lo;
  Vec3 len = dom.length();
  for (int a = 0; a < 3; ++a) {
    if (dom.periodic[a]) continue;
    double x_min = 0.0, x_max = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double xa = state.x[i][a];
      if (i == 0 || xa < x_min) x_min = xa;
      if (i == 0 || xa > x_max) x_max = xa;
    }
    lo[a] = x_min;
    len[a] = std::max(x_max - x_min, cutoff);
  }
  for (int a = 0; a < 3; ++a) {
    cells.n[a] = std::max(1, static_cast<int>(std::floor(len[a] / cutoff)));
  }
  const double max_cells = std::max<double>(64.0, 4.0 * static_cast<double>(n));
  while (static_cast<double>(cells.n[0]) * cells.n[1] * cells.n[2] > max_cells) {
    int widest = -1;
    for (int a = 0; a < 3; ++a) {
      if (!dom.periodic[a] && cells.n[a] > 1 && (widest < 0 || cells.n[a] > cells.n[widest])) {
        widest = a;
      }
    }
    if (widest < 0) break;
    cells.n[widest] = (cells.n[widest] + 1) / 2;
  }
  for (int a = 0; a < 3; ++a) cells.size[a] = len[a] / cells.n[a];
  cells.origin = lo;
  const std::size_t n_cells = static_cast<std::size_t>(cells.n.prod());
  cells.start.assign(n_cells + 1, 0);
  cells.cell_of.resize(n);
  cells.particles.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = static_cast<int>(std::floor((state.x[i][a] - cells.origin[a]) / cells.size[a]));
      c[a] = std::clamp(c[a], 0, cells.n[a] - 1);
    }
    const std::uint32_t id =
        static_cast<std::uint32_t>((c[2] * cells.n[1] + c[1]) * cells.n[0] + c[0]);
    cells.cell_of[i] = id;
    ++cells.start[id + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) cells.start[c + 1] += cells.start[c];
  cells.fill.assign(cells.start.begin(), cells.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    cells.particles[cells.fill[cells.cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
}

// The distinct neighbour cells of a cell along one axis (periodic axes wrap; fewer than three
// cells are listed once each).
int stencil(int c, int n, bool periodic, int out[3]) {
  int k = 0;
  for (int o = -1; o <= 1; ++o) {
    int cc = c + o;
    if (periodic) {
      cc = (cc + n) % n;
    } else if (cc < 0 || cc >= n) {
      continue;
    }
    bool seen = false;
    for (int q = 0; q < k; ++q) seen = seen || out[q] == cc;
    if (!seen) out[k++] = cc;
  }
  return k;
}

// Calls f(j) for each j > i within r_i + r_j + skin of particle i.
template <class F>
void forEachCandidate(const Model& model, const State& state, const CellList& cells,
                      std::size_t i, F&& f) {
  const std::uint32_t id = cells.cell_of[i];
  const int cx = static_cast<int>(id % cells.n[0]);
  const int cy = static_cast<int>((id / cells.n[0]) % cells.n[1]);
  const int cz = static_cast<int>(id / (cells.n[0] * cells.n[1]));
  int sx[3], sy[3], sz[3];
  const int nx = stencil(cx, cells.n[0], model.domain.periodic[0], sx);
  const int ny = stencil(cy, cells.n[1], model.domain.periodic[1], sy);
  const int nz = stencil(cz, cells.n[2], model.domain.periodic[2], sz);
  const Vec3& xi = state.x[i];
  const double ri = state.radius[i];
  for (int a = 0; a < nz; ++a) {
    for (int b = 0; b < ny; ++b) {
      for (int c = 0; c < nx; ++c) {
        const std::size_t cell =
            (static_cast<std::size_t>(sz[a]) * cells.n[1] + sy[b]) * cells.n[0] + sx[c];
        for (std::uint32_t q = cells.start[cell]; q < cells.start[cell + 1]; ++q) {
          const std::uint32_t j = cells.particles[q];
          if (j <= i) continue;
          const Vec3 d = minimumImage(model.domain, state.x[j] - xi);
          const double cut = ri + state.radius[j] + model.skin;
          if (d.squaredNorm() < cut * cut) f(j);
        }
      }
    }
  }
}

}  // namespace

void rebuildNeighbours(const Model& model, State& state, Workspace& ws) {
  const std::size_t n = state.size();
  const int nt = threadCount(model);
  double r_max = 0.0;
  for (double r : state.radius) r_max = std::max(r_max, r);
  const double cutoff = 2.0 * r_max + model.skin;
  for (int a = 0; a < 3; ++a) {
    const double len = model.domain.hi[a] - model.domain.lo[a];
    if (model.domain.periodic[a] && len < 2.0 * cutoff) {
      throw std::invalid_argument("periodic axis " + std::to_string(a) + " is " +
                                  std::to_string(len) + " m long, shorter than two cut-offs (" +
                                  std::to_string(2.0 * cutoff) + " m)");
    }
  }
  binParticles(model, state, cutoff, ws.cells);

  // Count, then fill, each row in parallel; rows are sorted so the list is the same whatever
  // the thread count.
  ws.row_count.resize(n);
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t k = 0;
    forEachCandidate(model, state, ws.cells, i, [&](std::uint32_t) { ++k; });
    ws.row_count[i] = k;
  }
  ws.new_offset.resize(n + 1);
  ws.new_offset[0] = 0;
  for (std::size_t i = 0; i < n; ++i) ws.new_offset[i + 1] = ws.new_offset[i] + ws.row_count[i];
  const std::size_t n_pairs = ws.new_offset[n];
  ws.new_partner.resize(n_pairs);
  ws.new_spring.resize(n_pairs);

  const ContactList& old = state.contacts;
  const bool have_old = old.offset.size() == n + 1;
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t* row = ws.new_partner.data() + ws.new_offset[i];
    std::uint32_t k = 0;
    forEachCandidate(model, state, ws.cells, i, [&](std::uint32_t j) { row[k++] = j; });
    std::sort(row, row + k);
    // Carry the springs of pairs present in both lists (both rows ascending: a merge walk).
    Vec3* spring = ws.new_spring.data() + ws.new_offset[i];
    std::uint32_t q = have_old ? old.offset[i] : 0;
    const std::uint32_t q_end = have_old ? old.offset[i + 1] : 0;
    for (std::uint32_t p = 0; p < k; ++p) {
      while (q < q_end && old.partner[q] < row[p]) ++q;
      spring[p] = (q < q_end && old.partner[q] == row[p]) ? old.spring[q] : Vec3::Zero();
    }
  }
  state.contacts.offset.swap(ws.new_offset);
  state.contacts.partner.swap(ws.new_partner);
  state.contacts.spring.swap(ws.new_spring);
  state.contacts.x_ref = state.x;
  indexPairs(state, ws);
  ++ws.n_rebuilds;
}

void indexPairs(const State& state, Workspace& ws) {
  const std::size_t n = state.size();
  const ContactList& cl = state.contacts;
  const std::size_t n_pairs = cl.size();
  // Reverse index: pairs grouped by their second particle, in ascending first particle.
  ws.rev_offset.assign(n + 1, 0);
  for (std::size_t p = 0; p < n_pairs; ++p) ++ws.rev_offset[cl.partner[p] + 1];
  for (std::size_t j = 0; j < n; ++j) ws.rev_offset[j + 1] += ws.rev_offset[j];
  ws.rev_pair.resize(n_pairs);
  ws.pair_slot.resize(n_pairs);
  ws.row_count.assign(ws.rev_offset.begin(), ws.rev_offset.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      const std::uint32_t q = ws.row_count[cl.partner[p]]++;
      ws.rev_pair[q] = p;
      ws.pair_slot[p] = q;
    }
  }

  ws.pair.assign(n_pairs, PairResult{Vec3::Zero(), Vec3::Zero()});
  // Every pair counts as touching until its first evaluation, so stale springs get cleared.
  ws.pair_touching.assign(n_pairs, 1);
  ws.near_ready = false;  // the next pair pass visits every pair, and filters the near list
  ws.near_pair.clear();   // which holds only pairs of this list
  ws.neighbours_valid = true;
}

void updateNeighbours(const Model& model, State& state, Workspace& ws) {
  const bool rebuild = ws.handoff.skin_checked ? ws.handoff.skin_exceeded : needsRebuild(model, state);
  ws.handoff.skin_checked = false;
  if (rebuild) {
    rebuildNeighbours(model, state, ws);
  } else if (!ws.neighbours_valid) {
    indexPairs(state, ws);  // a list carried in by the state (a resumed run, a fresh workspace)
  }
}

}  // namespace qs::core
