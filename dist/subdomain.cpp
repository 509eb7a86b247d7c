#include "dist/subdomain.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/exact_sum.h"
#include "core/measure.h"
#include "core/neighbour.h"
#include "core/pore_water.h"
#include "core/step.h"

namespace qs::dist {

namespace {

using core::Vec3;

// One element as it travels between ranks: its fixed and changing arrays, its wall springs,
// and its row of the candidate list (partners by global number, with their springs).
struct Record {
  std::uint32_t gid = 0;
  core::ElementType type = core::ElementType::kInterior;
  double radius = 0.0, mass = 0.0, inertia = 0.0;
  Vec3 x, v, w, force, torque, travel, x_ref;
  std::vector<Vec3> wall_spring;
  std::vector<std::uint32_t> partner;  // global numbers, ascending
  std::vector<Vec3> spring;
  std::vector<std::uint8_t> touching;  // Rows::kMeasured: touching at the last evaluation
  std::vector<Vec3> pair_force;        // and the force on this element from the partner
};

// Which of a row's pairs travel: the touching ones (a spring to carry into a rebuilt list),
// every candidate (the whole list, for gather()), or every candidate with whether it touched and
// its force at the last evaluation (for the measures: gatherAll()).
enum class Rows { kTouching, kAll, kMeasured };

class Writer {
 public:
  explicit Writer(std::vector<char>& out) : out_(out) {}
  template <class T>
  void put(const T& v) {
    const std::size_t at = out_.size();
    out_.resize(at + sizeof(T));
    std::memcpy(out_.data() + at, &v, sizeof(T));
  }
  void put(const Vec3& v) {
    for (int a = 0; a < 3; ++a) put(v[a]);
  }

 private:
  std::vector<char>& out_;
};

class Reader {
 public:
  Reader(const char* p, const char* end) : p_(p), end_(end) {}
  bool done() const { return p_ >= end_; }
  template <class T>
  T get() {
    T v;
    std::memcpy(&v, p_, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  Vec3 vec() {
    Vec3 v;
    for (int a = 0; a < 3; ++a) v[a] = get<double>();
    return v;
  }

 private:
  const char* p_;
  const char* end_;
};

// Element i of a state (numbered gid[] globally) into out.
void pack(const core::State& s, const std::vector<std::uint32_t>& gid, std::size_t i, Rows rows,
          std::vector<char>& out, const core::Workspace* ws = nullptr) {
  Writer w(out);
  const std::size_t n = s.size();
  const std::size_t n_walls = n > 0 ? s.wall_spring.size() / n : 0;
  w.put(gid[i]);
  w.put(static_cast<std::uint8_t>(s.type[i]));
  w.put(s.radius[i]), w.put(s.mass[i]), w.put(s.inertia[i]);
  w.put(s.x[i]), w.put(s.v[i]), w.put(s.w[i]);
  w.put(s.force[i]), w.put(s.torque[i]), w.put(s.travel[i]);
  const bool listed = core::hasCandidateList(s);
  w.put(listed ? s.contacts.x_ref[i] : s.x[i]);
  w.put(static_cast<std::uint32_t>(n_walls));
  for (std::size_t k = 0; k < n_walls; ++k) w.put(s.wall_spring[k * n + i]);
  const core::ContactList& cl = s.contacts;
  std::uint32_t count = 0;
  if (listed) {
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      count += rows != Rows::kTouching || cl.spring[p].squaredNorm() != 0.0 ? 1 : 0;
    }
  }
  w.put(count);
  w.put(static_cast<std::uint8_t>(rows == Rows::kMeasured ? 1 : 0));
  if (!listed) return;
  const bool measured = rows == Rows::kMeasured && ws != nullptr &&
                        ws->pair_touching.size() == cl.size() && ws->pair.size() == cl.size();
  for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
    if (rows == Rows::kTouching && cl.spring[p].squaredNorm() == 0.0) continue;
    w.put(gid[cl.partner[p]]);
    w.put(cl.spring[p]);
    if (rows != Rows::kMeasured) continue;
    w.put(static_cast<std::uint8_t>(measured ? ws->pair_touching[p] : 0));
    w.put(measured ? ws->pair[ws->pair_slot[p]].force : Vec3::Zero());
  }
}

Record unpack(Reader& r) {
  Record e;
  e.gid = r.get<std::uint32_t>();
  e.type = static_cast<core::ElementType>(r.get<std::uint8_t>());
  e.radius = r.get<double>(), e.mass = r.get<double>(), e.inertia = r.get<double>();
  e.x = r.vec(), e.v = r.vec(), e.w = r.vec();
  e.force = r.vec(), e.torque = r.vec(), e.travel = r.vec();
  e.x_ref = r.vec();
  const std::uint32_t n_walls = r.get<std::uint32_t>();
  e.wall_spring.resize(n_walls);
  for (auto& xi : e.wall_spring) xi = r.vec();
  const std::uint32_t count = r.get<std::uint32_t>();
  const bool measured = r.get<std::uint8_t>() != 0;
  e.partner.resize(count);
  e.spring.resize(count);
  if (measured) e.touching.resize(count), e.pair_force.resize(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    e.partner[k] = r.get<std::uint32_t>();
    e.spring[k] = r.vec();
    if (!measured) continue;
    e.touching[k] = r.get<std::uint8_t>();
    e.pair_force[k] = r.vec();
  }
  return e;
}

// A state of the records (ascending gid), its candidate rows restricted to the partners among
// them; `listed`: the rows form a candidate list (with x_ref), else the state has none and the
// rows are only the springs a rebuild carries over. gid receives the records' numbers.
core::State assemble(const core::State& like, std::vector<Record>& records, bool listed,
                     std::size_t n_walls, std::vector<std::uint32_t>& gid) {
  std::sort(records.begin(), records.end(),
            [](const Record& a, const Record& b) { return a.gid < b.gid; });
  const std::size_t n = records.size();
  core::State s;
  s.time = like.time;
  s.step = like.step;
  s.fluid = like.fluid;
  s.rng = like.rng;
  gid.resize(n);
  s.radius.resize(n), s.mass.resize(n), s.inertia.resize(n), s.type.resize(n);
  s.x.resize(n), s.v.resize(n), s.w.resize(n), s.force.resize(n), s.torque.resize(n);
  s.travel.resize(n);
  s.wall_spring.assign(n_walls * n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Record& e = records[i];
    gid[i] = e.gid;
    s.radius[i] = e.radius, s.mass[i] = e.mass, s.inertia[i] = e.inertia, s.type[i] = e.type;
    s.x[i] = e.x, s.v[i] = e.v, s.w[i] = e.w;
    s.force[i] = e.force, s.torque[i] = e.torque, s.travel[i] = e.travel;
    for (std::size_t k = 0; k < n_walls && k < e.wall_spring.size(); ++k) {
      s.wall_spring[k * n + i] = e.wall_spring[k];
    }
  }
  core::ContactList& cl = s.contacts;
  cl.offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Record& e = records[i];
    for (std::size_t k = 0; k < e.partner.size(); ++k) {
      const auto it = std::lower_bound(gid.begin(), gid.end(), e.partner[k]);
      if (it == gid.end() || *it != e.partner[k]) continue;  // not held here
      cl.partner.push_back(static_cast<std::uint32_t>(it - gid.begin()));
      cl.spring.push_back(e.spring[k]);
    }
    cl.offset[i + 1] = static_cast<std::uint32_t>(cl.partner.size());
  }
  // Without a list (the rows only carry springs over) no x_ref: the next evaluation builds one.
  if (listed) {
    cl.x_ref.resize(n);
    for (std::size_t i = 0; i < n; ++i) cl.x_ref[i] = records[i].x_ref;
  }
  return s;
}

// Reads every record of a buffer.
void unpackAll(const std::vector<char>& buf, std::vector<Record>& out) {
  Reader r(buf.data(), buf.data() + buf.size());
  while (!r.done()) out.push_back(unpack(r));
}

// All-to-all of byte buffers: out[d] to rank d; returns what each rank sent here, concatenated.
std::vector<char> allToAll(MPI_Comm comm, const std::vector<std::vector<char>>& out,
                           std::uint64_t& bytes_sent) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<int> send_n(size), recv_n(size), send_at(size), recv_at(size);
  std::vector<char> flat;
  for (int d = 0; d < size; ++d) {
    send_at[d] = static_cast<int>(flat.size());
    send_n[d] = static_cast<int>(out[d].size());
    flat.insert(flat.end(), out[d].begin(), out[d].end());
  }
  MPI_Alltoall(send_n.data(), 1, MPI_INT, recv_n.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int s = 0; s < size; ++s) recv_at[s] = total, total += recv_n[s];
  std::vector<char> in(static_cast<std::size_t>(total));
  MPI_Alltoallv(flat.data(), send_n.data(), send_at.data(), MPI_CHAR, in.data(), recv_n.data(),
                recv_at.data(), MPI_CHAR, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  bytes_sent += flat.size() - out[rank].size();
  return in;
}

// Every rank's owned elements, with their whole rows (and with `measured` the last evaluation's
// pair data), on rank 0 or (everywhere) on every rank; `listed`: whether the ranks hold a
// candidate list (they build theirs at the same steps). Collective.
std::vector<Record> collectOwned(MPI_Comm comm, const core::State& local, const core::Workspace& ws,
                                 const std::vector<std::uint32_t>& gid,
                                 const std::vector<std::uint32_t>& owned, bool measured,
                                 bool everywhere, bool& listed) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int list = core::hasCandidateList(local) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &list, 1, MPI_INT, MPI_MIN, comm);
  listed = list != 0;
  std::vector<char> mine;
  for (std::uint32_t i : owned) {
    pack(local, gid, i, measured ? Rows::kMeasured : Rows::kAll, mine, &ws);
  }
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(size), at(size);
  if (everywhere) {
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  } else {
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  }
  const bool here = everywhere || rank == 0;
  int total = 0;
  for (int s = 0; s < size; ++s) at[s] = total, total += here ? counts[s] : 0;
  std::vector<char> all(static_cast<std::size_t>(total));
  if (everywhere) {
    MPI_Allgatherv(mine.data(), n, MPI_CHAR, all.data(), counts.data(), at.data(), MPI_CHAR, comm);
  } else {
    MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), counts.data(), at.data(), MPI_CHAR, 0, comm);
  }
  std::vector<Record> records;
  if (here) unpackAll(all, records);
  return records;
}

// Message tags: each step's copies, the pressure solve's border values, the cells near a rank's.
constexpr int kCopyTag = 7;
constexpr int kSolveTag = 8;
constexpr int kCellTag = 9;
// Values a cell: its pore-volume sums (pore volume, velocity moment, face solid areas), its
// water after the step (water, pressure, the face flows out of its + and into its - faces), and
// for the measures all of its state (pore volume, water, pressure, the face flows, the solid
// areas in its faces at the step's start) and the force stage's gradient and drag factor.
constexpr int kCellSums = 7;
constexpr int kCellWater = 8;
constexpr int kCellState = 12;
constexpr int kCellForces = 6;

// How far (in cells, on every axis) from its own cells a rank reads the others' (the halo of
// cells). An owned sphere's centre lies in a cell of its rank's brick, or (within round-off of
// a cut plane) in the next one; its pieces lie within one more cell; the water's force on a
// piece reads its cell and that cell's neighbours through a face (the gradients, the face
// flows), one more: three. The pressure solve reads one (the rows' neighbours).
constexpr int kHaloCells = 3;

// Calls f(d) for each cell d near cell p: with `faces`, its neighbours through a face (k = 1);
// without, every cell within k of it on each axis, itself too. Across a periodic axis the grid
// wraps (a line of one cell has no face neighbours along it); beyond a bounded one there are
// none. A cell may come more than once where the grid is narrower than the neighbourhood.
template <class F>
void forEachCellNear(const core::CellGrid& g, const core::Vec3i& p, int k, bool faces, F&& f) {
  const auto visit = [&](core::Vec3i q) {
    for (int a = 0; a < 3; ++a) {
      if (q[a] >= 0 && q[a] < g.n[a]) continue;
      if (!g.periodic[a] || (faces && g.n[a] < 2)) return;
      q[a] = ((q[a] % g.n[a]) + g.n[a]) % g.n[a];
    }
    f(g.index(q));
  };
  if (faces) {
    for (int a = 0; a < 3; ++a) {
      for (int side = -1; side <= 1; side += 2) {
        core::Vec3i q = p;
        q[a] += side;
        visit(q);
      }
    }
    return;
  }
  for (int dz = -k; dz <= k; ++dz) {
    for (int dy = -k; dy <= k; ++dy) {
      for (int dx = -k; dx <= k; ++dx) visit(p + core::Vec3i(dx, dy, dz));
    }
  }
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Subdomain::Subdomain(MPI_Comm comm, const core::Model& model, const core::State& whole,
                     const Bricks* bricks)
    : comm_(comm), model_(model) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  n_total_ = whole.size();
  if (model.fluid.enabled &&
      whole.fluid.pressure.size() != static_cast<std::size_t>(model.fluid.grid.count())) {
    throw std::invalid_argument("the water of a shared run must be set up first (core::initFluid)");
  }
  water_reference_ = model.boundary.water_boundary_reference;
  bricks_ = bricks != nullptr ? *bricks : cutBricks(model_, whole, size_);
  if (bricks_.ranks() != size_) {
    throw std::invalid_argument("the bricks are cut for " + std::to_string(bricks_.ranks()) +
                                " ranks, not " + std::to_string(size_));
  }
  halo_ = haloWidth(model_, whole);
  send_.resize(size_), recv_.resize(size_);
  send_buf_.resize(size_), recv_buf_.resize(size_);
  listCells();
  takePart(whole);
}

Subdomain::~Subdomain() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (solve_op_ != MPI_OP_NULL && finalized == 0) MPI_Op_free(&solve_op_);
}

// The pressure solve's messages are timed as the exchange, not as the pressure stage that
// calls them.
void Subdomain::countSolveMessages(std::chrono::steady_clock::time_point t0) {
  const double s = seconds(t0);
  ws_.stage_seconds[static_cast<std::size_t>(core::Stage::kExchange)] += s;
  ws_.stage_seconds[static_cast<std::size_t>(core::Stage::kPorePressure)] -= s;
}

void Subdomain::takePart(const core::State& whole) {
  // The elements within a halo of this brick, in global order, with the whole list's rows
  // restricted to them (an owned element's partners are all among them).
  const std::size_t n = whole.size();
  const std::size_t n_walls = model_.walls.size();
  std::vector<std::uint32_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = static_cast<std::uint32_t>(i);
  std::vector<Record> records;
  std::vector<char> buf;
  for (std::size_t i = 0; i < n; ++i) {
    if (!bricks_.within(whole.x[i], rank_, halo_)) continue;
    buf.clear();
    pack(whole, all, i, Rows::kAll, buf);
    Reader r(buf.data(), buf.data() + buf.size());
    records.push_back(unpack(r));
  }
  local_ = assemble(whole, records, core::hasCandidateList(whole), n_walls, gid_);
  ws_ = core::Workspace{};
  ws_.kept_cells = kept_cells_;
  settle();
}

void Subdomain::settle() {
  is_owned_.resize(local_.size());
  for (std::size_t i = 0; i < local_.size(); ++i) {
    is_owned_[i] = bricks_.owner(local_.x[i]) == rank_ ? 1 : 0;
  }
  sortOwnership();
  numberLocally();
  listCopies();
  markCopies(ws_);
}

void Subdomain::numberLocally() {
  // The per-cell sums' chunks are ranges of global numbers (core/pore_workspace.h): where each
  // starts among this part's elements.
  ws_.sum_chunk_start.resize(core::kSumChunks + 1);
  for (int k = 0; k <= core::kSumChunks; ++k) {
    const std::size_t first = core::chunkBegin(n_total_, k);
    ws_.sum_chunk_start[k] = static_cast<std::size_t>(
        std::lower_bound(gid_.begin(), gid_.end(), first) - gid_.begin());
  }
  if (!water_reference_.empty()) {
    std::vector<double>& ref = model_.boundary.water_boundary_reference;
    ref.resize(gid_.size());
    for (std::size_t i = 0; i < gid_.size(); ++i) ref[i] = water_reference_[gid_[i]];
  }
}

void Subdomain::listCells() {
  cells_.assign(size_, {});
  solve_tiles_.clear();
  border_send_.clear();
  border_recv_.clear();
  if (!model_.fluid.enabled) return;
  const core::CellGrid& g = model_.fluid.grid;
  const auto ownerOf = [&](const core::Vec3i& p) {
    return bricks_.owner(g.centre(p.x(), p.y(), p.z()));
  };
  // A cell's sums go with the grains: the brick holding it (the bricks are cut on cell faces)
  // sums it. A tile of the solve goes whole to one rank, the one whose brick holds its middle
  // cell; where a cut crosses a tile, that rank solves cells beside the other's grains.
  std::vector<int> cell_rank(g.count()), solve_rank(g.count()), cell_colour(g.count());
  for (int c = 0; c < g.count(); ++c) cell_rank[c] = ownerOf(g.cell(c));
  const std::vector<core::CellBox> tiles = core::pressureTiles(g);
  std::vector<std::int32_t> colour;
  for (int c : core::pressureTileColours(g)) colour.push_back(c);
  const int n_colours = colour.empty() ? 0 : *std::max_element(colour.begin(), colour.end()) + 1;
  std::vector<std::uint8_t> mine(tiles.size(), 0);
  for (std::size_t t = 0; t < tiles.size(); ++t) {
    const core::CellBox& b = tiles[t];
    const int r = ownerOf(b.lo + (b.hi - b.lo) / 2);
    for (int z = b.lo.z(); z < b.hi.z(); ++z) {
      for (int y = b.lo.y(); y < b.hi.y(); ++y) {
        for (int x = b.lo.x(); x < b.hi.x(); ++x) {
          const int c = g.index(core::Vec3i(x, y, z));
          solve_rank[c] = r;
          cell_colour[c] = colour[t];
        }
      }
    }
    mine[t] = r == rank_ ? 1 : 0;
  }
  solve_tiles_ = core::solveOrder(colour, &mine);
  for (int c = 0; c < g.count(); ++c) cells_[cell_rank[c]].push_back(c);
  // The solve's borders, per colour: the cells of this rank's tiles of that colour next to
  // another rank's tiles through a face (sent), and theirs next to this rank's (received); both
  // sides list them alike, ascending.
  // (The last entry: every colour's.)
  border_send_.assign(n_colours + 1, std::vector<std::vector<std::int32_t>>(size_));
  border_recv_.assign(n_colours + 1, std::vector<std::vector<std::int32_t>>(size_));
  std::vector<int> last_send(size_, -1), last_recv(size_, -1);
  for (int c = 0; c < g.count(); ++c) {
    const int owner = solve_rank[c];
    forEachCellNear(g, g.cell(c), 1, true, [&](int d) {
      const int o = solve_rank[d];
      if (owner == rank_ && o != rank_ && last_send[o] != c) {
        border_send_[cell_colour[c]][o].push_back(c);
        border_send_[n_colours][o].push_back(c);
        last_send[o] = c;
      }
      if (o == rank_ && owner != rank_ && last_recv[owner] != c) {
        border_recv_[cell_colour[c]][owner].push_back(c);
        border_recv_[n_colours][owner].push_back(c);
        last_recv[owner] = c;
      }
    });
  }
  border_buf_.resize(size_);
  listHalo(cell_rank, solve_rank);
}

void Subdomain::listHalo(const std::vector<int>& cell_rank, const std::vector<int>& solve_rank) {
  const core::CellGrid& g = model_.fluid.grid;
  for (CellShare* share : {&sums_, &water_}) {
    share->send.assign(size_, {});
    share->recv.assign(size_, {});
    share->buf.resize(size_);
  }
  kept_cells_.clear();
  if (model_.fluid.scheme != core::FluidModel::Scheme::kImplicit) {
    // The explicit scheme's step runs on every rank over the whole grid (it is not shared): each
    // needs every cell's pore-volume sums, and its water is every rank's own.
    for (int r = 0; r < size_; ++r) {
      if (r == rank_) continue;
      sums_.send[r] = cells_[rank_];
      sums_.recv[r] = cells_[r];
    }
    return;
  }
  // Rank r keeps current the cells within kHaloCells of those it sums and within one of those
  // it solves (the rows' neighbours: their pressures, pore volumes and carried water). So a
  // cell c is kept by the ranks that sum a cell within kHaloCells of c or solve one within one
  // of it: the sums of a cell go from the rank that sums it, and its water from the rank that
  // solves it, to those ranks. Both sides list from the same cells, ascending.
  const auto keepers = [&](int c, auto&& f) {
    const core::Vec3i p = g.cell(c);
    forEachCellNear(g, p, kHaloCells, false, [&](int d) { f(cell_rank[d]); });
    forEachCellNear(g, p, 1, false, [&](int d) { f(solve_rank[d]); });
  };
  std::vector<int> last_sum(size_, -1), last_water(size_, -1);
  std::vector<std::uint8_t> kept(g.count(), 0);
  for (int c = 0; c < g.count(); ++c) {
    const bool sums = cell_rank[c] == rank_, solves = solve_rank[c] == rank_;
    if (!sums && !solves) continue;
    const core::Vec3i p = g.cell(c);
    if (sums) forEachCellNear(g, p, kHaloCells, false, [&](int d) { kept[d] = 1; });
    if (solves) forEachCellNear(g, p, 1, false, [&](int d) { kept[d] = 1; });
    keepers(c, [&](int r) {
      if (r == rank_) return;
      if (sums && last_sum[r] != c) sums_.send[r].push_back(c), last_sum[r] = c;
      if (solves && last_water[r] != c) water_.send[r].push_back(c), last_water[r] = c;
    });
  }
  // The water's per-cell stages compute these cells only.
  for (int c = 0; c < g.count(); ++c) {
    if (!kept[c]) continue;
    kept_cells_.push_back(c);
    if (cell_rank[c] != rank_) sums_.recv[cell_rank[c]].push_back(c);
    if (solve_rank[c] != rank_) water_.recv[solve_rank[c]].push_back(c);
  }
}

std::size_t Subdomain::haloCells() const {
  if (cells_.empty()) return 0;
  const std::size_t own = cells_[rank_].size();
  if (kept_cells_.empty()) return static_cast<std::size_t>(model_.fluid.grid.count()) - own;
  std::size_t n = 0;  // the kept cells this rank does not sum
  for (std::int32_t c : kept_cells_) n += std::binary_search(cells_[rank_].begin(), cells_[rank_].end(), c) ? 0 : 1;
  return n;
}

void Subdomain::forgetFarCells() {
  if (kept_cells_.empty()) return;  // no water, or the explicit scheme: every cell kept
  const int n = model_.fluid.grid.count();
  std::vector<std::uint8_t> kept(n, 0);
  for (std::int32_t c : kept_cells_) kept[c] = 1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  core::FluidState& fs = local_.fluid;
  for (int c = 0; c < n; ++c) {
    if (kept[c]) continue;
    fs.pressure[c] = fs.pore_volume[c] = fs.water_volume[c] = nan;
    for (int a = 0; a < 3; ++a) fs.face_flow[a][c] = fs.low_face_flow[a][c] = nan;
    if (!fs.face_solid_area.empty()) fs.face_solid_area[c] = Vec3::Constant(nan);
  }
}

template <class Pack, class Unpack>
void Subdomain::shareHalo(CellShare& share, int per_cell, Pack&& pack, Unpack&& unpack) {
  requests_.clear();
  for (int r = 0; r < size_; ++r) {
    const std::size_t n_send = share.send[r].size(), n_recv = share.recv[r].size();
    if (n_send + n_recv == 0) continue;
    share.buf[r].resize((n_send + n_recv) * per_cell);
    if (n_recv == 0) continue;
    requests_.emplace_back();
    MPI_Irecv(share.buf[r].data() + n_send * per_cell, static_cast<int>(n_recv * per_cell),
              MPI_DOUBLE, r, kCellTag, comm_, &requests_.back());
  }
  for (int r = 0; r < size_; ++r) {
    if (share.send[r].empty()) continue;
    double* p = share.buf[r].data();
    for (std::int32_t c : share.send[r]) pack(c, p), p += per_cell;
    const int n = static_cast<int>(share.send[r].size()) * per_cell;
    requests_.emplace_back();
    MPI_Isend(share.buf[r].data(), n, MPI_DOUBLE, r, kCellTag, comm_, &requests_.back());
    bytes_sent_ += static_cast<std::size_t>(n) * sizeof(double);
  }
  if (requests_.empty()) return;
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  for (int r = 0; r < size_; ++r) {
    const double* p = share.buf[r].data() + share.send[r].size() * per_cell;
    for (std::int32_t c : share.recv[r]) unpack(c, p), p += per_cell;
  }
}

void Subdomain::collectCells(core::FluidState* fs, core::FluidWorkspace* fw,
                             bool everywhere) const {
  const int n_cells = model_.fluid.grid.count();
  const core::FluidState& from = local_.fluid;
  const core::FluidWorkspace& fw_from = ws_.fluid;
  const bool forces = fw != nullptr && fw_from.force_factor.size() == static_cast<std::size_t>(n_cells) &&
                      fw_from.gradient.size() == static_cast<std::size_t>(n_cells);
  const int per = kCellState + (forces ? kCellForces : 0);
  std::vector<double> mine;
  mine.reserve(cells_[rank_].size() * per);
  for (std::int32_t c : cells_[rank_]) {
    mine.push_back(from.pore_volume[c]);
    mine.push_back(from.water_volume[c]);
    mine.push_back(from.pressure[c]);
    for (int a = 0; a < 3; ++a) mine.push_back(from.face_flow[a][c]);
    for (int a = 0; a < 3; ++a) mine.push_back(from.low_face_flow[a][c]);
    for (int a = 0; a < 3; ++a) mine.push_back(from.face_solid_area[c][a]);
    if (!forces) continue;
    for (int a = 0; a < 3; ++a) mine.push_back(fw_from.gradient[c][a]);
    for (int a = 0; a < 3; ++a) mine.push_back(fw_from.force_factor[c][a]);
  }
  std::vector<int> counts(size_), at(size_);
  int total = 0;
  for (int r = 0; r < size_; ++r) {
    at[r] = total;
    counts[r] = static_cast<int>(cells_[r].size()) * per;
    total += counts[r];
  }
  const bool here = everywhere || rank_ == 0;
  std::vector<double> all(here ? static_cast<std::size_t>(total) : 0);
  if (everywhere) {
    MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(),
                   counts.data(), at.data(), MPI_DOUBLE, comm_);
  } else {
    MPI_Gatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(),
                counts.data(), at.data(), MPI_DOUBLE, 0, comm_);
  }
  if (!here) return;
  for (int r = 0; r < size_; ++r) {
    const double* p = all.data() + at[r];
    for (std::int32_t c : cells_[r]) {
      fs->pore_volume[c] = *p++;
      fs->water_volume[c] = *p++;
      fs->pressure[c] = *p++;
      for (int a = 0; a < 3; ++a) fs->face_flow[a][c] = *p++;
      for (int a = 0; a < 3; ++a) fs->low_face_flow[a][c] = *p++;
      for (int a = 0; a < 3; ++a) fs->face_solid_area[c][a] = *p++;
      if (!forces) continue;
      for (int a = 0; a < 3; ++a) fw->gradient[c][a] = *p++;
      for (int a = 0; a < 3; ++a) fw->force_factor[c][a] = *p++;
    }
  }
}

const std::vector<std::int32_t>& Subdomain::solveTiles() const {
  return solve_tiles_;
}

void Subdomain::shareSolveBorder(double* v, double* u, int colour) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t list = colour == kAllColours ? border_send_.size() - 1 : colour;
  const auto& send = border_send_[list];
  const auto& recv = border_recv_[list];
  double* const vs[2] = {v, u};
  const std::size_t per = u == nullptr ? 1 : 2;  // values a cell, vs[0 .. per - 1]
  requests_.clear();
  for (int r = 0; r < size_; ++r) {
    if (recv[r].empty() && send[r].empty()) continue;
    border_buf_[r].resize((send[r].size() + recv[r].size()) * per);
    if (!recv[r].empty()) {
      requests_.emplace_back();
      MPI_Irecv(border_buf_[r].data() + send[r].size() * per, static_cast<int>(recv[r].size() * per),
                MPI_DOUBLE, r, kSolveTag, comm_, &requests_.back());
    }
  }
  for (int r = 0; r < size_; ++r) {
    if (send[r].empty()) continue;
    double* const out = border_buf_[r].data();
    for (std::size_t j = 0; j < per; ++j) {
      for (std::size_t i = 0; i < send[r].size(); ++i) out[j * send[r].size() + i] = vs[j][send[r][i]];
    }
    requests_.emplace_back();
    MPI_Isend(out, static_cast<int>(send[r].size() * per), MPI_DOUBLE, r, kSolveTag, comm_,
              &requests_.back());
    bytes_sent_ += send[r].size() * per * sizeof(double);
  }
  if (requests_.empty()) return;
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  for (int r = 0; r < size_; ++r) {
    const double* const in = border_buf_[r].data() + send[r].size() * per;
    for (std::size_t j = 0; j < per; ++j) {
      for (std::size_t i = 0; i < recv[r].size(); ++i) vs[j][recv[r][i]] = in[j * recv[r].size() + i];
    }
  }
  countSolveMessages(t0);
}

namespace {

// The solve's reduction in one message (Subdomain::sumSolve): an exact sum's bins, added, and
// the bits of a largest mismatch, which order as its values do (it is not negative; a NaN's
// bits are above every finite value's), so their integer max is its max.
void addBinsMaxLast(void* in, void* inout, int* len, MPI_Datatype*) {
  const auto* a = static_cast<const std::int64_t*>(in);
  auto* b = static_cast<std::int64_t*>(inout);
  for (int k = 0; k + 1 < *len; ++k) b[k] += a[k];
  b[*len - 1] = std::max(b[*len - 1], a[*len - 1]);
}

}  // namespace

void Subdomain::sumSolve(core::ExactSum& s, double& m) {
  const auto t0 = std::chrono::steady_clock::now();
  if (solve_op_ == MPI_OP_NULL) MPI_Op_create(&addBinsMaxLast, 1, &solve_op_);
  std::array<std::int64_t, core::ExactSum::kBins + 1> v;
  std::copy(s.bins(), s.bins() + core::ExactSum::kBins, v.begin());
  std::memcpy(&v.back(), &m, sizeof m);
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_INT64_T, solve_op_, comm_);
  std::copy(v.begin(), v.begin() + core::ExactSum::kBins, s.bins());
  std::memcpy(&m, &v.back(), sizeof m);
  bytes_sent_ += v.size() * sizeof(std::int64_t);
  countSolveMessages(t0);
}

void Subdomain::shareWater(core::FluidState& fs) {
  const auto t0 = std::chrono::steady_clock::now();
  shareHalo(
      water_, kCellWater,
      [&](std::int32_t c, double* p) {
        p[0] = fs.water_volume[c];
        p[1] = fs.pressure[c];
        for (int a = 0; a < 3; ++a) p[2 + a] = fs.face_flow[a][c];
        for (int a = 0; a < 3; ++a) p[5 + a] = fs.low_face_flow[a][c];
      },
      [&](std::int32_t c, const double* p) {
        fs.water_volume[c] = p[0];
        fs.pressure[c] = p[1];
        for (int a = 0; a < 3; ++a) fs.face_flow[a][c] = p[2 + a];
        for (int a = 0; a < 3; ++a) fs.low_face_flow[a][c] = p[5 + a];
      });
  countSolveMessages(t0);
}

void Subdomain::afterPoreVolumes(const core::Model&, core::State& state, core::Workspace& ws) {
  const auto t0 = std::chrono::steady_clock::now();
  core::FluidWorkspace& fw = ws.fluid;
  std::vector<double>& pv = state.fluid.pore_volume;
  shareHalo(
      sums_, kCellSums,
      [&](std::int32_t c, double* p) {
        p[0] = pv[c];
        for (int a = 0; a < 3; ++a) p[1 + a] = fw.cell_moment[c][a];
        for (int a = 0; a < 3; ++a) p[4 + a] = fw.face_solid_area[c][a];
      },
      [&](std::int32_t c, const double* p) {
        pv[c] = p[0];
        for (int a = 0; a < 3; ++a) fw.cell_moment[c][a] = p[1 + a];
        for (int a = 0; a < 3; ++a) fw.face_solid_area[c][a] = p[4 + a];
      });
  ws.stage_seconds[static_cast<std::size_t>(core::Stage::kExchange)] += seconds(t0);
}

void Subdomain::plateSums(const core::State& state, core::Vec3& momentum, core::Vec3& force,
                          double& mass) {
  // Every rank's plate elements, summed in global order as one process sums them.
  constexpr int kPer = 8;
  plate_out_.clear();
  for (std::uint32_t i : owned_) {
    if (state.type[i] != core::ElementType::kLoadingPlate) continue;
    plate_out_.push_back(static_cast<double>(gid_[i]));
    plate_out_.push_back(state.mass[i]);
    for (int a = 0; a < 3; ++a) plate_out_.push_back(state.v[i][a]);
    for (int a = 0; a < 3; ++a) plate_out_.push_back(state.force[i][a]);
  }
  int mine = static_cast<int>(plate_out_.size());
  plate_count_.resize(size_), plate_at_.resize(size_);
  MPI_Allgather(&mine, 1, MPI_INT, plate_count_.data(), 1, MPI_INT, comm_);
  int total = 0;
  for (int r = 0; r < size_; ++r) plate_at_[r] = total, total += plate_count_[r];
  plate_in_.resize(static_cast<std::size_t>(total));
  MPI_Allgatherv(plate_out_.data(), mine, MPI_DOUBLE, plate_in_.data(), plate_count_.data(),
                 plate_at_.data(), MPI_DOUBLE, comm_);
  const std::size_t n = plate_in_.size() / kPer;
  plate_order_.resize(n);
  for (std::size_t k = 0; k < n; ++k) plate_order_[k] = static_cast<std::uint32_t>(k);
  std::sort(plate_order_.begin(), plate_order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return plate_in_[kPer * a] < plate_in_[kPer * b];
  });
  momentum = core::Vec3::Zero(), force = core::Vec3::Zero();
  mass = 0.0;
  for (std::uint32_t k : plate_order_) {
    const double* e = plate_in_.data() + kPer * k;
    const double m = e[1];
    momentum += m * core::Vec3(e[2], e[3], e[4]);
    force += core::Vec3(e[5], e[6], e[7]);
    mass += m;
  }
}

void Subdomain::sortOwnership() {
  owned_.clear(), ghost_.clear();
  for (std::size_t i = 0; i < local_.size(); ++i) {
    (is_owned_[i] ? owned_ : ghost_).push_back(static_cast<std::uint32_t>(i));
  }
}

void Subdomain::listCopies() {
  for (auto& l : send_) l.clear();
  for (auto& l : recv_) l.clear();
  for (std::uint32_t i : owned_) {
    bricks_.forEachHolder(local_.x[i], halo_, [&](int d) {
      if (d != rank_) send_[d].push_back(i);
    });
  }
  for (std::uint32_t i : ghost_) recv_[bricks_.owner(local_.x[i])].push_back(i);
}

void Subdomain::sendCopies() {
  // Per element: x, v, w, travel.
  constexpr int kPer = 12;
  requests_.clear();
  for (int s = 0; s < size_; ++s) {
    if (recv_[s].empty()) continue;
    recv_buf_[s].resize(recv_[s].size() * kPer);
    requests_.emplace_back();
    MPI_Irecv(recv_buf_[s].data(), static_cast<int>(recv_buf_[s].size()), MPI_DOUBLE, s,
              kCopyTag, comm_, &requests_.back());
  }
  for (int d = 0; d < size_; ++d) {
    if (send_[d].empty()) continue;
    std::vector<double>& b = send_buf_[d];
    b.resize(send_[d].size() * kPer);
    double* p = b.data();
    for (std::uint32_t i : send_[d]) {
      for (const Vec3* v : {&local_.x[i], &local_.v[i], &local_.w[i], &local_.travel[i]}) {
        *p++ = (*v)[0], *p++ = (*v)[1], *p++ = (*v)[2];
      }
    }
    requests_.emplace_back();
    MPI_Isend(b.data(), static_cast<int>(b.size()), MPI_DOUBLE, d, kCopyTag, comm_,
              &requests_.back());
    bytes_sent_ += b.size() * sizeof(double);
  }
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  for (int s = 0; s < size_; ++s) {
    const double* p = recv_buf_[s].data();
    for (std::uint32_t i : recv_[s]) {
      for (Vec3* v : {&local_.x[i], &local_.v[i], &local_.w[i], &local_.travel[i]}) {
        (*v)[0] = p[0], (*v)[1] = p[1], (*v)[2] = p[2];
        p += 3;
      }
    }
  }
}

void Subdomain::deal() {
  // Every owned element, with the springs of its touching pairs, to every rank now holding it.
  std::vector<std::vector<char>> out(size_);
  const std::size_t n = local_.size(), n_walls = model_.walls.size();
  const bool listed = core::hasCandidateList(local_);
  for (std::uint32_t i : owned_) {
    const Vec3& x = local_.x[i];
    bricks_.forEachHolder(x, halo_, [&](int d) { pack(local_, gid_, i, Rows::kTouching, out[d]); });
    if (bricks_.owner(x) == rank_ || !listed) continue;
    // It changes owner: count it, and whether it carries history (across the seam: it moved
    // over half a period along a periodic axis since the list's build, the wrap).
    ++moves_;
    bool springs = false;
    const core::ContactList& cl = local_.contacts;
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1] && !springs; ++p) {
      springs = cl.spring[p].squaredNorm() != 0.0;
    }
    for (std::size_t k = 0; k < n_walls && !springs; ++k) {
      springs = local_.wall_spring[k * n + i].squaredNorm() != 0.0;
    }
    if (!springs) continue;
    ++moves_with_springs_;
    for (int a = 0; a < 3; ++a) {
      const AxisCuts& ax = bricks_.axis[a];
      if (ax.periodic && ax.parts() > 1 && std::abs(x[a] - cl.x_ref[i][a]) > 0.5 * (ax.hi - ax.lo)) {
        ++seam_moves_with_springs_;
        break;
      }
    }
  }
  const std::vector<char> in = allToAll(comm_, out, bytes_sent_);
  std::vector<Record> records;
  unpackAll(in, records);
  local_ = assemble(local_, records, false, n_walls, gid_);
  settle();
  ++dealings_;
}

void Subdomain::markCopies(core::Workspace& ws) const {
  ws.copy_kind.assign(local_.size(), core::kOwnElement);
  if (!model_.fluid.enabled) return;
  // A copy whose sphere comes within a thousandth of a cell of this brick (on every axis) may
  // have pieces in its cells; the margin is far above the round-off of locating them.
  const double margin = 1.0e-3 * model_.fluid.grid.width.minCoeff();
  for (std::uint32_t i : ghost_) {
    const bool reaches = bricks_.within(local_.x[i], rank_, local_.radius[i] + margin);
    ws.copy_kind[i] = reaches ? core::kCopy : core::kCopyReachingNothing;
  }
}

void Subdomain::afterDrift(const core::Model& model, core::State& state, core::Workspace& ws) {
  const auto t0 = std::chrono::steady_clock::now();
  sendCopies();
  // Whether any owned element has moved half the skin, decided for all ranks at once.
  int moved = core::hasCandidateList(state) ? 0 : 1;
  const core::HalfSkin half_skin(model);
  for (std::uint32_t i : owned_) {
    if (half_skin.exceeded(state.x[i], state.contacts.x_ref[i])) {
      moved = 1;
      break;
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, &moved, 1, MPI_INT, MPI_MAX, comm_);
  if (moved) {
    deal();
    ws.stage_seconds[static_cast<std::size_t>(core::Stage::kExchange)] += seconds(t0);
    const auto t1 = std::chrono::steady_clock::now();
    core::rebuildNeighbours(model, state, ws);
    ws.stage_seconds[static_cast<std::size_t>(core::Stage::kNeighbours)] += seconds(t1);
    ws.handoff.partners_packed = false;  // the elements are others now
    ws.handoff.near_checked = false;
  } else {
    // (Dealt, the new part's copies are marked by settle.)
    markCopies(ws);
    // The drift packed the ghosts' records before their copies came: pack them again, and see
    // whether a copy left the near list's gap (a ghost's drift is not its owner's).
    if (ws.handoff.partners_packed) {
      for (std::uint32_t i : ghost_) {
        core::packPartner(ws.packed_position.data(), ws.packed_motion.data(), i, state.x[i],
                          state.radius[i], state.v[i], state.mass[i], state.w[i]);
      }
    }
    if (ws.handoff.near_checked && ws.x_near.size() == state.size()) {
      const core::NearHalfGap near_half(ws.near_gap);
      for (std::uint32_t i : ghost_) {
        if (near_half.exceeded(state.x[i], ws.x_near[i])) ws.handoff.near_exceeded = true;
      }
    }
    ws.stage_seconds[static_cast<std::size_t>(core::Stage::kExchange)] += seconds(t0);
  }
  ws.handoff.skin_checked = true;
  ws.handoff.skin_exceeded = false;
}

void Subdomain::evaluateForces(const core::Inputs& inputs) {
  int rebuild = core::needsRebuild(model_, local_) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &rebuild, 1, MPI_INT, MPI_MAX, comm_);
  if (rebuild && core::hasCandidateList(local_)) {
    deal();
    core::rebuildNeighbours(model_, local_, ws_);
  }
  core::evaluateForces(model_, local_, ws_, inputs, this);
}

void Subdomain::step(const core::Inputs& inputs) { core::step(model_, inputs, local_, ws_, this); }

void Subdomain::advance(std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k) step();
}

core::State Subdomain::gather() const {
  bool listed = false;
  std::vector<Record> records =
      collectOwned(comm_, local_, ws_, gid_, owned_, false, false, listed);
  core::State whole;
  if (rank_ == 0) {
    std::vector<std::uint32_t> gid;
    whole = assemble(local_, records, listed, model_.walls.size(), gid);
  }
  if (model_.fluid.enabled && !local_.fluid.pressure.empty()) {
    collectCells(&whole.fluid, nullptr, false);
  }
  return whole;
}

void Subdomain::gatherAll(const core::Model& model, core::State& whole,
                          core::Workspace& ws) const {
  bool listed = false;
  std::vector<Record> records =
      collectOwned(comm_, local_, ws_, gid_, owned_, true, true, listed);
  std::vector<std::uint32_t> gid;
  whole = assemble(local_, records, listed, model_.walls.size(), gid);
  // The measures' view of the last evaluation: rows in the same order as the records' (both
  // ascending in global numbers, every partner present).
  ws = core::Workspace{};
  if (listed) {
    core::indexPairs(whole, ws);
    std::size_t p = 0;
    for (const Record& e : records) {
      for (std::size_t k = 0; k < e.partner.size(); ++k, ++p) {
        ws.pair_touching[p] = e.touching.empty() ? 0 : e.touching[k];
        ws.pair[ws.pair_slot[p]].force = e.pair_force.empty() ? Vec3::Zero() : e.pair_force[k];
      }
    }
  }
  ws.stage_seconds = ws_.stage_seconds;
  ws.n_rebuilds = ws_.n_rebuilds;
  if (model.fluid.enabled && !whole.fluid.pressure.empty()) {
    // Each cell's state and force factors from its rank; the pieces, from the whole state's
    // spheres (the pore volumes they sum to are the ones the ranks summed, bit for bit).
    ws.fluid = ws_.fluid;
    collectCells(&whole.fluid, &ws.fluid, true);
    core::computePoreVolumes(model, whole, ws);
  }
}

Subdomain::Load Subdomain::load() const {
  double busy = 0.0;
  for (std::size_t k = 0; k < core::kStageCount; ++k) {
    if (k != static_cast<std::size_t>(core::Stage::kExchange)) busy += ws_.stage_seconds[k];
  }
  const double mine[2] = {static_cast<double>(owned_.size()), busy};
  std::vector<double> all(2 * static_cast<std::size_t>(size_));
  MPI_Allgather(mine, 2, MPI_DOUBLE, all.data(), 2, MPI_DOUBLE, comm_);
  Load l;
  double most = 0.0, sum = 0.0;
  for (int r = 0; r < size_; ++r) most = std::max(most, all[2 * r + 1]), sum += all[2 * r + 1];
  if (sum > 0.0) l.imbalance = most * size_ / sum;
  for (int r = 0; r < size_; ++r) {
    if (!(all[2 * r] > 0.0 && all[2 * r + 1] > 0.0)) return Load{{}, l.imbalance};
    l.speed.push_back(all[2 * r] / all[2 * r + 1]);
  }
  return l;
}

std::uint64_t Subdomain::hash() const {
  const core::State whole = gather();
  std::uint64_t h = rank_ == 0 ? core::stateHash(whole) : 0;
  MPI_Bcast(&h, 1, MPI_UINT64_T, 0, comm_);
  return h;
}

}  // namespace qs::dist
