#include "app/gui/view.h"

#include <algorithm>
#include <cmath>

#include "app/gui/controls.h"
#include "app/view/picking.h"
#include "app/view/quantity.h"
#include "app/view/scene_builder.h"

namespace qs::app {

// The pore-water quantities of the snapshot's cells as a Field for the scene builder: excess
// pore pressure (Pa), r_u (u over the vertical effective stress when the test began, -) or void
// ratio (-), per cell of the pore-water grid (spheres take their centre's cell).
void chooseQuantity(ViewSettings& v, Quantity q, const Scenario& s) {
  const QuantityInfo& info = quantityInfo(q);
  v.color_by = q;
  v.map = info.map;
  double lo = 0.0, hi = 0.0;
  v.auto_range = !defaultRange(info, s, lo, hi);
  if (!v.auto_range) {
    v.range_lo = static_cast<float>(lo);
    v.range_hi = static_cast<float>(hi);
  }
}

render::Scene buildViewScene(GuiState& g, int width, int height) {
  const Simulation& sim = g.snap.sim;
  // A new scenario (or the first) starts in its quantity's default range.
  if (g.view.range_generation != g.snap.generation) {
    chooseQuantity(g.view, g.view.color_by, sim.scenario);
    g.view.range_generation = g.snap.generation;
  }
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(1, height));
  if (!g.view.camera_framed) {
    g.view.camera = defaultCamera(sim.model, sim.state, g.view.preset, aspect);
    g.view.camera_framed = true;
  }
  // The displacement reference: the first state of this build of the simulation and phase.
  const int phase = static_cast<int>(sim.control.phase);
  if (g.travel_generation != g.snap.generation || g.travel_phase != phase ||
      g.travel_ref.size() != sim.state.size()) {
    g.travel_ref = sim.state.travel;
    g.travel_generation = g.snap.generation;
    g.travel_phase = phase;
  }
  SceneOptions o;
  const ViewSettings& v = g.view;
  o.map = v.map;
  o.auto_range = v.auto_range;
  o.lo = v.range_lo;
  o.hi = v.range_hi;
  o.view = v.preset;
  o.travel_ref = g.travel_ref;
  // The cells carry the quantity's field (the pressure's for a grain quantity: the cell view
  // shows it).
  const QuantityInfo& q = quantityInfo(v.color_by);
  Field field = cellField(sim.model, sim.state, q.cell, sim.control.sigma_v0, sim.control.u0);
  if (q.per_grain) {
    Field grains = grainStressField(sim.model, sim.state, g.snap.contacts, g.snap.row.void_ratio);
    field.name = grains.name;
    field.unit = grains.unit;
    field.per_particle = std::move(grains.per_particle);
  }
  o.color_by = q.color_by;
  o.force_network = v.force_network;
  o.force_scale = referenceContactForce(sim.scenario, sim.state);
  o.cell_view = v.cells;
  o.slice_axis = v.slice_axis;
  {
    const core::CellGrid& grid = sim.model.fluid.grid;
    const int a = v.slice_axis;
    o.slice_position = grid.origin[a] + v.slice_fraction * grid.width[a] * grid.n[a];
  }
  o.cell_outline = v.cells != render::CellView::kHidden;
  o.vectors = v.vectors;
  if (o.vectors) {
    sectionBox(sim, o.strip_lo, o.strip_hi);
    o.project_axis = 1;  // onto the x-z plane, as seed Fig. 11 shows them
    o.vector_scale = 1.0;
  }
  render::Scene scene;
  scene.overlay.text_scale = g.classroom ? 2 : 0;
  buildScene(sim.model, sim.state, o, &field, scene, &g.snap.contacts);
  scene.camera = g.view.camera;
  scene.overlay.title.clear();  // the window's caption says what is happening
  scene.overlay.time = sim.state.time;
  return scene;
}

Eigen::Matrix4d inverseViewProjection(const render::Camera& camera, float aspect) {
  // Near and far do not change which points a pixel's ray passes through; any pair will do.
  const float near = 0.01f * camera.distance, far = 100.0f * camera.distance;
  const Eigen::Matrix4f vp = render::perspectiveMatrix(camera.fov_y, aspect, near, far) *
                             render::viewMatrix(camera);
  return vp.cast<double>().inverse();
}

Selection pickInScene(const render::Scene& scene, double px, double py, int width, int height) {
  Selection sel;
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(1, height));
  const Ray ray = screenRay(inverseViewProjection(scene.camera, aspect), px, py, width, height);
  core::CellGrid grid;  // the scene's cells (the pore-water grid, in the scene's floats)
  grid.origin = scene.cells.origin.cast<double>();
  grid.width = scene.cells.width.cast<double>();
  grid.n = scene.cells.n;
  std::vector<core::Vec3> centre(scene.spheres.size());
  std::vector<double> radius(scene.spheres.size());
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    centre[i] = scene.spheres.centre[i].cast<double>();
    radius[i] = scene.spheres.radius[i];
  }
  std::optional<core::Vec3i> cell;
  if (const auto hit = pickSphere(ray, centre, radius)) {
    sel.element = hit->index;
    cell = cellAt(grid, centre[hit->index]);
  } else if (scene.cells.view == render::CellView::kSlice) {
    cell = pickSliceCell(ray, grid, scene.cells.slice_axis, scene.cells.slice_position);
  } else {
    cell = pickCell(ray, grid);
  }
  if (cell && grid.n.minCoeff() > 0) sel.cell = Cell{cell->x() + 1, cell->y() + 1, cell->z() + 1};
  return sel;
}

void handleViewMouse(GuiState& g, SnapshotSource& sim, ImVec2 pos, ImVec2 size,
                     const render::Scene& scene) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  render::Camera& cam = g.view.camera;
  if (hovered && io.MouseWheel != 0.0f) {
    render::zoom(cam, std::pow(0.88f, io.MouseWheel));
    g.view_dirty = true;
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 3.0f)) {
    render::orbit(cam, -0.008f * io.MouseDelta.x, 0.008f * io.MouseDelta.y);
    g.view_dirty = true;
  }
  if (hovered && ImGui::IsMouseDragging(ImGuiMouseButton_Right, 3.0f)) {
    render::pan(cam, -io.MouseDelta.x / size.y, io.MouseDelta.y / size.y);
    g.view_dirty = true;
  }
  // A click (a release without a drag) picks.
  if (hovered && ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
    const ImVec2 drag = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f);
    if (std::abs(drag.x) + std::abs(drag.y) < 3.0f) {
      const double sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
      const int w = static_cast<int>(size.x * sx), h = static_cast<int>(size.y * sy);
      const Selection sel = pickInScene(scene, (io.MousePos.x - pos.x) * sx,
                                        (io.MousePos.y - pos.y) * sy, w, h);
      g.selection = sel;
      // The scene may draw a subset (the strip): map the sphere to its element by position.
      const core::State& st = g.snap.sim.state;
      if (sel.element && scene.spheres.size() != st.size() && *sel.element < scene.spheres.size()) {
        const core::Vec3 c = scene.spheres.centre[*sel.element].cast<double>();
        std::size_t best = 0;
        double best_d = 1e300;
        for (std::size_t i = 0; i < st.size(); ++i) {
          const double d = (st.x[i] - c).squaredNorm();
          if (d < best_d) {
            best_d = d;
            best = i;
          }
        }
        g.selection.element = best;
      }
      std::vector<Cell> probes = g.snap.sim.scenario.probes;
      if (sel.cell) {
        const Cell c = *sel.cell;
        const bool known = std::any_of(probes.begin(), probes.end(), [&](const Cell& p) {
          return p.j == c.j && p.k == c.k && p.l == c.l;
        });
        if (!known) probes.push_back(c);
      }
      sim.setProbes(probes);
    }
  }
}

}  // namespace qs::app
