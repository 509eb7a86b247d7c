// Ensembles of realisations: one scenario run for N specimen seeds side by side (jobs.h), each
// realisation's outputs kept in its own folder, and the statistics of what the procedure
// reports (app/sim/report.h) over them: mean, standard deviation, 95 % interval of the mean.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "app/study/jobs.h"
#include "app/study/statistics.h"

namespace qs::app {

struct EnsembleRequest {
  std::string scenario;            // a built-in name or a path
  std::vector<std::string> sets;   // --set, for every realisation
  std::vector<std::string> extra;  // further `run` options for every realisation
  std::uint64_t first_seed = 1;    // realisation k has specimen.seed = first_seed + k
  int realisations = 1;
  int workers = 0;                 // runs at a time (0: one per core)
  std::string out;                 // DIR: DIR/seed_<s>/ per realisation, the summaries in DIR
  std::string name;                // for the summary's title
};

struct Ensemble {
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> dirs;
  std::vector<RunOutcome> runs;
  // Per metric (in the first finished run's order): its name, unit, meaning and statistics
  // over the realisations that finished.
  struct Row {
    Metric metric;  // value unused
    std::vector<double> values;  // per realisation, NaN where it did not finish or report it
    Statistics stats;
  };
  std::vector<Row> rows;
};

// The realisations as jobs (for running them together with others, as the validation does).
std::vector<RunJob> ensembleJobs(const EnsembleRequest& request);

// The statistics of the finished jobs (runs in ensembleJobs' order); writes
// DIR/ensemble.csv and DIR/ensemble.md as runEnsemble does unless `write` is false.
Ensemble summariseEnsemble(const EnsembleRequest& request, std::vector<RunOutcome> runs, bool write = true);

// Runs the realisations and writes DIR/ensemble.csv (a row per realisation: seed, exit code,
// wall time, each metric) and DIR/ensemble.md (the statistics table), atomically.
Ensemble runEnsemble(const EnsembleRequest& request, std::ostream& progress);

// The statistics table as Markdown (also printed at the end of `run --realisations`).
std::string ensembleMarkdown(const Ensemble& e, const std::string& title);

}  // namespace qs::app
