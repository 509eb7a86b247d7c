// One process's part of a run shared among processes over MPI (domain decomposition). The
// elements are cut into bricks (bricks.h: slabs, or a grid of cuts); each rank owns the
// elements of its brick and holds copies ("ghosts") of the other ranks' elements within a halo
// of it, in one core::State sorted
// by the elements' global numbers, so that the engine's step runs on it unchanged: every sum the
// engine forms per element runs in ascending partner order, and the ghosts make each owned
// element's partners the same as in one process, so an owned element's step is the same bits.
//
// The step hands over after the drift (core::Exchange): the owners send their elements' new
// positions and velocities to the ranks holding copies, and every rank learns whether any
// element has moved half the skin. When one has, the candidate list is rebuilt everywhere at
// once, and first the elements are dealt again: each owner sends each of its elements, with the
// tangential springs of its touching pairs (kept in the row of the pair's lower number, so by
// the owner of that element) and its wall springs, to every rank whose brick it is now within a
// halo of. The rank whose brick holds its centre owns it until the next rebuild. The springs thus
// follow an element across a cut and across the periodic seam.
//
// The pore water: each rank owns the cells of its brick (the bricks are cut on the faces of the
// pressure solve's tiles of cells) and keeps them, and a halo of the cells within three of
// them, current in its core::FluidState (the rest of the grid's arrays it holds go stale). Each
// step every rank sums the pore volumes exactly for its cells (it holds every sphere
// overlapping them: the grains' halo is wider than a diameter), in the same chunks of global
// element numbers as one process, and sends them to the ranks whose halo holds them. The
// implicit pressure step is shared (core::Exchange): each rank assembles and solves the rows of
// the tiles in its brick, colour by colour, sending each colour's border cells to its
// neighbours after the colour's sweep, adds its dot products' tile partials exactly with the
// others' (core/exact_sum.h), takes its cells' flows, and sends its cells' water, pressure and
// face flows to the ranks whose halo holds them. The water is thus conserved as in one process,
// bit for bit. (The explicit scheme's step is not shared: there every rank gets every cell's
// sums and steps the whole grid.)
//
// gather() puts the whole run back into one State in global order, the State one process would
// have (the candidate list and every cell's water from its owner included), so a checkpoint from
// any number of ranks resumes on any other number.
#pragma once

#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "core/inputs.h"
#include "core/model.h"
#include "core/state.h"
#include "core/step.h"
#include "core/workspace.h"
#include "dist/bricks.h"

namespace qs::dist {

class Subdomain final : public core::Exchange {
 public:
  // Every rank of comm passes the same model and the same whole state (its water set up:
  // core::initFluid); each keeps its part. Throws std::invalid_argument for bricks cut for
  // another number of ranks, or water not set up.
  // The bricks are cutBricks' unless given (the same on every rank).
  Subdomain(MPI_Comm comm, const core::Model& model, const core::State& whole,
            const Bricks* bricks = nullptr);
  ~Subdomain() override;
  Subdomain(const Subdomain&) = delete;
  Subdomain& operator=(const Subdomain&) = delete;

  // core::evaluateForces and core::step on this rank's part.
  void evaluateForces(const core::Inputs& inputs = core::Inputs{});
  void step(const core::Inputs& inputs = core::Inputs{});
  void advance(std::int64_t n);

  // The whole state in global order, on rank 0 (an empty State elsewhere). Collective.
  core::State gather() const;
  // The whole state on every rank, and in ws what the measures (core/stress.h, core/measure.h,
  // core::excessWaterForce) read of the last force evaluation: the candidate list's reverse
  // index, which pairs touch and their forces, the spheres' pieces in the cells. `model` is the
  // whole run's (element-indexed parts in global order). Collective.
  void gatherAll(const core::Model& model, core::State& whole, core::Workspace& ws) const;
  // core::stateHash of the whole state, the same on every rank. Collective.
  std::uint64_t hash() const;

  // How fast each rank has worked since this part was dealt (or its workspace's stage times
  // were last cleared): per rank its owned elements over its busy seconds (every stage's time
  // but the messages' and the waits'), and the largest busy time over the mean, 1 when even.
  // `speed` is empty until every rank has owned elements and been busy. The same on every rank.
  // Collective. (cutBricks takes `speed` to deal a slower rank fewer elements.)
  struct Load {
    std::vector<double> speed;  // elements/s
    double imbalance = 1.0;
  };
  Load load() const;

  const core::State& local() const { return local_; }
  core::Workspace& workspace() { return ws_; }
  const core::Workspace& workspace() const { return ws_; }
  const Bricks& bricks() const { return bricks_; }
  std::size_t owned() const { return owned_.size(); }
  const std::vector<std::uint32_t>& ownedIndices() const { return owned_; }  // local, ascending
  std::size_t ghosts() const { return local_.size() - owned_.size(); }
  std::size_t total() const { return n_total_; }
  // Global number of local element i.
  std::uint32_t globalIndex(std::size_t i) const { return gid_[i]; }
  bool isOwned(std::size_t i) const { return is_owned_[i] != 0; }
  int rank() const { return rank_; }
  int ranks() const { return size_; }
  MPI_Comm comm() const { return comm_; }
  // The cells this rank keeps current beyond those it sums (its halo of cells: those within
  // three cells of its own and within one of the tiles it solves), and the number it sums.
  std::size_t haloCells() const;
  std::size_t ownedCells() const { return cells_.empty() ? 0 : cells_[rank_].size(); }
  // Sets every value of the cells this rank does not keep current (neither its own nor in its
  // halo) to NaN in its state: what a rank holding only its part of the grid would hold. A run
  // that then gives the one-process bits read none of them.
  void forgetFarCells();
  // Bytes this rank sent since construction: each step's copies, and the dealings at rebuilds.
  std::uint64_t bytesSent() const { return bytes_sent_; }
  // Since construction, on this rank: the dealings (one per rebuild), the owned elements that
  // went to another owner, those of them that carried springs (a touching pair in their row or
  // a wall contact), and those that carried springs across the periodic seam.
  std::int64_t dealings() const { return dealings_; }
  std::int64_t moves() const { return moves_; }
  std::int64_t movesWithSprings() const { return moves_with_springs_; }
  std::int64_t seamMovesWithSprings() const { return seam_moves_with_springs_; }

  // core::Exchange
  void afterDrift(const core::Model& model, core::State& state, core::Workspace& ws) override;
  void afterPoreVolumes(const core::Model& model, core::State& state,
                        core::Workspace& ws) override;
  void plateSums(const core::State& state, core::Vec3& momentum, core::Vec3& force,
                 double& mass) override;
  const std::vector<std::int32_t>& solveTiles() const override;
  void shareSolveBorder(double* v, double* u, int colour) override;
  void sumSolve(core::ExactSum& s, double& m) override;
  void shareWater(core::FluidState& fs) override;

 private:
  void takePart(const core::State& whole);  // this rank's part of a whole state
  void deal();                              // the elements dealt anew (at a rebuild)
  void listCopies();                        // who sends whom which copies, each step
  void sendCopies();                        // the owners' positions and velocities to the copies
  void settle();                            // a new part: who owns what, numbers, copies
  void sortOwnership();                     // owned_/ghost_ lists from is_owned_
  void markCopies(core::Workspace& ws) const;  // which copies the water stages need
  void numberLocally();                     // what the engine indexes by element, for this part
  void listCells();                         // which rank owns which cells of the water
  // The cells each rank keeps, and who sends whom which (per cell: the rank summing it, the
  // rank solving it).
  void listHalo(const std::vector<int>& cell_rank, const std::vector<int>& solve_rank);
  struct CellShare;
  // The cells of `share` to the other ranks (per_cell values each, packed by pack(c, p)), and
  // theirs from them (unpack(c, p)).
  template <class Pack, class Unpack>
  void shareHalo(CellShare& share, int per_cell, Pack&& pack, Unpack&& unpack);
  // Every cell's state into *fs (and with fw, its force factors into *fw) from its rank, on
  // rank 0 or everywhere (elsewhere fs and fw are not touched). Collective.
  void collectCells(core::FluidState* fs, core::FluidWorkspace* fw, bool everywhere) const;
  void countSolveMessages(std::chrono::steady_clock::time_point t0);

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  core::Model model_;
  Bricks bricks_;
  double halo_ = 0.0;
  std::size_t n_total_ = 0;

  core::State local_;
  core::Workspace ws_;
  std::vector<std::uint32_t> gid_;        // global number per local element, ascending
  std::vector<std::uint8_t> is_owned_;    // 1: this rank owns it
  std::vector<std::uint32_t> owned_, ghost_;  // local indices, ascending

  // Each step's copies: to rank d the owned elements send_[d] (ascending), from rank s the
  // ghosts recv_[s] (ascending): both sides list them from the same positions, in global order.
  std::vector<std::vector<std::uint32_t>> send_, recv_;
  std::vector<std::vector<double>> send_buf_, recv_buf_;
  std::vector<MPI_Request> requests_;

  // The water. Rank r sums the cells in its brick, cells_[r] (ascending): their pore-volume
  // sums come from its grains. It solves the tiles whose middle cell it sums (a cut may cross a
  // tile: the cuts follow the grains). Every rank keeps the whole grid's arrays
  // (core::FluidState), current for the cells within kHaloCells of those it sums and within one
  // of those it solves: after each step's pore-volume sums (7 values a cell) it gets the kept
  // cells' sums from the ranks that sum them (sums_), and after the water's step (8 values) their
  // water from the ranks that solve them (water_). Per rank r: the cells sent to r and those
  // received from r, both ascending.
  struct CellShare {
    std::vector<std::vector<std::int32_t>> send, recv;
    std::vector<std::vector<double>> buf;
  };
  std::vector<std::vector<std::int32_t>> cells_;
  CellShare sums_, water_;
  // The cells it keeps current, ascending: the cells its stages compute (core::Workspace::
  // kept_cells; empty, every cell, with the explicit scheme).
  std::vector<std::int32_t> kept_cells_;
  // The implicit solve: this rank's tiles (core::pressureTiles, those in its brick, in the
  // solve's order), per colour (and last for all colours) the cells it sends to and receives
  // from each rank after that colour's sweeps (the tiles' borders, ascending).
  std::vector<std::int32_t> solve_tiles_;
  std::vector<std::vector<std::vector<std::int32_t>>> border_send_, border_recv_;
  std::vector<std::vector<double>> border_buf_;
  MPI_Op solve_op_ = MPI_OP_NULL;  // the dot products' reduction (made on first use)
  // Per element in global order, the model's reference travel of the water's moving boundary;
  // model_ holds this part's, in local order.
  std::vector<double> water_reference_;
  // The rigid plate's elements from every rank (global number, mass, velocity, force).
  std::vector<double> plate_out_, plate_in_;
  std::vector<int> plate_count_, plate_at_;
  std::vector<std::uint32_t> plate_order_;

  std::uint64_t bytes_sent_ = 0;
  std::int64_t dealings_ = 0, moves_ = 0, moves_with_springs_ = 0, seam_moves_with_springs_ = 0;
};

}  // namespace qs::dist
