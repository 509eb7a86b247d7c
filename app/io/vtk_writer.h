// ParaView output with VTK's XML writers (IOXML): particles as PolyData (.vtp) with point data
// radius, velocity, displacement, type, cell_pressure, cell_void_ratio; pore-water cells as
// ImageData (.vti) with cell data pressure, void_ratio, porosity, flow; and one .pvd collection
// per series whose entries carry the physical time, rewritten (write-then-rename) after every
// frame so an interrupted run leaves a readable series. Binary appended data, zlib-compressed.
#pragma once

#include <string>
#include <vector>

#include "app/sim/simulation.h"

namespace qs::app {

class VtkSeries {
 public:
  // Files go to dir/vtk/particles_NNNNN.vtp, dir/vtk/cells_NNNNN.vti, dir/particles.pvd and
  // dir/cells.pvd. On resume, `first_index` continues the numbering and `times` the entries.
  // With resume_time >= 0 the entries of an existing series up to that time are kept (a resumed
  // run continues the series); later ones are dropped and written again.
  explicit VtkSeries(const std::string& dir, double resume_time = -1.0);
  // Writes one frame of the current state at its simulated time.
  void write(const Simulation& sim);
  int frames() const { return static_cast<int>(times_.size()); }

 private:
  void writeCollections() const;
  std::string dir_;
  std::vector<double> times_;
  std::vector<std::string> particle_files_, cell_files_;
};

// Writers for one state (used by VtkSeries and the tests).
void writeParticlesVtp(const Simulation& sim, const std::string& path);
void writeCellsVti(const Simulation& sim, const std::string& path);

}  // namespace qs::app
