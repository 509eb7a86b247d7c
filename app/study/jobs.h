// Runs of `quicksand run` side by side, each a child process of this program on one thread
// with its own output folder: the cores are used by running realisations concurrently (a
// run's own threads pay OpenMP barriers; separate runs pay nothing), and one run blowing up
// leaves the others and their outputs whole.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "app/sim/report.h"

namespace qs::app {

struct RunJob {
  std::string scenario;           // a built-in name or a path
  std::vector<std::string> sets;  // --set key=value
  std::string out;                // its output folder (history.csv, summary.csv, log.txt, ...)
  std::string label;              // for the progress line: "seed 3"
  std::vector<std::string> extra; // further `run` options (--until 0.1, --frames, ...)
};

struct RunOutcome {
  int exit_code = -1;            // the child's (0 done, 2 bad input, 3 diverged, ...)
  std::vector<Metric> metrics;   // its summary.csv (empty when it did not finish)
  double wall_seconds = 0.0;
};

// Runs every job, `workers` at a time (0: one per core), in order of the list. The terminal
// output of each goes to out/log.txt; `progress` gets a line redrawn in place: jobs done and
// running, each running one's simulated time, the elapsed time and an ETA. Returns the
// outcomes in the jobs' order.
std::vector<RunOutcome> runJobs(const std::vector<RunJob>& jobs, int workers, std::ostream& progress);

// The metrics of a finished run's summary.csv (empty if it has none).
std::vector<Metric> readRunSummary(const std::string& dir);

// This program's executable (/proc/self/exe), for the children.
std::string selfExecutable();

}  // namespace qs::app
