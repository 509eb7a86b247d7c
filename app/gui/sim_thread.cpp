#include "app/gui/sim_thread.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include "app/io/memory_budget.h"
#include "app/io/scenario_file.h"
#include "app/io/specimen_cache.h"
#include "app/sim/error.h"

namespace qs::app {

using Clock = std::chrono::steady_clock;

static double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<ProbeSample> sampleProbes(const Simulation& sim, const std::vector<Cell>& cells) {
  std::vector<ProbeSample> out;
  for (const Cell& c : cells) {
    ProbeSample p;
    p.cell = c;
    p.valid = cellValues(sim, c.j, c.k, c.l, p.u, p.e);
    out.push_back(p);
  }
  return out;
}

bool applyLiveEdit(LiveParameters& live, const ParamEdit& edit) {
  return setLive(live, edit.key, edit.value);
}

void copyForView(const Simulation& sim, Simulation& view) {
  view.scenario = sim.scenario;
  view.model = sim.model;
  view.state = sim.state;
  view.control = sim.control;
  view.live = sim.live;
  view.applied = sim.applied;
  view.history.probe_names = sim.history.probe_names;
  view.history.rows.clear();
  view.log = sim.log;
}

static Simulation buildSimulation(const std::string& name, const std::vector<std::string>& sets,
                                  int threads) {
  Scenario scenario = readScenario(name, sets);
  if (threads > 0) scenario.threads = threads;
  checkMemoryFits(scenario);
  return openSimulation(scenario);
}

SimThread::SimThread(const std::string& scenario, const std::vector<std::string>& sets,
                     int threads)
    : scenario_name_(scenario), sets_(sets), threads_(threads) {
  sim_ = buildSimulation(scenario_name_, sets_, threads_);
  initial_ = sim_;
  for (const Cell& c : sim_.scenario.probes) probes_.push_back(c);
  publish(sim_, 0);
  thread_ = std::thread([this] { run(); });
}

SimThread::~SimThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    interrupt_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimThread::requestFrame() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // At most one chunk ahead of what is done: a chunk per frame, never a backlog.
    granted_ = chunks_done_.load() + 1;
  }
  wake_.notify_all();
}

bool SimThread::takeSnapshot(Snapshot& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fresh_) return false;
  std::swap(out, shared_);
  fresh_ = false;
  return true;
}

void SimThread::setProbes(const std::vector<Cell>& probes) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    probes_ = probes;
  }
  wake_.notify_all();
}

// Fills the back buffer without the lock, then swaps it in under the lock.
void SimThread::publish(Simulation& sim, std::int64_t steps) {
  std::vector<Cell> probes;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    probes = probes_;
  }
  Snapshot& s = back_;
  s.serial = ++serial_;
  s.generation = generation_;
  s.scenario_name = scenario_name_;
  copyForView(sim, s.sim);
  s.row = latestHistory(sim);
  core::touchingContacts(sim.model, sim.state, sim.ws, s.contacts);
  s.probes = sampleProbes(sim, probes);
  s.caption = phaseCaption(sim);
  s.done = simulationDone(sim);
  s.steps_last_chunk = steps;
  s.steps_per_second = steps_per_second_;
  s.realtime_factor = realtime_factor_;
  s.edit_log = edit_log_;
  s.error = error_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(shared_, back_);
    fresh_ = true;
  }
}

void SimThread::rebuild(const Chunk& chunk) {
  if (!chunk.switch_to.empty()) {
    // A new scenario: the window keeps drawing the old snapshot and says it is loading.
    busy_ = true;
    Simulation next;
    try {
      next = buildSimulation(chunk.switch_to, {}, threads_);
    } catch (...) {
      busy_ = false;
      throw;
    }
    busy_ = false;
    scenario_name_ = chunk.switch_to;
    sets_.clear();
    sim_ = std::move(next);
    initial_ = sim_;
    have_packed_ = false;
    std::lock_guard<std::mutex> lock(mutex_);
    probes_.clear();
    for (const Cell& c : sim_.scenario.probes) probes_.push_back(c);
  } else if (chunk.restart_packed) {
    // From the packed specimen, keeping the parameters edited since: the copy taken when the
    // packing phase ended here, or the start (which is the packed specimen when it came from
    // the specimen cache).
    const LiveParameters live = sim_.live;
    sim_ = have_packed_ ? packed_ : initial_;
    sim_.live = live;
  } else if (chunk.reset) {
    sim_ = initial_;
    have_packed_ = false;
  }
  error_.clear();
  ++generation_;
  edit_log_.push_back(std::string(chunk.switch_to.empty()
                                      ? (chunk.restart_packed ? "restarted from the packed specimen"
                                                              : "reset to the start")
                                      : "switched to " + chunk.switch_to));
}

void SimThread::run() {
  // The window comes first: the physics runs at a lower priority (Linux: per-thread nice,
  // inherited by the OpenMP workers this thread starts).
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 5);
  auto rate_t0 = Clock::now();
  double rate_sim0 = sim_.state.time;
  std::int64_t rate_steps = 0;
  for (;;) {
    Chunk chunk;
    std::vector<ParamEdit> edits;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      // Steps are due for a granted frame; flat out, once the window has drawn its first.
      auto stepsDue = [&] {
        if (controls_.playing && controls_.flat_out) return granted_ > 0;
        return (controls_.playing || controls_.single_steps > 0) && granted_ > chunks_done_.load();
      };
      wake_.wait(lock, [&] {
        const bool rebuild = controls_.reset || controls_.restart_packed ||
                             !controls_.switch_to.empty();
        return stop_ || rebuild || !controls_.pending.empty() || stepsDue();
      });
      if (stop_) return;
      interrupt_ = false;
      const bool steps_due = stepsDue();
      const bool was_playing = controls_.playing;
      chunk = takeChunk(controls_);
      if (!steps_due) {
        // Woken for a rebuild or an edit only: leave the step budget for its frame.
        if (was_playing) {
          chunk.steps = 0;
          chunk.flat_out = false;
        }
      }
      if (chunk.flat_out) {
        // A publish interval's worth at the last measured rate (one step to measure it first).
        chunk.steps = piece_seconds_per_step_ > 0.0
                          ? std::max<std::int64_t>(1, static_cast<std::int64_t>(
                                                          kFlatOutPublishSeconds / piece_seconds_per_step_))
                          : 1;
      }
      if (!error_.empty() && chunk.steps > 0 && !chunk.reset && !chunk.restart_packed &&
          chunk.switch_to.empty()) {
        chunk.steps = 0;  // a diverged simulation stays stopped until it is rebuilt
      }
      edits = takeEdits(controls_);
    }
    try {
      if (chunk.reset || chunk.restart_packed || !chunk.switch_to.empty()) {
        rebuild(chunk);
        rate_t0 = Clock::now();
        rate_sim0 = sim_.state.time;
        rate_steps = 0;
      }
    } catch (const std::exception& e) {
      error_ = std::string("cannot load: ") + e.what();
    }
    if (!edits.empty()) {
      applyEdits(edits, sim_.state.time,
                 [this](const ParamEdit& e) { return applyLiveEdit(sim_.live, e); }, edit_log_);
    }
    // Advance in pieces of ~50 ms, so that a request cuts a long chunk short.
    std::int64_t done = 0;
    try {
      while (done < chunk.steps && !interrupt_.load() && !simulationDone(sim_)) {
        std::int64_t piece = chunk.steps - done;
        if (piece_seconds_per_step_ > 0.0) {
          piece = std::min<std::int64_t>(
              piece, std::max<std::int64_t>(1, static_cast<std::int64_t>(
                                                   0.05 / piece_seconds_per_step_)));
        } else {
          piece = 1;
        }
        const Phase before = sim_.control.phase;
        const auto t0 = Clock::now();
        advanceSimulation(sim_, piece);
        const double wall = secondsSince(t0);
        piece_seconds_per_step_ = wall / static_cast<double>(piece);
        done += piece;
        rate_steps += piece;
        if (before == Phase::kPacking && sim_.control.phase != Phase::kPacking) {
          packed_ = sim_;
          have_packed_ = true;
        }
      }
    } catch (const std::exception& e) {
      error_ = std::string("stopped: ") + e.what();
    }
    const double window = secondsSince(rate_t0);
    if (window >= 0.5) {
      steps_per_second_ = rate_steps / window;
      realtime_factor_ = (sim_.state.time - rate_sim0) / window;
      rate_t0 = Clock::now();
      rate_sim0 = sim_.state.time;
      rate_steps = 0;
    } else if (chunk.steps == 0 && window > 1.0) {
      steps_per_second_ = 0.0;
      realtime_factor_ = 0.0;
    }
    publish(sim_, done);
    if (chunk.steps > 0) ++chunks_done_;
  }
}

}  // namespace qs::app
