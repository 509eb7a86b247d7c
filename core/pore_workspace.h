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
// diameter wide).
struct SpherePieces {
  Vec3 x = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());  // centre computed at, m
  std::array<std::int32_t, 8> cell{};  // cell indices
  std::array<double, 8> volume{};      // m^3
  std::int32_t count = 0;              // pieces in use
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
  std::vector<double> solid;         // per cell: solid volume, m^3

  std::vector<CellFace> faces;              // internal faces (periodic wrap included)
  std::vector<double> face_conductance;     // per face: K A / (gamma_w dx), m^3/(s Pa)
  std::vector<double> boundary_conductance; // per cell per bounded face (6 per cell), m^3/(s Pa)
  std::vector<double> cell_permeability_factor;  // Kozeny-Carman factor per cell, -

  Eigen::SparseMatrix<double, Eigen::RowMajor> matrix;  // backward-Euler pressure matrix
  std::vector<std::int32_t> diagonal_at;                 // position of (c, c) in the values
  Eigen::VectorXd rhs, solution, residual, direction, product, preconditioned, inv_diagonal;

  std::vector<Vec3> force_factor;  // per cell: -grad u / (1 - n), N/m^3
  int last_iterations = 0;         // CG iterations (implicit) or sub-steps (explicit), last step
  std::int64_t total_iterations = 0;
};

}  // namespace qs::core
