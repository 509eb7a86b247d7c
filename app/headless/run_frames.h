// The frames of a headless run (`quicksand run --frames`): what to draw, checked before the run
// starts (FramePlan), and the recorder that draws them as the run goes (RunFrames): it starts
// with the test (or the packing scenario), draws Fig. 11's section when asked, and encodes the
// movie at the end.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>

#include "app/headless/film_frame.h"
#include "app/headless/frame_recorder.h"
#include "app/sim/simulation.h"
#include "app/view/quantity.h"

namespace qs::app {

struct FramePlan {
  FrameOptions options;   // folder, size, rate and the scene's quantity, map, range and view
  const QuantityInfo* quantity = nullptr;
  bool film = false;      // the film layout (film_frame.h): caption, view, colour bar, plots
  bool section = false;   // seed Fig. 11's vertical section
  bool movie = false;     // encode movie.mp4 at the end
  double playback_fps = 25.0;  // the film's frames per second of playback
  // --range auto-run: the range over every frame of the run. The run measures the frames' values
  // as it goes, then draws them in a second pass from the filmed part's start (the same steps
  // through advanceSimulation, so the same states), which takes the filmed part's time again.
  bool range_over_run = false;
};

// The film's clock. A film second shows `speed` simulated seconds, or the run's span (the test's
// end time, the packing scenario's packing.max_time) over `duration` film seconds: one of the two
// (> 0), else a film of kFilmSeconds. Frames come every speed / fps simulated seconds.
inline constexpr double kFilmSeconds = 10.0;

// The plan for a run writing into `out_dir`, from the options' words. Throws InputError naming
// the option and the value when one is not understood (`layout`: auto, view or plots).
FramePlan planFrames(const Scenario& scenario, const std::string& out_dir, const std::string& size,
                     const std::string& color_by, const std::string& view,
                     const std::string& range, double fps, double speed, double duration, bool section,
                     bool movie, const std::string& layout = "auto");

class RunFrames {
 public:
  explicit RunFrames(FramePlan plan) : plan_(std::move(plan)) {}
  // Starts the recorder once the part of the run that is filmed has begun (the test, or the
  // packing scenario); nothing before, or once started.
  void start(const Simulation& sim);
  // Steps to the next frame (0 when there is no recorder yet or a frame is due now).
  std::int64_t stepsToNextFrame(const core::State& state) const;
  // Writes the frame due at this step, if any (with --range auto-run, measures it).
  void capture(const Simulation& sim);
  // With --range auto-run, draws the frames measured during the run first (drawInTheRunsRange).
  // Says how many frames were written and encodes the movie if asked.
  void finish(const std::string& out_dir, std::ostream& log);

 private:
  void drawInTheRunsRange(std::ostream& log);

  FramePlan plan_;
  std::unique_ptr<FrameRecorder> rec_;
  std::vector<core::ContactForce> contacts_;  // the force network's, reused frame to frame
  std::unique_ptr<FilmFrame> film_;
  std::unique_ptr<Simulation> first_;  // --range auto-run: the filmed part's start, for the second pass
  double run_lo_ = 0.0, run_hi_ = 0.0;  // the values measured so far (lo > hi: none yet)
  const Simulation* sim_ = nullptr;  // the simulation being captured, for the film's hooks
};

}  // namespace qs::app
