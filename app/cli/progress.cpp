#include "app/cli/progress.h"

#include "app/sim/report.h"

#include <cmath>
#include <cstdio>

namespace qs::app {

Progress::Progress(std::ostream& out, double end_time, bool terminal, double min_interval_s,
                   double file_interval_s)
    : out_(out), end_time_(end_time), terminal_(terminal),
      min_interval_(terminal ? min_interval_s : file_interval_s),
      t0_(std::chrono::steady_clock::now()), last_(t0_) {}

void Progress::update(double t, std::int64_t steps, const std::string& caption, bool force) {
  const auto now = std::chrono::steady_clock::now();
  // The rates count from the first report, and again from where the clock goes back (a test
  // starts from the packed specimen at t = 0): the packing's wall time would otherwise make the
  // test's ETA many times too long.
  if (steps0_ < 0 || t < last_t_) {
    steps0_ = steps;
    sim0_ = t;
    t0_ = now;
  }
  last_t_ = t;
  if (!force && std::chrono::duration<double>(now - last_).count() < min_interval_) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - t0_).count();
  const double rate = wall > 0 ? (steps - steps0_) / wall : 0.0;
  const double sim_rate = wall > 0 ? (t - sim0_) / wall : 0.0;
  const double eta = sim_rate > 0 ? (end_time_ - t) / sim_rate : NAN;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s  t = %.4f / %.4f s   %.0f steps/s   ETA %s%s   %s%s", terminal_ ? "\r" : "", t,
                end_time_, rate, at_most_ ? "at most " : "", formatDuration(eta).c_str(), caption.c_str(),
                terminal_ ? "\033[K" : "\n");
  out_ << buf << std::flush;
  drawn_ = terminal_;
}

void Progress::setEnd(double end_time, bool at_most) {
  end_time_ = end_time;
  at_most_ = at_most;
}

void Progress::finish() {
  if (drawn_) out_ << "\n" << std::flush;
  drawn_ = false;
}

}  // namespace qs::app
