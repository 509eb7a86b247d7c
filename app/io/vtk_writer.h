// ParaView output with VTK's XML writers (IOXML): particles as PolyData (.vtp) with point data
// radius, velocity, displacement, type, cell_pressure, cell_void_ratio; pore-water cells as
// ImageData (.vti) with cell data pressure, void_ratio, porosity, flow; and one .pvd collection
// per series whose entries carry the physical time, rewritten (write-then-rename) after every
// frame so an interrupted run leaves a readable series. Binary appended data, zlib-compressed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/sim/simulation.h"

namespace qs::app {

// One process's part of a run shared among processes: the elements it owns, to write as its
// piece of each frame (a .vtp per rank, gathered by a .pvtp that rank 0 writes).
struct VtkPiece {
  const core::State* state = nullptr;    // the process's elements (owned and copies)
  std::vector<std::uint32_t> owned;      // which of them it owns, ascending
  int rank = 0, ranks = 1;
};

class VtkSeries {
 public:
  // Files go to dir/vtk/particles_NNNNN.vtp, dir/vtk/cells_NNNNN.vti, dir/particles.pvd and
  // dir/cells.pvd. On resume, `first_index` continues the numbering and `times` the entries.
  // With resume_time >= 0 the entries of an existing series up to that time are kept (a resumed
  // run continues the series); later ones are dropped and written again.
  explicit VtkSeries(const std::string& dir, double resume_time = -1.0);
  // Writes one frame of the current state at its simulated time.
  void write(const Simulation& sim);
  // The same for a run shared among processes, in two calls: every rank at the same frames
  // writes its piece, vtk/particles_NNNNN_rR.vtp; then, once all have (a barrier between),
  // rank 0 writes vtk/particles_NNNNN.pvtp, which ParaView reads as the frame's particles, the
  // cells and the collections.
  void writePiece(const Simulation& sim, const VtkPiece& piece);
  void publishPieces(const Simulation& sim, int ranks);
  int frames() const { return static_cast<int>(times_.size()); }

 private:
  void writeCollections() const;
  std::string dir_;
  std::vector<double> times_;
  std::vector<std::string> particle_files_, cell_files_;
};

// Writers for one state (used by VtkSeries and the tests).
void writeParticlesVtp(const Simulation& sim, const std::string& path);
// The elements `only` (all: null) of a state, under a model's grid.
void writeParticlesVtp(const core::Model& model, const core::State& state,
                       const std::vector<std::uint32_t>* only, const std::string& path);
// The .pvtp of a frame written in pieces (file names relative to the .pvtp's folder).
void writeParticlesPvtp(const std::string& path, const std::vector<std::string>& pieces);
void writeCellsVti(const Simulation& sim, const std::string& path);

}  // namespace qs::app
