// Write-then-rename: a file is written to "<path>.tmp.<pid>" and renamed over <path> only when it is
// complete, so a reader (or a run killed mid-write) never sees half a file.
#pragma once

#include <string>

namespace qs::app {

// Writes `bytes` to path atomically (creates parent folders). Throws std::runtime_error on failure.
void writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace qs::app
