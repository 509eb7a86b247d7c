#include "app/headless/run_frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

#include "app/sim/error.h"
#include "render/camera.h"

namespace qs::app {

FramePlan planFrames(const Scenario& scenario, const std::string& out_dir, const std::string& size,
                     const std::string& color_by, const std::string& view,
                     const std::string& range, double fps, double speed, double duration, bool section,
                     bool movie, const std::string& layout) {
  FramePlan p;
  FrameOptions& fo = p.options;
  fo.dir = out_dir + "/frames";
  if (speed > 0.0 && duration > 0.0) {
    throw InputError("--speed and --duration: give one (a film second shows --speed simulated seconds, or the "
                     "run fills --duration film seconds)");
  }
  const double span = scenario.procedure == Procedure::kPacking ? scenario.packing_max_time : scenario.end_time;
  if (!(speed > 0.0)) speed = span / (duration > 0.0 ? duration : kFilmSeconds);
  p.playback_fps = fps;
  fo.fps = fps / speed;  // frames per simulated second
  int w = 0, h = 0;
  if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 ||
      h > 8192) {
    throw InputError("--size " + size + ": expected WIDTHxHEIGHT in pixels, e.g. 1280x720");
  }
  fo.width = w;
  fo.height = h;
  FrameLayout fl = FrameLayout::kAuto;
  if (!parseFrameLayout(layout, fl)) {
    throw InputError("--layout " + layout + ": expected auto (the film layout from " +
                     std::to_string(kFilmLayoutMinWidth) + " pixels wide), view or plots");
  }
  p.film = usesFilmLayout(fl, w);
  p.quantity = findQuantity(color_by);
  if (!p.quantity) {
    throw InputError("--color-by " + color_by + ": expected one of " + quantityNames());
  }
  fo.scene.color_by = p.quantity->color_by;
  fo.scene.map = p.quantity->map;
  if (!render::parseViewPreset(view, fo.scene.view)) {
    throw InputError("--view " + view + ": expected one of iso, x, y, z");
  }
  fo.scene.title = scenario.name;
  double lo = 0.0, hi = 0.0;
  if (range == "auto") {
    fo.fixed_range = false;  // each frame its own range, as asked
    fo.scene.auto_range = true;
  } else if (range == "auto-run") {
    p.range_over_run = true;
    fo.scene.auto_range = true;
  } else if (!range.empty()) {
    char tail = 0;
    if (std::sscanf(range.c_str(), "%lf:%lf%c", &lo, &hi, &tail) != 2 || !(hi > lo)) {
      throw InputError("--range " + range + ": expected LO:HI with LO < HI (e.g. -2e4:2e4), auto (each "
                       "frame's own) or auto-run (over the whole run)");
    }
    fo.scene.auto_range = false;
  } else if (defaultRange(*p.quantity, scenario, lo, hi)) {
    fo.scene.auto_range = false;
  }
  fo.scene.lo = lo;
  fo.scene.hi = hi;
  p.section = section;
  p.movie = movie;
  return p;
}

void RunFrames::start(const Simulation& sim) {
  if (rec_) return;
  const bool filmed = sim.control.phase != Phase::kPacking ||
                      sim.scenario.procedure == Procedure::kPacking;
  if (!filmed) return;
  FrameOptions& fo = plan_.options;
  if (plan_.section) {
    // Seed Fig. 11: looking along y at the section, its cells cut by the mid plane coloured by
    // the quantity, its elements drawn small with their displacement since the test began.
    SceneOptions& so = fo.scene;
    sectionBox(sim, so.strip_lo, so.strip_hi);
    so.view = render::ViewPreset::kY;
    so.cell_view = render::CellView::kSlice;
    so.slice_axis = 1;
    so.slice_position = 0.5 * (so.strip_lo.y() + so.strip_hi.y());
    so.cell_alpha = 0.9f;
    so.vectors = true;
    so.project_axis = 1;
    so.vector_scale = 1.0;
    so.radius_factor = 0.35;
    so.hide_outside_strip = true;
    so.travel_ref = sim.state.travel;
  }
  if (fo.scene.force_network) fo.scene.force_scale = referenceContactForce(sim.scenario, sim.state);
  if (plan_.film) {
    film_ = std::make_unique<FilmFrame>(fo.width, fo.height);
    fo.view_width = static_cast<int>(film_->geometry().view.w);
    fo.view_height = static_cast<int>(film_->geometry().view.h);
  }
  rec_ = std::make_unique<FrameRecorder>(fo, sim.model, sim.state);
  if (plan_.range_over_run) first_ = std::make_unique<Simulation>(sim);
  const float aspect = static_cast<float>(rec_->viewWidth()) / rec_->viewHeight();
  if (plan_.section) {
    // Frame the sliced grid across x and z (the slice spans it), the section's depth in y, with
    // room above for the grains the seepage lifts.
    const core::CellGrid& g = sim.model.fluid.grid;
    core::Vec3 lo = g.origin, hi = g.origin + g.n.cast<double>().cwiseProduct(g.width);
    lo.y() = fo.scene.strip_lo.y();
    hi.y() = fo.scene.strip_hi.y();
    hi.z() += 0.15 * (hi.z() - lo.z());
    // The film's colour bar has a column of its own: the box is centred in the view.
    rec_->camera() = plan_.film ? render::frameBox(lo.cast<float>(), hi.cast<float>(), fo.scene.view, aspect)
                                : boxCamera(lo, hi, fo.scene.view, aspect);
  } else if (plan_.film) {
    core::Vec3 lo, hi;
    specimenBox(sim.model, sim.state, lo, hi);
    rec_->camera() = render::frameBox(lo.cast<float>(), hi.cast<float>(), fo.scene.view, aspect);
  }
  if (plan_.film) {
    rec_->setSceneEdit([this](render::Scene& scene) { film_->editScene(scene); });
    rec_->setCompose([this](const render::Scene& scene, const render::Image& view, render::Image& frame) {
      film_->compose(*sim_, scene, view, plan_.section, frame);
    });
  }
}

std::int64_t RunFrames::stepsToNextFrame(const core::State& state) const {
  return rec_ ? rec_->stepsToNextFrame(state) : 0;
}

void RunFrames::capture(const Simulation& sim) {
  if (!rec_ || sim.state.step < rec_->nextFrameStep()) return;
  const Field field = quantityField(sim, *plan_.quantity);
  const bool has_field = !field.per_cell.empty() || !field.per_particle.empty();
  if (plan_.range_over_run && first_) {
    if (run_lo_ > run_hi_) {
      run_lo_ = std::numeric_limits<double>::infinity();
      run_hi_ = -run_lo_;
    }
    rec_->measure(sim.state, has_field ? &field : nullptr, run_lo_, run_hi_);
    return;
  }
  if (plan_.options.scene.force_network) core::touchingContacts(sim.model, sim.state, sim.ws, contacts_);
  sim_ = &sim;
  rec_->capture(sim.model, sim.state, has_field ? &field : nullptr,
                plan_.options.scene.force_network ? &contacts_ : nullptr);
}

void RunFrames::drawInTheRunsRange(std::ostream& log) {
  const int frames = rec_->framesWritten();
  double lo = run_lo_, hi = run_hi_;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {  // nothing finite to colour
    lo = 0.0;
    hi = 1.0;
  } else if (!(hi > lo)) {  // every value alike: a range around it
    lo -= 0.5;
    hi += 0.5;
  }
  if (render::isDiverging(plan_.options.scene.map)) {  // symmetric about zero, as autoRange makes it
    const double m = std::max(std::abs(lo), std::abs(hi));
    lo = -m;
    hi = m;
  }
  char range[64];
  // Every digit, so that --range LO:HI with these numbers draws the same frames again.
  std::snprintf(range, sizeof range, "%.17g to %.17g", lo, hi);
  log << "  drawing " << frames << " frames in the run's range " << range << " (the filmed part again)\n";
  std::unique_ptr<Simulation> pass = std::move(first_);
  rec_->restart(lo, hi);
  // The second pass must not measure again: first_ is empty now.
  int reported = 0;
  while (rec_->framesWritten() < frames && !simulationDone(*pass)) {
    const std::int64_t n = rec_->stepsToNextFrame(pass->state);
    if (n > 0) advanceSimulation(*pass, n);
    capture(*pass);
    // A line at every tenth of the frames: the second pass takes the filmed part's time again.
    if (10 * rec_->framesWritten() >= (reported + 1) * frames) {
      reported = 10 * rec_->framesWritten() / std::max(1, frames);
      log << "  drawn " << rec_->framesWritten() << " of " << frames << " frames (t = " << pass->state.time
          << " s)\n";
    }
  }
  if (rec_->framesWritten() < frames && pass->state.step >= rec_->nextFrameStep()) capture(*pass);
}

void RunFrames::finish(const std::string& out_dir, std::ostream& log) {
  if (!rec_) return;
  if (plan_.range_over_run && first_) drawInTheRunsRange(log);
  char film[96];
  std::snprintf(film, sizeof film, " (a %.3g s film at %.3g frames/s)", rec_->framesWritten() / plan_.playback_fps,
                plan_.playback_fps);
  log << "  " << rec_->framesWritten() << " frames in " << plan_.options.dir << "/" << film << "\n";
  if (!plan_.movie) return;
  std::string msg;
  if (makeMovie(plan_.options.dir, out_dir + "/movie.mp4", plan_.playback_fps, &msg)) {
    log << "  movie " << out_dir << "/movie.mp4\n";
  } else {
    log << "  no movie: " << msg << "\n";
  }
}

}  // namespace qs::app
