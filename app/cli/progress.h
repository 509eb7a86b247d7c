// The progress line of long runs on stderr: simulated time / end time, steps/s, ETA. On a
// terminal it is redrawn in place (carriage return) at most a few times a second; into a file or
// a pipe (a realisation's log.txt) it is a plain line every few seconds, so the log reads as text.
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace qs::app {

class Progress {
 public:
  // `terminal`: out is a terminal (redrawn in place every min_interval_s), else lines every
  // file_interval_s.
  Progress(std::ostream& out, double end_time, bool terminal, double min_interval_s = 0.5,
           double file_interval_s = 5.0);
  // Reports the simulated time t (s) after `steps` steps of this run; `caption` names the phase.
  void update(double t, std::int64_t steps, const std::string& caption, bool force = false);
  // The end of the clock the run is on now: a packing before a test runs on its own clock, up
  // to packing.max_time (`at_most`: it may settle sooner), then the test's from zero.
  void setEnd(double end_time, bool at_most);
  void finish();

 private:
  std::ostream& out_;
  double end_time_;
  bool at_most_ = false;
  bool terminal_;
  double min_interval_;
  std::chrono::steady_clock::time_point t0_, last_;
  std::int64_t steps0_ = -1;
  double sim0_ = 0.0;
  double last_t_ = 0.0;  // simulated time of the last report, s
  bool drawn_ = false;
};

}  // namespace qs::app
