// `quicksand validate`: every validation case run and set beside its theory, written as a
// Markdown report with matplotlib figures. The cases: the quick condition's onset and force
// balance, Terzaghi's consolidation, Seed's pore-pressure curve over an ensemble, drained
// against undrained cyclic torsion, the cycles to liquefaction for three cell sizes, the pore
// water's diffusion series, and the engine's closed forms (free fall, restitution, incline);
// the full run also reproduces the seed paper's figures 4, 5, 8, 9, 10 and 11. The simulations
// run as child processes side by side (jobs.h); each check states its theory, its measurement
// and its tolerance, and the exit code says whether all held.
#pragma once

#include <ostream>
#include <string>

namespace qs::app {

struct ValidateOptions {
  bool quick = false;             // a few minutes: smaller specimens, fewer realisations
  std::string out = "out/validation";  // the report: OUT/validation.md, figures in OUT/validation/
  std::string work;               // the runs' folders (default: out/validation-runs[-quick])
  std::string cache = "out/specimens";  // the packed specimens (specimen.cache_dir)
  int jobs = 0;                   // runs at a time (0: one per core)
  bool report_only = false;       // run nothing: the report from the runs' folders as they are
};

// Returns kExitOk when every check held, kExitCheckFailed when one did not (the report is
// written either way); throws when a run could not be analysed (it failed: its log says why).
int runValidation(const ValidateOptions& options, std::ostream& log);

}  // namespace qs::app
