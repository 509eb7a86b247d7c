// Reading a packing from a LAMMPS/LIGGGHTS data file (atom_style sphere): the box bounds from
// the header ("xlo xhi" lines) and the `Atoms` lines `id type diameter density x y z`.
#pragma once

#include <string>

#include "core/domain.h"
#include "core/particles.h"

namespace qs::app {

struct LammpsData {
  core::Packing packing;  // in file order of ascending atom id
  core::Vec3 lo = core::Vec3::Zero();
  core::Vec3 hi = core::Vec3::Zero();
};

// Throws InputError naming the file and line on anything malformed.
LammpsData readLammpsData(const std::string& path);

}  // namespace qs::app
