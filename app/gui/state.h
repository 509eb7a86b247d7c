// What the window's render thread keeps between frames: the newest snapshot and its history,
// the view settings (camera, colouring, cells, vectors), the selection, the edit buffer of the
// live parameters, and the screenshot / recording counters. Plain data; the gui_* files read and
// write it, the physics thread never sees it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/history.h"
#include "app/gui/sim_thread.h"
#include "app/view/quantity.h"
#include "render/camera.h"
#include "render/colormap.h"
#include "render/scene.h"

namespace qs::app {

class ReplaySource;

struct ViewSettings {
  render::Camera camera;
  bool camera_framed = false;       // set once the first snapshot framed the specimen
  render::ViewPreset preset = render::ViewPreset::kIso;
  Quantity color_by = Quantity::kPressure;  // the quantity table's (app/view/quantity.h)
  render::ColorMap map = render::ColorMap::kCoolWarm;
  bool auto_range = true;
  float range_lo = -1000.0f, range_hi = 1000.0f;  // fixed range in the quantity's unit
  // The snapshot generation whose scenario chose the range (chooseQuantity); another build of
  // the simulation chooses again.
  std::uint64_t range_generation = ~std::uint64_t{0};
  render::CellView cells = render::CellView::kHidden;
  int slice_axis = 1;
  float slice_fraction = 0.5f;      // slice position as a fraction of the grid along the axis
  bool vectors = false;             // displacement vectors of the strip (seed Fig. 11)
  bool force_network = false;       // the contact-force network over small grains
};

struct Selection {
  std::optional<std::size_t> element;  // picked element index
  std::optional<Cell> cell;            // picked cell (1-based), also the live probe
};

struct GuiState {
  Snapshot snap;                    // newest snapshot taken from the source (source.h)
  ReplaySource* replay = nullptr;   // the source when the window replays a finished run
  bool have_snap = false;
  GuiHistory history;
  ViewSettings view;
  Selection selection;
  std::vector<core::Vec3> travel_ref;   // displacement reference (vectors, colour)
  std::uint64_t travel_generation = ~std::uint64_t{0};
  int travel_phase = -1;
  LiveParameters edit;              // what the parameter widgets show and edit
  bool editing = false;             // a parameter widget is active (do not refresh `edit`)
  bool show_help = false;
  bool classroom = false;
  bool view_dirty = true;           // the 3-D view must be redrawn
  int screenshot_index = 0;         // next screenshot_NNNNNN.png
  bool screenshot_requested = false;
  bool recording = false;
  bool record_window = false;       // record the whole window, not the 3-D view alone
  bool was_recording = false;       // recording in the last frame (its end encodes the movie)
  std::string record_dir = "out/gui_frames";
  int record_index = 0;             // next frame_NNNNN.png
  std::uint64_t recorded_serial = 0;
  std::string message;              // last user-facing note (screenshot written, ...)
  double fps = 0.0;                 // frames/s, smoothed
  bool quit = false;
};

}  // namespace qs::app
