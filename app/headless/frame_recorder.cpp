#include "app/headless/frame_recorder.h"

#include "app/sim/simulation.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "app/headless/osmesa_context.h"
#include "app/io/png_writer.h"
#include "core/step.h"
#include "render/renderer.h"

namespace qs::app {

struct FrameRecorder::RendererHolder {
  render::Renderer renderer;
  explicit RendererHolder(render::GlContext& c) : renderer(c) {}
};

std::int64_t FrameRecorder::stepsPerFrame(double dt, double fps) {
  if (!(dt > 0.0) || !(fps > 0.0)) throw std::runtime_error("frames: dt and fps must be > 0");
  return stepsIn(1.0 / fps, dt);
}

FrameRecorder::FrameRecorder(const FrameOptions& options, const core::Model& model,
                             const core::State& start)
    : options_(options), start_step_(start.step) {
  if (options_.width <= 0 || options_.height <= 0) {
    throw std::runtime_error("frames: the size must be positive");
  }
  steps_per_frame_ = stepsPerFrame(model.dt, options_.fps);
  if (!options_.dir.empty()) std::filesystem::create_directories(options_.dir);
  if (options_.view_width < 0 || options_.view_height < 0 || options_.view_width > options_.width ||
      options_.view_height > options_.height) {
    throw std::runtime_error("frames: the view must fit in the frame");
  }
  context_ = std::make_unique<OsMesaContext>(viewWidth(), viewHeight());
  renderer_ = std::make_unique<RendererHolder>(*context_);
  const float aspect = static_cast<float>(viewWidth()) / viewHeight();
  scene_.camera = defaultCamera(model, start, options_.scene.view, aspect);
  range_fixed_ = !options_.scene.auto_range;
}

FrameRecorder::~FrameRecorder() = default;

int FrameRecorder::viewWidth() const { return options_.view_width > 0 ? options_.view_width : options_.width; }
int FrameRecorder::viewHeight() const { return options_.view_height > 0 ? options_.view_height : options_.height; }

std::int64_t FrameRecorder::nextFrameStep() const {
  return start_step_ + static_cast<std::int64_t>(frames_) * steps_per_frame_;
}

std::int64_t FrameRecorder::stepsToNextFrame(const core::State& state) const {
  return std::max<std::int64_t>(0, nextFrameStep() - state.step);
}

std::string FrameRecorder::framePath(int k) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", k);
  return (std::filesystem::path(options_.dir) / name).string();
}

void FrameRecorder::renderImage(const core::Model& model, const core::State& state,
                                const Field* field, render::Image& image,
                                const std::vector<core::ContactForce>* contacts) {
  const render::Camera camera = scene_.camera;
  buildScene(model, state, options_.scene, field, scene_, contacts);
  scene_.camera = camera;
  if (edit_) edit_(scene_);
  context_->makeCurrent();
  renderer_->renderer.render(scene_);
  context_->endFrame();
  if (!compose_) {
    context_->readRgb(image);
    return;
  }
  context_->readRgb(view_);
  compose_(scene_, view_, image);
}

namespace {

// Every value a frame shows in colour: the grains' and, when the cells are drawn, the cells'.
std::vector<float> shownValues(const core::State& state, const SceneOptions& o, const Field* field) {
  std::vector<float> s = particleScalar(state, o, field, nullptr, nullptr);
  if (field && o.cell_view != render::CellView::kHidden) {
    for (double v : field->per_cell) s.push_back(static_cast<float>(v));
  }
  return s;
}

}  // namespace

bool FrameRecorder::measure(const core::State& state, const Field* field, double& lo, double& hi) {
  if (state.step < nextFrameStep()) return false;
  for (float v : shownValues(state, options_.scene, field)) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, static_cast<double>(v));
    hi = std::max(hi, static_cast<double>(v));
  }
  ++frames_;
  return true;
}

void FrameRecorder::restart(double lo, double hi) {
  frames_ = 0;
  options_.scene.auto_range = false;
  options_.scene.lo = lo;
  options_.scene.hi = hi;
  range_fixed_ = true;
}

bool FrameRecorder::capture(const core::Model& model, const core::State& state,
                            const Field* field, const std::vector<core::ContactForce>* contacts) {
  if (state.step < nextFrameStep()) return false;
  if (options_.fixed_range && !range_fixed_) {
    // Fix the range at the first frame whose values spread.
    std::vector<float> s = shownValues(state, options_.scene, field);
    float a = 0.0f, b = 0.0f;
    bool any = false;
    for (float v : s) {
      if (!std::isfinite(v)) continue;
      a = any ? std::min(a, v) : v;
      b = any ? std::max(b, v) : v;
      any = true;
    }
    if (any && b > a) {
      render::autoRange(s, options_.scene.map, options_.scene.lo, options_.scene.hi);
      options_.scene.auto_range = false;
      range_fixed_ = true;
    }
  }
  renderImage(model, state, field, image_, contacts);
  writePng(framePath(frames_), image_);
  ++frames_;
  return true;
}

void recordFrames(const core::Model& model, core::State& state, core::Workspace& ws,
                  FrameRecorder& recorder, int n_frames,
                  const std::function<const Field*()>& field) {
  for (int k = 0; k < n_frames; ++k) {
    const std::int64_t n = recorder.stepsToNextFrame(state);
    if (n > 0) core::advance(model, state, ws, n);
    recorder.capture(model, state, field ? field() : nullptr);
  }
}

}  // namespace qs::app
