#include "app/gui/help.h"

#include <imgui.h>

namespace qs::app {

const KeyHelp kKeyHelp[] = {
    {"Space", "play / pause"},
    {"Right", "single step (pauses); replay: one record on"},
    {"Left  Home  End", "replay: one record back, the first record, the last"},
    {"+  /  -", "speed: more / fewer steps (replay: records) per frame; above the top, flat out"},
    {"Backspace", "reset the scenario to its start (replay: the first record)"},
    {"Ctrl+K", "restart from the packed specimen"},
    {"Ctrl+P", "screenshot of the window (screenshot_000000.png, ...)"},
    {"Ctrl+R", "start / stop recording frames of the 3-D view to a folder"},
    {"C", "colour by the next quantity"},
    {"B", "cells: hidden / boxes / slice"},
    {"V", "displacement vectors on / off"},
    {"F", "contact-force network on / off (bands as wide as the force)"},
    {"1 2 3 4", "view: isometric / along x / along y / along z"},
    {"F2", "classroom preset: large fonts, thick lines, caption"},
    {"F1", "this help"},
    {"Esc", "close help, clear the selection"},
    {"Ctrl+Q", "quit"},
    {"left drag", "orbit the camera"},
    {"right drag", "pan"},
    {"wheel", "zoom"},
    {"left click", "inspect an element or a cell; the cell becomes a plotted probe"},
};
const int kKeyHelpCount = static_cast<int>(sizeof kKeyHelp / sizeof kKeyHelp[0]);

void drawHelp(bool& open) {
  if (!open) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + 0.5f * vp->WorkSize.x,
                                 vp->WorkPos.y + 0.5f * vp->WorkSize.y),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.94f);
  ImGui::Begin("Help (F1)", &open,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("key");
    ImGui::TableSetupColumn("action");
    ImGui::TableHeadersRow();
    for (int i = 0; i < kKeyHelpCount; ++i) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "%s", kKeyHelp[i].keys);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(kKeyHelp[i].action);
    }
    ImGui::EndTable();
  }
  ImGui::Spacing();
  ImGui::TextDisabled("Parameter edits apply between steps and are listed under Log.");
  if (ImGui::Button("Close")) open = false;
  ImGui::End();
}

}  // namespace qs::app
