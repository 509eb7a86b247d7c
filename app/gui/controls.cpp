#include "app/gui/controls.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>

namespace qs::app {

void togglePlay(Controls& c) { c.playing = !c.playing; }

void requestSingleStep(Controls& c) {
  c.playing = false;
  ++c.single_steps;
}

// The rung at or just below the current speed, so an off-ladder value (set from the panel)
// still walks sensibly.
static int rungOf(int steps_per_frame) {
  int rung = 0;
  for (int i = 0; i < static_cast<int>(std::size(kSpeedLadder)); ++i) {
    if (kSpeedLadder[i] <= steps_per_frame) rung = i;
  }
  return rung;
}

void speedUp(Controls& c) {
  if (c.flat_out) return;
  const int last = static_cast<int>(std::size(kSpeedLadder)) - 1;
  const int rung = rungOf(c.steps_per_frame);
  if (kSpeedLadder[rung] == c.steps_per_frame && rung == last) {
    c.flat_out = true;
    return;
  }
  c.steps_per_frame = kSpeedLadder[std::min(rung + 1, last)];
}

void speedDown(Controls& c) {
  if (c.flat_out) {
    c.flat_out = false;
    c.steps_per_frame = kSpeedLadder[std::size(kSpeedLadder) - 1];
    return;
  }
  const int rung = rungOf(c.steps_per_frame);
  // Off the ladder: drop to the rung below the value; on it, one rung down.
  const int target = kSpeedLadder[rung] == c.steps_per_frame ? rung - 1 : rung;
  c.steps_per_frame = kSpeedLadder[std::max(target, 0)];
}

void requestReset(Controls& c) { c.reset = true; }

void requestRestartPacked(Controls& c) { c.restart_packed = true; }

void requestScenario(Controls& c, const std::string& name) { c.switch_to = name; }

void queueEdit(Controls& c, ParamEdit edit) {
  for (ParamEdit& e : c.pending) {
    if (e.key == edit.key) {
      e.value = edit.value;
      return;
    }
  }
  c.pending.push_back(std::move(edit));
}

Chunk takeChunk(Controls& c) {
  Chunk chunk;
  chunk.reset = c.reset;
  chunk.restart_packed = c.restart_packed;
  chunk.switch_to = std::move(c.switch_to);
  c.reset = false;
  c.restart_packed = false;
  c.switch_to.clear();
  if (c.playing) {
    chunk.flat_out = c.flat_out;
    chunk.steps = c.flat_out ? 0 : c.steps_per_frame;
  } else {
    chunk.steps = c.single_steps;
  }
  c.single_steps = 0;
  return chunk;
}

std::vector<ParamEdit> takeEdits(Controls& c) {
  std::vector<ParamEdit> edits;
  edits.swap(c.pending);
  return edits;
}

void applyEdits(const std::vector<ParamEdit>& edits, double time, const ApplyEdit& apply,
                std::vector<std::string>& log) {
  for (const ParamEdit& e : edits) {
    const bool ok = apply(e);
    char line[256];
    std::snprintf(line, sizeof line, "t = %.4f s: %s = %.6g%s", time, e.key.c_str(), e.value,
                  ok ? "" : "  (refused)");
    log.emplace_back(line);
  }
}

// ---- picking ----------------------------------------------------------------------------------

}  // namespace qs::app
