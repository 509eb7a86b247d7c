// The 3-D view of the window: the scene built from the newest snapshot with the view settings
// (through app/scene_builder, the same scene the headless frames draw), the camera framing and
// mouse interaction (left drag orbits, right drag pans, the wheel zooms), and picking: a click
// casts the ray through the camera (controls.h) against the drawn spheres, then the cells.
#pragma once

#include <imgui.h>

#include "app/gui/state.h"
#include "app/gui/sim_thread.h"
#include "render/scene.h"

namespace qs::app {

// Colours the view by q with the quantity table's map and the test's default range, as the
// headless frames do (app/view/quantity.h): a fixed physical range where the quantity has one in
// this scenario (the pressure of cyclic torsion +-sigma_v, r_u 0..1), else from the data.
void chooseQuantity(ViewSettings& v, Quantity q, const Scenario& s);

// The scene of g.snap for a view of width x height pixels.
render::Scene buildViewScene(GuiState& g, int width, int height);

// Inverse of projection * view of the camera at the view's aspect ratio (for screenRay).
Eigen::Matrix4d inverseViewProjection(const render::Camera& camera, float aspect);

// Handles the mouse over the view image whose top-left corner is `pos` and size `size`
// (ImGui screen units); the ImGui item just drawn must be that image. Marks the view dirty when
// the camera moves; on a click picks with `scene` (the scene last drawn) and updates the probes.
void handleViewMouse(GuiState& g, SnapshotSource& sim, ImVec2 pos, ImVec2 size,
                     const render::Scene& scene);

// Picks what lies under view pixel (px, py) of a width x height view of `scene`: the nearest
// sphere (its index, and the cell of its centre) or else the cell under the point (on the slice
// when cells are shown as a slice). Exposed for the tests.
Selection pickInScene(const render::Scene& scene, double px, double py, int width, int height);

}  // namespace qs::app
