// Rebuildable scratch of the pore-water stages: the per-particle cell pieces (with the positions
// they were computed at, so an unmoved sphere costs nothing), the face conductances, the pressure
// matrix (pattern built once, values rewritten in place each step) and the conjugate-gradient
// vectors. A default-constructed FluidWorkspace is valid: the first stage call builds it.
#pragma once

#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/vec.h"

namespace qs::core {

// The cells a sphere overlaps and its volume in each (at most 2 per axis: cells are at least a
// diameter wide), indexed by m: bit a set for the upper cell along a split axis a. Also, per
// split axis a, its cross-section in that axis's cell face, split among the cells by the other
// two axes' planes (index k: bit 0 for the lower-numbered other axis, bit 1 for the higher).
// Laid out in whole cache lines: the first holds what locating a sphere writes (centre, mask,
// cells), the second the volumes (with the first, all the per-cell sum reads), then the areas.
struct alignas(64) SpherePieces {
  Vec3 x = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  // centre computed at, m
  std::int32_t mask = 0;               // split axes (bit a)
  std::array<std::int32_t, 8> cell{};  // cell index of piece m (m a subset of mask)
  alignas(64) std::array<double, 8> volume{};   // m^3
  std::array<std::array<double, 4>, 3> area{};  // m^2
};

// One internal face between cells c and d = c's + neighbour along `axis`.
struct CellFace {
  std::int32_t c = 0, d = 0;
  std::int32_t axis = 0;
  std::int32_t at_cd = 0, at_dc = 0;  // positions of (c, d) and (d, c) in the matrix values
};

struct FluidWorkspace {
  bool built = false;
  Vec3 grid_origin = Vec3::Zero(), grid_width = Vec3::Zero();  // the grid it was built for, m
  Vec3i grid_n = Vec3i::Zero();
  bool centre_rule = false;                                       // and the volume rule

  std::vector<SpherePieces> pieces;  // per particle
  std::vector<Vec3> split_plane;          // per particle: plane offsets of this step's split, m
  std::vector<std::int8_t> split_mask;    // per particle: its split mask this step, -1: none
  std::vector<std::int32_t> split_order;  // the particles to split, grouped by split mask
  std::vector<double> solid;         // per cell: solid volume, m^3

  std::vector<CellFace> faces;              // internal faces (periodic wrap included)
  std::vector<double> face_conductance;     // per face: A / dx (times K/gamma_w: m^3/(s Pa)), m
  std::vector<double> boundary_conductance; // per cell per bounded face (6 per cell): A/(dx/2), m
  std::array<double, 3> mobility{};         // K_a / gamma_w this step, m^2/(s Pa)
  std::vector<double> cell_permeability_factor;  // Kozeny-Carman factor per cell, -

  Eigen::SparseMatrix<double, Eigen::RowMajor> matrix;  // backward-Euler pressure matrix
  std::vector<std::int32_t> diagonal_at;                 // position of (c, c) in the values
  Eigen::VectorXd rhs, solution, residual, direction, product, preconditioned, inv_diagonal;

  std::vector<Vec3> gradient;        // per cell: grad u, Pa/m
  std::vector<Vec3> force_factor;    // per cell: drag per unit solid volume, N/m^3
  std::vector<Vec3> cell_cut_force;  // per cell: the cut-face forces counted to it, N
  int last_iterations = 0;         // CG iterations (implicit) or sub-steps (explicit), last step
  std::int64_t total_iterations = 0;
};

}  // namespace qs::core
