#include "app/gui/timeline.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>

#include "app/gui/panels.h"

namespace qs::app {

void drawTimeline(GuiState& g, ReplaySource& replay) {
  const Controls c = replay.peekControls();
  const int last = static_cast<int>(replay.count()) - 1;
  int at = static_cast<int>(replay.index());
  ImGui::TextWrapped("%s", replay.dir().c_str());
  char label[96];
  std::snprintf(label, sizeof label, "t = %.4f s  (%d / %d)", replay.time(replay.index()), at + 1, last + 1);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderInt("##timeline", &at, 0, last, label, ImGuiSliderFlags_AlwaysClamp)) replay.seek(at);
  const float bw = (ImGui::GetContentRegionAvail().x - 4.0f * ImGui::GetStyle().ItemSpacing.x) / 5.0f;
  if (ImGui::Button("|<", ImVec2(bw, 0))) replay.seek(0);
  ImGui::SameLine();
  if (ImGui::Button("<", ImVec2(bw, 0))) replay.seek(at - 1);
  ImGui::SameLine();
  if (ImGui::Button(c.playing ? "Pause" : "Play", ImVec2(bw, 0))) replay.withControls(togglePlay);
  ImGui::SameLine();
  if (ImGui::Button(">", ImVec2(bw, 0))) replay.seek(at + 1);
  ImGui::SameLine();
  if (ImGui::Button(">|", ImVec2(bw, 0))) replay.seek(last);
  drawSpeedButtons(replay, c.steps_per_frame, " rec/frame", "records per frame while playing (+/- keys)");
  drawCaptureButtons(g);
  if (!replay.problem().empty()) {
    ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "%s", replay.problem().c_str());
  }
}

void handleTimelineKeys(ReplaySource& replay) {
  const std::ptrdiff_t at = static_cast<std::ptrdiff_t>(replay.index());
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT, true)) {
    replay.withControls([](Controls& c) { c.playing = false; });
    replay.seek(at - 1);
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_HOME)) replay.seek(0);
  if (ImGui::IsKeyPressed(GLFW_KEY_END)) replay.seek(static_cast<std::ptrdiff_t>(replay.count()) - 1);
}

void showRecord(GuiState& g, const ReplaySource& replay) {
  replay.historyUpTo(g.history);
  g.travel_ref = replay.travelReference();
  g.travel_generation = g.snap.generation;
  g.travel_phase = static_cast<int>(g.snap.sim.control.phase);
}

}  // namespace qs::app
