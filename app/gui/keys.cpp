#include "app/gui/keys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/gui/timeline.h"
#include "app/gui/view.h"

namespace qs::app {

Quantity nextQuantity(Quantity c) {
  return static_cast<Quantity>((static_cast<int>(c) + 1) % static_cast<int>(quantities().size()));
}

render::CellView nextCellView(render::CellView v) {
  switch (v) {
    case render::CellView::kHidden: return render::CellView::kBoxes;
    case render::CellView::kBoxes: return render::CellView::kSlice;
    case render::CellView::kSlice: return render::CellView::kHidden;
  }
  return render::CellView::kHidden;
}

void handleKeys(GuiState& g, SnapshotSource& sim) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  auto pressed = [](int key, bool repeat = false) { return ImGui::IsKeyPressed(key, repeat); };
  const bool ctrl = io.KeyCtrl;
  if (pressed(GLFW_KEY_F1)) g.show_help = !g.show_help;
  if (pressed(GLFW_KEY_F2)) {
    g.classroom = !g.classroom;
    g.view_dirty = true;
  }
  if (pressed(GLFW_KEY_ESCAPE)) {
    if (g.show_help) {
      g.show_help = false;
    } else {
      g.selection = Selection{};
    }
  }
  if (ctrl) {
    if (pressed(GLFW_KEY_P)) g.screenshot_requested = true;
    if (pressed(GLFW_KEY_R)) g.recording = !g.recording;
    if (pressed(GLFW_KEY_K)) sim.withControls(requestRestartPacked);
    if (pressed(GLFW_KEY_Q)) g.quit = true;
    return;
  }
  if (g.replay) handleTimelineKeys(*g.replay);
  if (pressed(GLFW_KEY_SPACE)) sim.withControls(togglePlay);
  if (pressed(GLFW_KEY_RIGHT, true)) sim.withControls(requestSingleStep);
  if (pressed(GLFW_KEY_EQUAL, true) || pressed(GLFW_KEY_KP_ADD, true)) sim.withControls(speedUp);
  if (pressed(GLFW_KEY_MINUS, true) || pressed(GLFW_KEY_KP_SUBTRACT, true)) {
    sim.withControls(speedDown);
  }
  if (pressed(GLFW_KEY_BACKSPACE)) sim.withControls(requestReset);
  if (pressed(GLFW_KEY_C)) {
    Quantity q = nextQuantity(g.view.color_by);
    while (g.replay && !g.replay->holds(q)) q = nextQuantity(q);  // what the file holds
    chooseQuantity(g.view, q, g.snap.sim.scenario);
    g.view_dirty = true;
  }
  if (pressed(GLFW_KEY_B)) {
    g.view.cells = nextCellView(g.view.cells);
    g.view_dirty = true;
  }
  if (pressed(GLFW_KEY_V)) {
    g.view.vectors = !g.view.vectors;
    g.view_dirty = true;
  }
  if (pressed(GLFW_KEY_F)) {
    g.view.force_network = !g.view.force_network;
    g.view_dirty = true;
  }
  const int presets[4] = {GLFW_KEY_1, GLFW_KEY_2, GLFW_KEY_3, GLFW_KEY_4};
  for (int i = 0; i < 4; ++i) {
    if (pressed(presets[i])) {
      g.view.preset = static_cast<render::ViewPreset>(i);
      g.view.camera_framed = false;
      g.view_dirty = true;
    }
  }
}

}  // namespace qs::app
