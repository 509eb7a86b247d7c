// The window's physics thread (after MuJoCo's `simulate`): it owns the Simulation, advances it
// with the same advanceSimulation as the headless runner, and after every chunk of steps
// publishes a Snapshot. The render thread never waits for a step: it holds the lock only to swap
// the newest snapshot out (takeSnapshot) and to edit the Controls.
//
// Pacing: flat out (Controls::flat_out, the default) the physics steps without waiting for the
// window, as fast as a headless run, and publishes a snapshot every kFlatOutPublishSeconds of
// stepping; the window draws the newest. Slowed on purpose, each rendered frame grants one chunk
// (requestFrame) of Controls::steps_per_frame steps, so when the physics keeps up, published
// frame k is the state after k * steps_per_frame steps, exactly as the headless frames; when it
// does not, the window keeps drawing the last snapshot. Either way nothing steps before the
// window has asked for its first frame. A chunk is advanced in pieces of
// at most ~50 ms so that pause, reset, switch and quit answer quickly however long a chunk is.
//
// Edits and rebuilds requested through the Controls are applied at the start of the next chunk,
// i.e. between steps, and logged there.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/gui/controls.h"
#include "app/gui/source.h"
#include "app/sim/history.h"
#include "app/sim/simulation.h"
#include "core/stress.h"

namespace qs::app {

// Excess pore pressure and void ratio of one probe cell at the snapshot's time.
struct ProbeSample {
  Cell cell;          // 1-based (j,k,l)
  double u = 0.0;     // Pa
  double e = 0.0;     // -
  bool valid = false; // false: outside the grid
};

struct Snapshot {
  std::uint64_t serial = 0;      // increases by one with every publish
  std::uint64_t generation = 0;  // increases with every rebuild (reset, restart, switch)
  std::string scenario_name;     // what was asked for (built-in name or path)
  // The simulation at this moment: everything but the workspace and the history rows (the
  // window keeps its own per-frame history; see gui_history.h).
  Simulation sim;
  HistoryRow row;                    // latestHistory(sim) now
  // The touching contacts of the last force evaluation (their forces and branches), for the
  // force network and the grains' effective stress; the workspace itself is not copied.
  std::vector<core::ContactForce> contacts;
  std::vector<ProbeSample> probes;   // the probe cells' values now
  std::string caption;               // phaseCaption(sim)
  bool done = false;                 // simulationDone(sim)
  std::int64_t steps_last_chunk = 0; // steps the last chunk advanced
  double steps_per_second = 0.0;     // measured over the last ~0.5 s of stepping
  double realtime_factor = 0.0;      // simulated s per wall s over the same window
  std::vector<std::string> edit_log; // Controls::log (applied and refused edits)
  std::string error;                 // why the physics stopped (divergence, bad scenario)
};

// The probe cells' values in sim now (1-based cells; outside the grid: not valid).
std::vector<ProbeSample> sampleProbes(const Simulation& sim, const std::vector<Cell>& cells);

// Applies one edit to the live parameters (app/sim/live.h, picked up by the next
// advanceSimulation), by their table's key and range. False for an unknown key or a value out of
// range (nothing changes then).
bool applyLiveEdit(LiveParameters& live, const ParamEdit& edit);

// The copy published in a snapshot: all of `sim` but the workspace and the history rows.
void copyForView(const Simulation& sim, Simulation& view);

class SimThread : public SnapshotSource {
 public:
  // Loads the scenario (built-in name or path, with --set overrides) and starts the thread.
  // Throws InputError for a bad scenario before any thread starts.
  SimThread(const std::string& scenario, const std::vector<std::string>& sets, int threads);
  ~SimThread() override;  // stops the thread (interrupting a chunk) and joins it
  SimThread(const SimThread&) = delete;
  SimThread& operator=(const SimThread&) = delete;

  // Render thread, once per frame: allows the next chunk to run.
  void requestFrame() override;
  // Swaps the newest snapshot into `out` if one was published since the last call; true then.
  bool takeSnapshot(Snapshot& out) override;
  // Runs f(Controls&) under the lock; wakes the physics thread (an edit or request may be due).
  template <class F>
  void withControls(F&& f) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      f(controls_);
      if (!controls_.playing || controls_.reset || controls_.restart_packed ||
          !controls_.switch_to.empty()) {
        interrupt_ = true;
      }
    }
    wake_.notify_all();
  }
  void editControls(const std::function<void(Controls&)>& f) override { withControls(f); }
  // A copy of the controls, for display (no wake-up).
  Controls peekControls() override {
    std::lock_guard<std::mutex> lock(mutex_);
    return controls_;
  }
  // Probe cells sampled after every chunk (1-based).
  void setProbes(const std::vector<Cell>& probes) override;

  std::int64_t chunksDone() const { return chunks_done_.load(); }
  // True while the physics thread builds a new scenario (the snapshot is the old one).
  bool busy() const { return busy_.load(); }

 private:
  void run();
  void publish(Simulation& sim, std::int64_t steps);
  void rebuild(const Chunk& chunk);

  std::mutex mutex_;
  std::condition_variable wake_;
  Controls controls_;            // guarded by mutex_
  std::vector<Cell> probes_;     // guarded by mutex_
  Snapshot shared_;              // guarded by mutex_: the newest published snapshot
  bool fresh_ = false;           // guarded by mutex_: shared_ not yet taken
  std::int64_t granted_ = 0;     // guarded by mutex_: chunks the render thread allowed
  bool stop_ = false;            // guarded by mutex_
  std::atomic<bool> interrupt_{false};  // cut the running chunk short
  std::atomic<std::int64_t> chunks_done_{0};
  std::atomic<bool> busy_{false};

  // Physics thread only.
  std::string scenario_name_;
  std::vector<std::string> sets_;
  int threads_ = 0;
  Simulation sim_;
  Simulation initial_;           // for reset
  Simulation packed_;            // the state as the packing phase ended, if it ran here
  bool have_packed_ = false;
  Snapshot back_;                // filled without the lock, then swapped with shared_
  std::uint64_t serial_ = 0;
  std::uint64_t generation_ = 0;
  std::string error_;
  std::vector<std::string> edit_log_;
  double steps_per_second_ = 0.0, realtime_factor_ = 0.0;
  double piece_seconds_per_step_ = 0.0;

  std::thread thread_;  // last: starts after every member above exists
};

}  // namespace qs::app
