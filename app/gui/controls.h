// The window's control logic as plain data and free functions, testable without a window or GL:
// what the keys and buttons do (play/pause, single step, speed, reset, switch scenario), the
// queue of parameter edits that the physics thread applies between steps (and logs). Picking an
// element or a cell from a screen point is view/picking.h.
//
// Threading: the render thread writes Controls through these functions and the physics thread
// takes from it (takeChunk, takeEdits) — the owner (SimThread) holds its mutex around both.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/vec.h"

namespace qs::app {

// One live parameter change: `key` names the parameter as the scenario file does
// (e.g. "loading.amplitude"), `value` is in the scenario file's SI unit.
struct ParamEdit {
  std::string key;
  double value = 0.0;
};

// The ladder of speeds the +/- keys walk, steps per rendered frame; above its top rung the
// physics runs flat out.
inline constexpr int kSpeedLadder[] = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000};

struct Controls {
  bool playing = true;            // advance while true
  // Flat out: the physics steps as fast as it can, as a headless run does, and publishes a
  // snapshot about kFlatOutPublishSeconds apart; the window draws the newest. Otherwise it is
  // slowed on purpose to steps_per_frame steps per rendered frame (frame k is then the state
  // after k * steps_per_frame steps, as the headless frames).
  bool flat_out = true;
  int steps_per_frame = 50;       // steps per published frame while playing, not flat out
  int single_steps = 0;           // steps requested by single-step while paused
  bool reset = false;             // rebuild the scenario from its start
  bool restart_packed = false;    // rebuild from the packed specimen
  std::string switch_to;          // scenario to load instead (empty: none)
  std::vector<ParamEdit> pending; // edits waiting for the next step boundary
  std::vector<std::string> log;   // applied (or refused) edits, oldest first
};

void togglePlay(Controls& c);
// Pauses and asks for one step.
void requestSingleStep(Controls& c);
// Walks the speed ladder up / down one rung: up from its top rung goes flat out, down from flat
// out to the top rung; clamped at the bottom.
void speedUp(Controls& c);
void speedDown(Controls& c);
void requestReset(Controls& c);
void requestRestartPacked(Controls& c);
void requestScenario(Controls& c, const std::string& name);
// Queues an edit; an edit of a key already pending replaces it (the latest slider value wins).
void queueEdit(Controls& c, ParamEdit edit);

// What the physics thread does at the next step boundary.
struct Chunk {
  bool reset = false;
  bool restart_packed = false;
  std::string switch_to;
  std::int64_t steps = 0;         // steps to advance after the rebuild and the edits
  bool flat_out = false;          // playing flat out: the physics thread sizes the chunk
};

// Snapshots a second while flat out: often enough for a smooth view, rarely enough that copying
// the state costs the physics little (a few per cent for 10^4 grains).
inline constexpr double kFlatOutPublishSeconds = 1.0 / 30.0;
// Takes the pending rebuild request and the steps to run now: flat out or steps_per_frame while
// playing, else the requested single steps (consumed). Leaves the edits queued (takeEdits).
Chunk takeChunk(Controls& c);
// Moves the pending edits out of `c`, in the order they were queued.
std::vector<ParamEdit> takeEdits(Controls& c);

// Applies edits through `apply` (true: applied; false: refused, e.g. an unknown key) and appends
// one line per edit to `log`, stamped with the simulated time `time` (s).
using ApplyEdit = std::function<bool(const ParamEdit&)>;
void applyEdits(const std::vector<ParamEdit>& edits, double time, const ApplyEdit& apply,
                std::vector<std::string>& log);

}  // namespace qs::app
