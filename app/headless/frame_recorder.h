// Headless frames: renders the scene of the simulation state into an OSMesa buffer and writes
// DIR/frame_00000.png, frame_00001.png, ... at `fps` frames per simulated second.
//
// Frame k is the state after start_step + k * stepsPerFrame() steps, whichever path made it:
// steps per frame = max(1, round(1 / (fps * dt))), fixed when the recorder is made. A runner
// advances by stepsToNextFrame() and calls capture(); recordFrames() does exactly that.
//
// The colour range is fixed across the series by default (no flicker in a movie): a fixed
// [lo, hi] from the options, or else the automatic range of the first frame whose values are not
// all equal (a displacement starts at zero everywhere), kept for every later frame.
//
// Typical use (the `run` subcommand):
//   FrameOptions fo; fo.dir = out + "/frames"; fo.fps = 50; fo.scene.color_by = ...;
//   FrameRecorder rec(fo, model, state);
//   while (!done) { advance(rec.stepsToNextFrame(state)); rec.capture(model, state, &field); }
//   if (movie) makeMovie(fo.dir, out + "/movie.mp4", 25.0, &msg);
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "app/io/movie.h"
#include "app/view/scene_builder.h"
#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"
#include "render/image.h"
#include "render/scene.h"

namespace qs::app {

class OsMesaContext;

struct FrameOptions {
  std::string dir;           // folder for the frames (created if missing)
  int width = 1280;          // pixels
  int height = 720;          // pixels
  double fps = 25.0;         // frames per simulated second
  SceneOptions scene;        // quantity, colour map, range, view, cells, vectors
  bool fixed_range = true;   // keep one colour range for the whole series
  // The 3-D view's size when a Compose hook lays the frame out around it (0: the frame's size).
  int view_width = 0;        // pixels
  int view_height = 0;       // pixels
};

class FrameRecorder {
 public:
  // Called after the scene is built and before it is drawn: adds shapes, reads or empties the
  // overlay.
  using SceneEdit = std::function<void(render::Scene& scene)>;
  // Makes the frame (options' width x height) from the rendered view (view_width x
  // view_height) and the scene it shows.
  using Compose = std::function<void(const render::Scene& scene, const render::Image& view, render::Image& frame)>;

  // Makes the OSMesa context and the renderer; `start` fixes step 0 of the series and the
  // camera (framed on the specimen at the start). Throws std::runtime_error if there is no GL.
  FrameRecorder(const FrameOptions& options, const core::Model& model, const core::State& start);
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  static std::int64_t stepsPerFrame(double dt, double fps);
  std::int64_t stepsPerFrame() const { return steps_per_frame_; }
  // Absolute State::step at which the next frame is due.
  std::int64_t nextFrameStep() const;
  // Steps to advance from `state` to the next frame (0: due now).
  std::int64_t stepsToNextFrame(const core::State& state) const;

  // Writes the next frame if the state has reached its step; returns whether it wrote one.
  // `field` carries pore-water quantities (may be null).
  // `contacts` (core::touchingContacts) draws the force network when the options ask for it.
  bool capture(const core::Model& model, const core::State& state, const Field* field = nullptr,
               const std::vector<core::ContactForce>* contacts = nullptr);
  // Renders the state into `image` without writing or counting a frame (screenshots, tests).
  void renderImage(const core::Model& model, const core::State& state, const Field* field,
                   render::Image& image, const std::vector<core::ContactForce>* contacts = nullptr);

  // Counts the frame due at this step without drawing it, widening `lo`..`hi` to the values it
  // would show (a first pass for a range over the whole run); returns whether one was due.
  bool measure(const core::State& state, const Field* field, double& lo, double& hi);
  // Starts the series again at its first frame with the range fixed to lo..hi (the second pass).
  void restart(double lo, double hi);

  void setSceneEdit(SceneEdit edit) { edit_ = std::move(edit); }
  void setCompose(Compose compose) { compose_ = std::move(compose); }
  int viewWidth() const;
  int viewHeight() const;

  int framesWritten() const { return frames_; }
  std::string framePath(int k) const;
  const render::Image& lastImage() const { return image_; }
  // The camera used for every frame (framed at the start); may be replaced.
  render::Camera& camera() { return scene_.camera; }
  // The range in use once fixed (after the first frame with a spread).
  const SceneOptions& sceneOptions() const { return options_.scene; }

 private:
  FrameOptions options_;
  std::int64_t start_step_ = 0;
  std::int64_t steps_per_frame_ = 1;
  int frames_ = 0;
  bool range_fixed_ = false;
  std::unique_ptr<OsMesaContext> context_;
  struct RendererHolder;
  std::unique_ptr<RendererHolder> renderer_;
  render::Scene scene_;
  render::Image view_;   // the rendered view, when composed
  render::Image image_;  // the frame
  SceneEdit edit_;
  Compose compose_;
};

// Runs `n_frames` frames from the state: frame 0 is the state as given, then stepsPerFrame()
// steps of core::advance before each next one. `field`, if given, is called before each frame
// for the pore-water quantities (may return null).
void recordFrames(const core::Model& model, core::State& state, core::Workspace& ws,
                  FrameRecorder& recorder, int n_frames,
                  const std::function<const Field*()>& field = {});

}  // namespace qs::app
