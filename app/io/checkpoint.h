// checkpoint.qs: everything a run needs to continue bit for bit — the whole core::State (every
// particle array, the contact springs, the wall springs, the pore water, the RNG), the
// procedure controller, the live parameters and the history so far. The Model and Workspace are
// rebuilt (configureModel; a fresh Workspace is valid at any step boundary). Binary, native
// byte order, for the same build on the same machine; a header names the format version and the
// scenario's resolved text so a checkpoint is not resumed under another scenario.
// The packed specimen is stored in the same format (State only). Both end in a checksum.
#pragma once

#include <string>

#include "app/sim/simulation.h"
#include "core/state.h"

namespace qs::app {

void writeCheckpoint(const Simulation& sim, const std::string& path);  // write-then-rename
// Replaces sim's state, controller, live parameters and history from the file and rebuilds its
// model. Throws InputError if the file is missing, damaged, or from another scenario.
void readCheckpoint(Simulation& sim, const std::string& path);

// Between the resolved scenario a checkpoint was written under and this run's: "" when the run
// may resume from it, else a sentence naming the first key whose change would change the run.
std::string keyChangingTheRun(const std::string& written, const std::string& now);

void writeSpecimen(const core::State& state, const std::string& path);  // write-then-rename
core::State readSpecimen(const std::string& path);                      // InputError if bad
// The specimen file format's tag: part of the cache key, so a new format never meets an old file.
std::string specimenFormat();

}  // namespace qs::app
