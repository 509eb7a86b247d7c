#include "app/gui/panels.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/plot.h"
#include "app/gui/timeline.h"
#include "app/gui/view.h"
#include "app/io/scenario_file.h"
#include "app/view/plots.h"
#include "core/domain.h"

namespace qs::app {

// The panels draw no background of their own: the window is cleared to the panel colour first
// (a clear costs llvmpipe a fraction of blending the same pixels).
static constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

GuiLayout computeLayout(float status_height, bool classroom) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float w = vp->WorkSize.x;
  const float h = vp->WorkSize.y - status_height;
  const float fs = ImGui::GetFontSize();
  GuiLayout l;
  // Classroom: no control panel (a strip of large Play, Reset and Help buttons over the view
  // instead; F2 brings the panel back), the view and four large plots share the screen.
  const float left_w = classroom ? 0.0f : std::clamp(0.22f * w, 18.0f * fs, 32.0f * fs);
  const float right_w = classroom ? 0.38f * w : std::clamp(0.32f * w, 22.0f * fs, 48.0f * fs);
  l.left_pos = vp->WorkPos;
  l.left_size = ImVec2(left_w, h);
  l.right_pos = ImVec2(vp->WorkPos.x + w - right_w, vp->WorkPos.y);
  l.right_size = ImVec2(right_w, h);
  l.view_pos = ImVec2(vp->WorkPos.x + left_w, vp->WorkPos.y);
  l.view_size = ImVec2(std::max(16.0f, w - left_w - right_w), std::max(16.0f, h));
  return l;
}

int touchingContacts(const core::State& state, const core::Domain& domain, std::size_t i) {
  const core::ContactList& c = state.contacts;
  if (c.offset.size() != state.size() + 1) return 0;
  int n = 0;
  auto touching = [&](std::size_t a, std::size_t b) {
    const core::Vec3 d = core::minimumImage(domain, state.x[b] - state.x[a]);
    return d.norm() < state.radius[a] + state.radius[b];
  };
  for (std::uint32_t p = c.offset[i]; p < c.offset[i + 1]; ++p) n += touching(i, c.partner[p]);
  // Pairs (j, i) with j < i sit in row j.
  for (std::size_t j = 0; j < i; ++j) {
    const auto b = c.partner.begin() + c.offset[j];
    const auto e = c.partner.begin() + c.offset[j + 1];
    if (std::binary_search(b, e, static_cast<std::uint32_t>(i))) n += touching(j, i);
  }
  return n;
}

// ---- left panel ---------------------------------------------------------------------------------

// A slider over a live parameter shown in its display unit (live.h's table); queues an edit when
// the user lets go of it (so a drag is one logged edit, not hundreds).
static void paramSlider(GuiState& g, SnapshotSource& sim, const LiveParameter& row, double scenario) {
  double value = row.get(g.edit);
  float v = static_cast<float>(value * row.display_scale);
  const std::string label = std::string(row.label) + " (" + row.display_unit + ")";
  const bool log = row.widget == LiveParameter::Widget::kLogSlider;
  ImGui::SliderFloat(label.c_str(), &v, static_cast<float>(row.slider_lo(scenario)),
                     static_cast<float>(row.slider_hi(scenario)), log ? "%.3g" : "%.4g",
                     log ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
  if (ImGui::IsItemActive()) g.editing = true;
  value = v / row.display_scale;
  row.set(g.edit, value);
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    const ParamEdit e{row.key, value};
    sim.withControls([&](Controls& c) { queueEdit(c, e); });
  }
}

void drawSpeedButtons(SnapshotSource& sim, int per_frame, const char* unit, const char* tooltip,
                      bool flat_out) {
  const float bw = (ImGui::GetContentRegionAvail().x - 2.0f * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  if (ImGui::Button(" - ", ImVec2(bw, 0))) sim.withControls(speedDown);
  ImGui::SameLine();
  const std::string label = flat_out ? std::string("flat out") : std::to_string(per_frame) + unit;
  if (ImGui::Button(label.c_str(), ImVec2(bw, 0)) && flat_out) {
    sim.withControls([](Controls& cc) { cc.flat_out = false; });
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tooltip);
  ImGui::SameLine();
  if (ImGui::Button(" + ", ImVec2(bw, 0))) sim.withControls(speedUp);
}

void drawCaptureButtons(GuiState& g) {
  const float bw = (ImGui::GetContentRegionAvail().x - 2.0f * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  if (ImGui::Button("Screenshot", ImVec2(1.5f * bw, 0))) g.screenshot_requested = true;
  ImGui::SameLine();
  if (ImGui::Button(g.recording ? "Stop recording" : "Record frames", ImVec2(-1.0f, 0))) {
    g.recording = !g.recording;
  }
  ImGui::Checkbox("record the whole window", &g.record_window);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("frames of the whole window (else the 3-D view); when recording ends they\n"
                      "become a movie beside the folder if ffmpeg is installed");
  }
  if (g.recording) {
    ImGui::TextColored(ImVec4(1.0f, 0.35f, 0.3f, 1.0f), "REC %s/frame_%05d.png",
                       g.record_dir.c_str(), g.record_index);
  }
}

static void simulationSection(GuiState& g, SnapshotSource& sim, const Controls& c) {
  const Snapshot& s = g.snap;
  ImGui::Text("Scenario");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::BeginCombo("##scenario", s.scenario_name.c_str())) {
    for (const std::string& name : builtinScenarios()) {
      if (ImGui::Selectable(name.c_str(), name == s.scenario_name)) {
        sim.withControls([&](Controls& cc) { requestScenario(cc, name); });
        g.message = "loading " + name + " ...";
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", builtinDescription(name).c_str());
    }
    ImGui::EndCombo();
  }
  const float bw = (ImGui::GetContentRegionAvail().x - 2.0f * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  if (ImGui::Button(c.playing ? "Pause" : "Play", ImVec2(bw, 0))) {
    sim.withControls(togglePlay);
  }
  ImGui::SameLine();
  if (ImGui::Button("Step", ImVec2(bw, 0))) sim.withControls(requestSingleStep);
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(bw, 0))) sim.withControls(requestReset);
  drawSpeedButtons(sim, c.steps_per_frame, "/frame",
                   "flat out: as fast as a headless run (click or - to slow it to steps per frame); "
                   "+/- keys",
                   c.flat_out);
  if (ImGui::Button("Restart from packed specimen", ImVec2(-1.0f, 0))) {
    sim.withControls(requestRestartPacked);
  }
  drawCaptureButtons(g);
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", s.sim.scenario.description.c_str());
  ImGui::PopStyleColor();
}

static void parameterSection(GuiState& g, SnapshotSource& sim) {
  const Scenario& sc = g.snap.sim.scenario;
  LiveParameters& p = g.edit;
  const bool boiling = sc.procedure == Procedure::kSandBoiling;
  ImGui::PushItemWidth(-10.0f * ImGui::GetFontSize());
  for (const LiveParameter& row : liveParameters()) {
    if ((row.cyclic_only && boiling) || (row.boiling_only && !boiling)) continue;
    using W = LiveParameter::Widget;
    if (row.widget == W::kSlider || row.widget == W::kLogSlider) {
      paramSlider(g, sim, row, row.from_scenario(sc));
    } else if (row.widget == W::kSwitch) {
      bool on = row.get(p) != 0.0;
      if (ImGui::Checkbox(row.label, &on)) {
        row.set(p, on ? 1.0 : 0.0);
        const ParamEdit e{row.key, on ? 1.0 : 0.0};
        sim.withControls([&](Controls& c) { queueEdit(c, e); });
      }
    }
  }
  if (boiling) {
    // The three cell indices side by side, edited together.
    const LiveParameter* rows[3] = {findLiveParameter("boiling.injection_j"),
                                    findLiveParameter("boiling.injection_k"),
                                    findLiveParameter("boiling.injection_l")};
    int cell[3];
    for (int a = 0; a < 3; ++a) cell[a] = static_cast<int>(rows[a]->get(p));
    ImGui::InputInt3("injection cell (j,k,l)", cell);
    if (ImGui::IsItemActive()) g.editing = true;
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      for (int a = 0; a < 3; ++a) {
        const ParamEdit e{rows[a]->key, static_cast<double>(cell[a])};
        sim.withControls([&](Controls& c) { queueEdit(c, e); });
      }
    }
    for (int a = 0; a < 3; ++a) rows[a]->set(p, cell[a]);
  }
  ImGui::PopItemWidth();
}

static void viewSection(GuiState& g) {
  ViewSettings& v = g.view;
  bool changed = false;
  ImGui::PushItemWidth(-7.0f * ImGui::GetFontSize());
  if (ImGui::BeginCombo("colour by", quantityInfo(v.color_by).label)) {
    for (const QuantityInfo& q : quantities()) {
      // A replay offers only what its file holds.
      const bool held = !g.replay || g.replay->holds(q.quantity);
      if (ImGui::Selectable(q.label, q.quantity == v.color_by,
                            held ? ImGuiSelectableFlags_None : ImGuiSelectableFlags_Disabled)) {
        chooseQuantity(v, q.quantity, g.snap.sim.scenario);
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::BeginCombo("colour map", render::colorMapName(v.map))) {
    for (int i = 0; i < render::kColorMapCount; ++i) {
      const auto m = static_cast<render::ColorMap>(i);
      if (ImGui::Selectable(render::colorMapName(m), m == v.map)) {
        v.map = m;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  changed |= ImGui::Checkbox("automatic range", &v.auto_range);
  if (!v.auto_range) {
    changed |= ImGui::InputFloat("from", &v.range_lo, 0.0f, 0.0f, "%.4g");
    changed |= ImGui::InputFloat("to", &v.range_hi, 0.0f, 0.0f, "%.4g");
  }
  int cells = static_cast<int>(v.cells);
  ImGui::Text("cells");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("hidden", &cells, static_cast<int>(render::CellView::kHidden));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("boxes", &cells, static_cast<int>(render::CellView::kBoxes));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("slice", &cells, static_cast<int>(render::CellView::kSlice));
  v.cells = static_cast<render::CellView>(cells);
  if (v.cells == render::CellView::kSlice) {
    const char* axes[3] = {"x", "y", "z"};
    changed |= ImGui::Combo("slice normal", &v.slice_axis, axes, 3);
    changed |= ImGui::SliderFloat("slice position", &v.slice_fraction, 0.0f, 1.0f, "%.2f");
  }
  changed |= ImGui::Checkbox("displacement vectors (strip)", &v.vectors);
  changed |= ImGui::Checkbox("contact-force network", &v.force_network);
  ImGui::PopItemWidth();
  const char* presets[4] = {"iso", "x", "y", "z"};
  ImGui::Text("view");
  for (int i = 0; i < 4; ++i) {
    ImGui::SameLine();
    if (ImGui::Button(presets[i])) {
      v.preset = static_cast<render::ViewPreset>(i);
      v.camera_framed = false;
      changed = true;
    }
  }
  if (ImGui::Checkbox("classroom preset (F2)", &g.classroom)) changed = true;
  if (changed) g.view_dirty = true;
}

static void logSection(const GuiState& g) {
  ImGui::BeginChild("##log", ImVec2(0, 0), true);
  for (const std::string& line : g.snap.sim.log) ImGui::TextWrapped("%s", line.c_str());
  for (const std::string& line : g.snap.edit_log) {
    ImGui::TextColored(ImVec4(0.6f, 0.9f, 0.6f, 1.0f), "%s", line.c_str());
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

void drawControlPanel(GuiState& g, SnapshotSource& sim, const GuiLayout& layout) {
  const Controls c = sim.peekControls();
  ImGui::SetNextWindowPos(layout.left_pos);
  ImGui::SetNextWindowSize(layout.left_size);
  ImGui::Begin("quicksand", nullptr, kPanelFlags);
  g.editing = false;
  if (g.replay) {
    if (ImGui::CollapsingHeader("Replay", ImGuiTreeNodeFlags_DefaultOpen)) drawTimeline(g, *g.replay);
  } else {
    if (ImGui::CollapsingHeader("Simulation", ImGuiTreeNodeFlags_DefaultOpen)) {
      simulationSection(g, sim, c);
    }
    if (ImGui::CollapsingHeader("Live parameters", ImGuiTreeNodeFlags_DefaultOpen)) {
      parameterSection(g, sim);
    }
  }
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) viewSection(g);
  if (ImGui::CollapsingHeader("Log", ImGuiTreeNodeFlags_DefaultOpen)) logSection(g);
  ImGui::End();
}

// ---- right panel: plots -------------------------------------------------------------------------

// The curve colours of the film's plots (app/view/plots.h), from the first after its white.
static ImU32 seriesColor(std::size_t i) {
  const render::Color c = plotColor(static_cast<int>(i) + 1);
  return IM_COL32(static_cast<int>(255.0f * c.r + 0.5f), static_cast<int>(255.0f * c.g + 0.5f),
                  static_cast<int>(255.0f * c.b + 0.5f), 255);
}

void drawPlotPanel(const GuiState& g, const GuiLayout& layout) {
  ImGui::SetNextWindowPos(layout.right_pos);
  ImGui::SetNextWindowSize(layout.right_size);
  ImGui::Begin("Plots", nullptr, kPanelFlags);
  const GuiHistory& h = g.history;
  const float lw = g.classroom ? 4.0f : 2.0f;
  const int n_plots = g.classroom ? 4 : 5;
  const float avail = ImGui::GetContentRegionAvail().y;
  const float ph = avail / n_plots - ImGui::GetStyle().ItemSpacing.y;
  const ImVec2 size(ImGui::GetContentRegionAvail().x, ph);
  const ImU32 white = IM_COL32(235, 235, 235, 255);
  const bool replay = g.replay != nullptr;  // a dot marks the record's time on every plot

  std::vector<PlotSeries> u_series, e_series;
  u_series.push_back({"mean", white, &h.time, &h.u_mean});
  e_series.push_back({"specimen", white, &h.time, &h.void_ratio});
  for (std::size_t i = 0; i < h.probe_names.size(); ++i) {
    u_series.push_back({"cell " + h.probe_names[i], seriesColor(i), &h.time, &h.probe_u[i]});
    e_series.push_back({"cell " + h.probe_names[i], seriesColor(i), &h.time, &h.probe_e[i]});
  }

  // The classroom's four plots of seed Fig. 8 in plain words (the stress path, a researcher's
  // plot, is left out there); a replay marks the record's time on each.
  const bool plain = g.classroom;
  PlotSpec d{plain ? "(a) the push: how far the top plate moves" : "(a) input displacement", "time (s)",
             plain ? "mm" : "shear displacement (mm)"};
  d.y_scale = 1e3;
  d.zero_line = true;
  d.mark_last = replay;
  d.line_width = lw;
  drawPlot(d, {{"loading plate", seriesColor(0), &h.time, &h.shear_displacement}}, size);
  PlotSpec u{plain ? "(b) water pressure in the pores" : "(b) excess pore pressure", "time (s)",
             plain ? "kPa" : "u (kPa)"};
  u.y_scale = 1e-3;
  u.zero_line = true;
  u.mark_last = replay;
  u.line_width = lw;
  drawPlot(u, u_series, size);
  PlotSpec e{plain ? "(c) how loose the sand is: void ratio" : "(c) void ratio", "time (s)", "e (-)"};
  e.mark_last = replay;
  e.line_width = lw;
  drawPlot(e, e_series, size);
  PlotSpec t{plain ? "(d) how hard the sand resists the push" : "(d) shear stress at the base", "time (s)",
             plain ? "kPa" : "tau (kPa)"};
  t.y_scale = 1e-3;
  t.zero_line = true;
  t.mark_last = replay;
  t.line_width = lw;
  drawPlot(t, {{"base plate", seriesColor(1), &h.time, &h.shear_stress_base}}, size);
  if (!plain) {
    PlotSpec sp{"effective stress path", "mean effective stress p' (kPa)", "tau (kPa)"};
    sp.x_scale = 1e-3;
    sp.y_scale = 1e-3;
    sp.zero_line = true;
    sp.x_from_zero = true;
    sp.mark_last = true;
    sp.line_width = lw;
    drawPlot(sp, {{"tau vs p'", seriesColor(2), &h.p_eff, &h.shear_stress_base}}, size);
  }
  ImGui::End();
}

void drawClassroomStrip(GuiState& g, SnapshotSource& sim, const GuiLayout& layout) {
  const Controls c = sim.peekControls();
  const float fs = ImGui::GetFontSize();
  // Top left under the time line (the colour bar takes the top right).
  ImGui::SetNextWindowPos(ImVec2(layout.view_pos.x + 0.5f * fs, layout.view_pos.y + 2.6f * fs));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("##classroom", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoFocusOnAppearing);
  if (ImGui::Button(c.playing ? "Pause" : "Play")) sim.withControls(togglePlay);
  ImGui::SameLine();
  if (ImGui::Button("Start again")) sim.withControls(requestReset);
  ImGui::SameLine();
  if (ImGui::Button("Help")) g.show_help = !g.show_help;
  ImGui::SameLine();
  if (ImGui::Button("All controls")) {
    g.classroom = false;
    g.view_dirty = true;
  }
  ImGui::End();
}

// ---- inspector ----------------------------------------------------------------------------------

void drawInspector(const GuiState& g, const GuiLayout& layout) {
  const Selection& sel = g.selection;
  if (!sel.element && !sel.cell) return;
  const Snapshot& s = g.snap;
  const float fs = ImGui::GetFontSize();
  // Top left of the view, under the renderer's time line (the caption takes the bottom).
  // In the classroom preset under its strip of buttons.
  const float below = g.classroom ? 6.0f * fs : 2.5f * fs;
  ImGui::SetNextWindowPos(ImVec2(layout.view_pos.x + 0.5f * fs, layout.view_pos.y + below),
                          ImGuiCond_Always, ImVec2(0.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Inspect", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoFocusOnAppearing);
  if (sel.element && *sel.element < s.sim.state.size()) {
    const std::size_t i = *sel.element;
    const core::State& st = s.sim.state;
    static const char* kTypes[5] = {"interior", "base plate (1)", "loading plate (2)",
                                    "side, low y (3)", "side, high y (4)"};
    const int type = static_cast<int>(st.type[i]);
    ImGui::Text("element %zu: %s", i, type >= 0 && type < 5 ? kTypes[type] : "?");
    ImGui::Text("radius %.3f mm   contacts %d", st.radius[i] * 1e3,
                touchingContacts(st, s.sim.model.domain, i));
    ImGui::Text("x = (%.2f, %.2f, %.2f) mm", st.x[i].x() * 1e3, st.x[i].y() * 1e3,
                st.x[i].z() * 1e3);
    if (g.replay) {
      // A replay keeps positions and travel, not velocities and forces.
      const core::Vec3 d = st.travel[i] - g.replay->travelReference()[i];
      ImGui::Text("displacement = (%.3g, %.3g, %.3g) mm", d.x() * 1e3, d.y() * 1e3, d.z() * 1e3);
    } else {
      ImGui::Text("v = (%.3g, %.3g, %.3g) m/s", st.v[i].x(), st.v[i].y(), st.v[i].z());
      ImGui::Text("|F| = %.3g N", st.force[i].norm());
    }
  }
  if (sel.cell) {
    const Cell& c = *sel.cell;
    // From the snapshot's own state, so a cell picked while paused reads at once.
    double u = 0.0, e = 0.0;
    ImGui::Text("cell (%d,%d,%d)  (plotted as a probe)", c.j, c.k, c.l);
    if (cellValues(s.sim, c.j, c.k, c.l, u, e)) {
      ImGui::Text("excess pore pressure u = %.3f kPa", u * 1e-3);
      ImGui::Text("void ratio e = %.4f", e);
    } else {
      ImGui::TextDisabled("outside the pore-water grid");
    }
  }
  ImGui::TextDisabled("Esc clears");
  ImGui::End();
}

}  // namespace qs::app
