// What the window draws from: a source of snapshots (sim_thread.h's Snapshot) that the render
// thread takes once per frame and steers through the Controls. Two kinds: the live physics
// thread (SimThread) and a finished run's replay file (ReplaySource). The window, its keys,
// panels and view know only this interface.
#pragma once

#include <functional>
#include <utility>
#include <vector>

namespace qs::app {

struct Cell;
struct Controls;
struct Snapshot;

class SnapshotSource {
 public:
  virtual ~SnapshotSource() = default;
  // Once per rendered frame: lets the source move on (a chunk of steps, the next record).
  virtual void requestFrame() = 0;
  // Swaps the newest snapshot into `out` if there is one since the last call; true then.
  virtual bool takeSnapshot(Snapshot& out) = 0;
  // Runs f on the controls (play, speed, single step, reset, edits).
  virtual void editControls(const std::function<void(Controls&)>& f) = 0;
  // A copy of the controls, for display.
  virtual Controls peekControls() = 0;
  // The probe cells (1-based) whose values the snapshots carry.
  virtual void setProbes(const std::vector<Cell>& probes) = 0;

  template <class F>
  void withControls(F&& f) {
    editControls(std::function<void(Controls&)>(std::forward<F>(f)));
  }
};

}  // namespace qs::app
