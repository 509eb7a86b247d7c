#include "app/study/jobs.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "app/sim/error.h"
#include "app/sim/report.h"

extern char** environ;

namespace qs::app {

namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  std::size_t job = 0;
  pid_t pid = -1;
  Clock::time_point start;
};

pid_t spawn(const RunJob& job) {
  std::filesystem::create_directories(job.out);
  std::vector<std::string> args = {selfExecutable(), "run", job.scenario, "--out", job.out,
                                   "--threads", "1"};
  for (const std::string& s : job.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  args.insert(args.end(), job.extra.begin(), job.extra.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log = job.out + "/log.txt";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(std::string("cannot start ") + argv[0] + ": " + std::strerror(rc));
  return pid;
}

// The fraction of a running job done: its progress line's "t = A / B s" on the test's clock;
// 0 when there is none yet, and -1 while it packs its specimen first (the packing's clock runs
// to packing.max_time "at most", so it says nothing of the test's share).
double fractionDone(const RunJob& job) {
  std::ifstream in(job.out + "/log.txt", std::ios::binary | std::ios::ate);
  if (!in) return 0.0;
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 400);
  in.seekg(from);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  // The last progress line ("t = a / b s ..."), past the log's own "t = ... s: ..." lines.
  double a = 0.0, b = 0.0;
  for (std::size_t at = tail.rfind("t = "); at != std::string::npos; at = at ? tail.rfind("t = ", at - 1) : std::string::npos) {
    if (std::sscanf(tail.c_str() + at, "t = %lf / %lf", &a, &b) != 2 || !(b > 0.0)) continue;
    const std::size_t eol = tail.find('\n', at);
    if (tail.substr(at, eol == std::string::npos ? std::string::npos : eol - at).find("ETA at most") != std::string::npos) {
      return -1.0;
    }
    return std::clamp(a / b, 0.0, 1.0);
  }
  return 0.0;
}


}  // namespace

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's executable (/proc/self/exe)");
  return p.string();
}

std::vector<Metric> readRunSummary(const std::string& dir) {
  std::vector<Metric> out;
  std::ifstream in(dir + "/summary.csv");
  std::string line;
  if (!std::getline(in, line)) return out;
  while (std::getline(in, line)) {
    Metric m;
    std::stringstream r(line);
    std::string value;
    std::getline(r, m.name, ',');
    std::getline(r, value, ',');
    std::getline(r, m.unit, ',');
    std::getline(r, m.meaning);
    if (m.meaning.size() >= 2 && m.meaning.front() == '"') m.meaning = m.meaning.substr(1, m.meaning.size() - 2);
    char* end = nullptr;
    m.value = std::strtod(value.c_str(), &end);
    if (end == value.c_str()) m.value = NAN;
    out.push_back(m);
  }
  return out;
}

std::vector<RunOutcome> runJobs(const std::vector<RunJob>& jobs, int workers, std::ostream& progress) {
  // Redrawn in place on a terminal; into a file, a plain line every half minute.
  const bool terminal = &progress == &std::cerr && ::isatty(STDERR_FILENO) != 0;
  if (workers <= 0) workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<RunOutcome> outcomes(jobs.size());
  std::vector<Running> running;
  std::size_t next = 0, done = 0, failed = 0;
  const Clock::time_point t0 = Clock::now();
  Clock::time_point last_draw = t0 - std::chrono::seconds(10);
  while (done < jobs.size()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < workers) {
      running.push_back({next, spawn(jobs[next]), Clock::now()});
      ++next;
    }
    for (std::size_t k = 0; k < running.size();) {
      int status = 0;
      const pid_t r = waitpid(running[k].pid, &status, WNOHANG);
      if (r == running[k].pid) {
        RunOutcome& o = outcomes[running[k].job];
        o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        o.wall_seconds = std::chrono::duration<double>(Clock::now() - running[k].start).count();
        o.metrics = readRunSummary(jobs[running[k].job].out);
        if (o.exit_code != 0) ++failed;
        ++done;
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      } else {
        ++k;
      }
    }
    const Clock::time_point now = Clock::now();
    if (now - last_draw >= (terminal ? std::chrono::milliseconds(500) : std::chrono::milliseconds(30000)) ||
        done == jobs.size()) {
      last_draw = now;
      double work = static_cast<double>(done);
      std::string each;
      for (const Running& r : running) {
        const double f = fractionDone(jobs[r.job]);
        work += std::max(f, 0.0);
        char buf[64];
        if (f < 0.0) std::snprintf(buf, sizeof buf, "  %s packing", jobs[r.job].label.c_str());
        else std::snprintf(buf, sizeof buf, "  %s %.0f %%", jobs[r.job].label.c_str(), 100.0 * f);
        each += buf;
      }
      const double elapsed = std::chrono::duration<double>(now - t0).count();
      const double eta = work > 0.02 ? elapsed * (jobs.size() - work) / work : NAN;
      char head[200];
      std::snprintf(head, sizeof head, "%s  runs: %zu/%zu done%s, %zu running, %s elapsed, ETA %s |", terminal ? "\r" : "",
                    done, jobs.size(), failed ? (", " + std::to_string(failed) + " failed").c_str() : "",
                    running.size(), formatDuration(elapsed).c_str(),
                    std::isfinite(eta) ? formatDuration(eta).c_str() : "-");
      progress << head << each << (terminal ? "\x1b[K" : "\n") << std::flush;
    }
    if (done < jobs.size()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (terminal) progress << "\n";
  return outcomes;
}

}  // namespace qs::app
