// `quicksand gui`: the window loop. The render thread (this one) polls events, takes the newest
// snapshot from its source (the physics thread, sim_thread.h, or a finished run's replay,
// replay_source.h), lays out the panels, redraws the 3-D view
// only when something changed, draws ImGui, and handles screenshots and frame recording.
#pragma once

#include <string>
#include <vector>

namespace qs::app {

struct GuiOptions {
  std::string scenario = "demo";   // or a run's folder (replay.qsr in it): replay that run
  std::vector<std::string> sets;   // --set key=value overrides
  int width = 0, height = 0;       // window size; 0 = 1600 x 900 or the screen if smaller
  int threads = 0;                 // physics threads; 0 = all cores but one (at least one)
  long quit_after_frames = 0;      // > 0: close after this many frames (tests)
  double quit_at = 0.0;            // > 0: close at the first frame showing the test at this
                                   // simulated time or later (screenshots on any machine)
  std::string screenshot;          // write the last frame here on exit (tests)
  bool classroom = false;          // start with the classroom preset
  int steps_per_frame = 0;         // 0: keep the default
  std::string record_dir = "out/gui/frames";
  std::string record;              // "view" or "window": record from the first frame (as Ctrl+R)
  double replay_at = -1.0;         // a replay opens at this time, s (< 0: its last record)
};

// Runs the window until it is closed; returns the exit code. Prints the frame count, frames/s
// and the simulated time reached on exit.
int runGui(const GuiOptions& options);

}  // namespace qs::app
