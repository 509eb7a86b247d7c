#include "app/gui/status.h"

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/gui/replay_source.h"

namespace qs::app {

static std::string withThousands(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  std::string s = buf, out;
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n; ++i) {
    out += s[i];
    const int left = n - 1 - i;
    if (left > 0 && left % 3 == 0 && s[i] != '-') out += ',';
  }
  return out;
}

std::string statusLine(const GuiState& g, bool playing, int steps_per_frame) {
  const Snapshot& s = g.snap;
  const std::size_t n = s.sim.state.size();
  const double contacts = 0.5 * s.row.coordination * static_cast<double>(n);
  const int cells = s.sim.model.fluid.grid.count();
  char pace[48];
  if (steps_per_frame > 0) {
    std::snprintf(pace, sizeof pace, "%d steps/frame", steps_per_frame);
  } else {
    std::snprintf(pace, sizeof pace, "flat out");
  }
  char buf[512];
  if (g.replay) {
    std::snprintf(buf, sizeof buf,
                  "replay   |   t = %.4f s   |   record %zu of %zu   |   %s particles   |   %d cells   |   "
                  "r_u = %.2f   |   %.0f frames/s   |   %s, %d records/frame",
                  s.sim.state.time, g.replay->index() + 1, g.replay->count(),
                  withThousands(static_cast<double>(n)).c_str(), cells, s.row.r_u, g.fps,
                  playing ? "playing" : "paused", steps_per_frame);
    return buf;
  }
  if (g.classroom) {
    // What a class reads from the back of the room; the rest is in the full status line.
    std::snprintf(buf, sizeof buf, "time %.3f s   |   r_u = %.2f   |   %s   |   %s particles",
                  s.sim.state.time, s.row.r_u, playing ? "playing" : "paused",
                  withThousands(static_cast<double>(n)).c_str());
    return buf;
  }
  std::snprintf(buf, sizeof buf,
                "t = %.4f s   |   %s steps/s   |   real time x %.3g   |   %s particles   |   "
                "%s contacts   |   %d cells   |   r_u = %.2f   |   %.0f frames/s   |   %s, %s",
                s.sim.state.time, withThousands(s.steps_per_second).c_str(), s.realtime_factor,
                withThousands(static_cast<double>(n)).c_str(), withThousands(contacts).c_str(),
                cells, s.row.r_u, g.fps, playing ? "playing" : "paused", pace);
  return buf;
}

std::string captionLine(const Snapshot& s) {
  if (!s.error.empty()) return "Stopped: " + s.error;
  const Controller& c = s.sim.control;
  char buf[256];
  switch (c.phase) {
    case Phase::kPacking: {
      // How far the settling has come: the kinetic energy per element against the threshold
      // that ends it, and the time left before packing.max_time ends it regardless.
      const Scenario& sc = s.sim.scenario;
      const double n = std::max<double>(1.0, static_cast<double>(s.sim.state.size()));
      const double ke = s.row.kinetic_energy / n;
      std::snprintf(buf, sizeof buf,
                    "Packing: the grains settle through the water under gravity (motion %.2g x "
                    "the settled level; at most %.2f s more)",
                    sc.packing_ke_threshold > 0.0 ? ke / sc.packing_ke_threshold : 0.0,
                    std::max(0.0, sc.packing_max_time - s.sim.state.time));
      return buf;
    }
    case Phase::kConsolidating:
      switch (s.sim.scenario.procedure) {
        case Procedure::kCyclicTorsion:
          return "Consolidating: confining pressure and vertical stress applied, drained";
        case Procedure::kConsolidation:
          return "Seating: the loading plate rests on the sand, the water drains through the top";
        case Procedure::kSeepage:
          return "Resting: the packed sand under its own weight, before the water flows up";
        default:
          return "Resting: the packed sand under its own weight, before the injection";
      }
    case Phase::kLoading:
      if (s.sim.scenario.procedure == Procedure::kSeepage) {
        std::snprintf(buf, sizeof buf,
                      "Upward seepage: the base's water pressure rises; at i = i_c the sand "
                      "floats (quicksand): i/i_c = %.2f",
                      s.row.critical_gradient > 0.0 ? s.row.gradient / s.row.critical_gradient : 0.0);
        return buf;
      }
      if (s.sim.scenario.procedure == Procedure::kConsolidation) {
        std::snprintf(buf, sizeof buf,
                      "Consolidation: the step load squeezes the water out through the top "
                      "(settlement %.3f mm, mean u = %.0f Pa)",
                      s.row.settlement * 1e3, s.row.u_mean);
        return buf;
      }
      if (c.liquefied) {
        std::snprintf(buf, sizeof buf,
                      "LIQUEFIED: the pore water carries the load, the grains float apart "
                      "(r_u = %.2f)",
                      s.row.r_u);
      } else {
        std::snprintf(buf, sizeof buf,
                      "Undrained cyclic shear: the grains try to compact, the pore pressure "
                      "rises (r_u = %.2f)",
                      s.row.r_u);
      }
      return buf;
    case Phase::kInjecting:
      return "Sand boiling: water injected below pushes up through the sand and lifts it";
    case Phase::kDone:
      std::snprintf(buf, sizeof buf, "Done: the scenario has reached its end (r_u = %.2f)",
                    s.row.r_u);
      return buf;
  }
  return s.caption;
}

float drawStatusBar(const GuiState& g, bool playing, int steps_per_frame) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float h = ImGui::GetFrameHeight() + 2.0f * ImGui::GetStyle().WindowPadding.y;
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x, vp->WorkPos.y + vp->WorkSize.y - h));
  ImGui::SetNextWindowSize(ImVec2(vp->WorkSize.x, h));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(statusLine(g, playing, steps_per_frame).c_str());
  if (!g.message.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.55f, 0.85f, 1.0f, 1.0f), "   %s", g.message.c_str());
  }
  ImGui::End();
  return h;
}

// Lines of `text` at most `wrap` pixels wide, broken at spaces only (ImGui's own wrapping also
// breaks after a full stop, which splits numbers such as "0.05").
std::vector<std::string> wrapAtSpaces(ImFont* font, float size, float wrap, const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i <= text.size()) {
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    const std::string word = text.substr(i, j - i);
    const std::string trial = line.empty() ? word : line + " " + word;
    if (!line.empty() && font->CalcTextSizeA(size, FLT_MAX, 0.0f, trial.c_str()).x > wrap) {
      lines.push_back(line);
      line = word;
    } else {
      line = trial;
    }
    i = j + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void drawCaption(const GuiState& g, float x0, float x1, float y_bottom) {
  const std::string text = captionLine(g.snap);
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  ImFont* font = ImGui::GetFont();
  const float size = ImGui::GetFontSize() * (g.classroom ? 1.3f : 1.1f);
  const float wrap = std::max(50.0f, x1 - x0 - 40.0f);
  const std::vector<std::string> lines = wrapAtSpaces(font, size, wrap, text);
  float width = 0.0f;
  for (const std::string& l : lines) width = std::max(width, font->CalcTextSizeA(size, FLT_MAX, 0.0f, l.c_str()).x);
  const float line_h = size * 1.15f;
  const float height = line_h * static_cast<float>(lines.size());
  const float x = std::max(x0 + 20.0f, 0.5f * (x0 + x1 - width));
  const float y = y_bottom - height;
  const ImU32 col = g.snap.sim.control.liquefied || !g.snap.error.empty()
                        ? IM_COL32(255, 120, 90, 255)
                        : IM_COL32(255, 255, 255, 255);
  dl->AddRectFilled(ImVec2(x - 10.0f, y - 4.0f), ImVec2(x + width + 10.0f, y + height + 4.0f),
                    IM_COL32(0, 0, 0, 170), 6.0f);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    dl->AddText(font, size, ImVec2(x, y + line_h * static_cast<float>(k)), col, lines[k].c_str());
  }
}

}  // namespace qs::app
