// The window's panels: the control panel on the left (simulation controls, live parameters,
// view settings, log), the plots on the right (seed Fig. 8 time histories and the effective
// stress path), and the inspector of the picked element or cell. Each draws from GuiState and
// sends what the user asks for to its source (source.h: the physics thread or a replay).
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

#include "app/gui/state.h"
#include "app/gui/sim_thread.h"

namespace qs::app {

// Layout of one frame, in screen pixels: the panels and the 3-D view between them.
struct GuiLayout {
  ImVec2 left_pos, left_size;
  ImVec2 right_pos, right_size;
  ImVec2 view_pos, view_size;
};
GuiLayout computeLayout(float status_height, bool classroom);

// The live and the replay controls share these: the speed (- / per_frame unit / +, the
// Controls' steps_per_frame; "flat out" for a live run that steps as fast as it can, a click
// slows it), the screenshot and record-frames buttons.
void drawSpeedButtons(SnapshotSource& sim, int per_frame, const char* unit, const char* tooltip,
                      bool flat_out = false);
void drawCaptureButtons(GuiState& g);
void drawControlPanel(GuiState& g, SnapshotSource& sim, const GuiLayout& layout);
void drawPlotPanel(const GuiState& g, const GuiLayout& layout);
// The classroom preset's controls: Play/Pause, Start again, Help and All controls (leaves the
// preset), large, over the view's top left corner.
void drawClassroomStrip(GuiState& g, SnapshotSource& sim, const GuiLayout& layout);
void drawInspector(const GuiState& g, const GuiLayout& layout);

// Touching contacts of element i in the snapshot's state (pairs closer than r_i + r_j).
int touchingContacts(const core::State& state, const core::Domain& domain, std::size_t i);

}  // namespace qs::app
