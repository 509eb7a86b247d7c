#include "app/view/scene_builder.h"

#include <algorithm>
#include <cmath>

namespace qs::app {

namespace {

Eigen::Vector3f toF(const core::Vec3& v) { return v.cast<float>(); }

bool inside(const core::Vec3& p, const core::Vec3& lo, const core::Vec3& hi) {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

// Value of the cell holding p (NaN outside the grid or without cell values).
double cellValueAt(const Field& f, const core::Vec3& p) {
  if (f.per_cell.empty() || f.n.minCoeff() <= 0) return std::nan("");
  core::Vec3i ijk;
  for (int a = 0; a < 3; ++a) {
    const int c = static_cast<int>(std::floor((p[a] - f.origin[a]) / f.width[a]));
    if (c < 0 || c >= f.n[a]) return std::nan("");
    ijk[a] = c;
  }
  const std::size_t idx = ijk.x() + static_cast<std::size_t>(f.n.x()) * (ijk.y() + f.n.y() * ijk.z());
  return idx < f.per_cell.size() ? f.per_cell[idx] : std::nan("");
}

core::Vec3 displacementOf(const core::State& state, const SceneOptions& o, std::size_t i) {
  core::Vec3 d = state.travel[i];
  if (i < o.travel_ref.size()) d -= o.travel_ref[i];
  return d;
}

void boxEdges(const core::Vec3& lo, const core::Vec3& hi, const render::Color& c,
              std::vector<render::Segment>& out) {
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (int m = 0; m < 4; ++m) {
      core::Vec3 p, q;
      p[a] = q[a] = (m & 1) ? hi[a] : lo[a];
      p[b] = q[b] = (m & 2) ? hi[b] : lo[b];
      p[axis] = lo[axis];
      q[axis] = hi[axis];
      out.push_back({toF(p), toF(q), c});
    }
  }
}

// A rectangle normal to `axis` at `w`, spanning [lo, hi] in the other two axes.
void faceCorners(int axis, double w, const core::Vec3& lo, const core::Vec3& hi,
                 Eigen::Vector3f* corner) {
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  for (int m = 0; m < 4; ++m) {
    core::Vec3 p;
    p[axis] = w;
    p[a] = (m == 1 || m == 2) ? hi[a] : lo[a];
    p[b] = (m >= 2) ? hi[b] : lo[b];
    corner[m] = toF(p);
  }
}

}  // namespace

Field cellField(const core::Model& model, const core::State& state, CellQuantity q, double sigma_v0,
                double u0) {
  Field f;
  const core::FluidModel& fm = model.fluid;
  const core::FluidState& fs = state.fluid;
  const int n = fm.grid.count();
  if (!fm.enabled || n <= 0 || static_cast<int>(fs.pressure.size()) != n ||
      static_cast<int>(fs.pore_volume.size()) != n) {
    return f;
  }
  f.origin = fm.grid.origin;
  f.width = fm.grid.width;
  f.n = fm.grid.n;
  f.per_cell.resize(n);
  for (int c = 0; c < n; ++c) {
    switch (q) {
      case CellQuantity::kPressure: f.per_cell[c] = fs.pressure[c]; break;
      case CellQuantity::kRu:
        f.per_cell[c] = sigma_v0 > 0.0 ? (fs.pressure[c] - u0) / sigma_v0 : 0.0;
        break;
      case CellQuantity::kVoidRatio: f.per_cell[c] = core::cellVoidRatio(fm, fs, c); break;
    }
  }
  switch (q) {
    case CellQuantity::kPressure: f.name = "excess pore pressure"; f.unit = "Pa"; break;
    case CellQuantity::kRu: f.name = "r_u"; f.unit = "-"; break;
    case CellQuantity::kVoidRatio: f.name = "void ratio"; f.unit = "-"; break;
  }
  return f;
}

void specimenBox(const core::Model& model, const core::State& state, core::Vec3& lo,
                 core::Vec3& hi) {
  lo = model.domain.lo;
  hi = model.domain.hi;
  if (state.size() == 0) return;
  double top = -1e300;
  for (std::size_t i = 0; i < state.size(); ++i) top = std::max(top, state.x[i].z() + state.radius[i]);
  if (top > lo.z()) hi.z() = std::min(hi.z(), top);
}

render::Camera boxCamera(const core::Vec3& lo, const core::Vec3& hi, render::ViewPreset view, float aspect) {
  // The colour bar takes the right side of the view: frame the box in the rest, then shift the
  // view right so the box sits left of centre.
  render::Camera cam = render::frameBox(toF(lo), toF(hi), view, aspect * 0.8f);
  render::pan(cam, -0.1f * aspect, 0.0f);
  return cam;
}

render::Camera defaultCamera(const core::Model& model, const core::State& state,
                             render::ViewPreset view, float aspect) {
  core::Vec3 lo, hi;
  specimenBox(model, state, lo, hi);
  return boxCamera(lo, hi, view, aspect);
}

std::vector<float> particleScalar(const core::State& state, const SceneOptions& o,
                                  const Field* field, std::string* name, std::string* unit) {
  std::vector<float> s;
  const std::size_t n = state.size();
  std::string nm, un;
  switch (o.color_by) {
    case ColorBy::kSingle:
    case ColorBy::kType:
      break;
    case ColorBy::kSpeed:
      nm = "speed";
      un = "m/s";
      s.resize(n);
      for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<float>(state.v[i].norm());
      break;
    case ColorBy::kDisplacement:
      nm = "displacement";
      un = "m";
      s.resize(n);
      for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<float>(displacementOf(state, o, i).norm());
      break;
    case ColorBy::kField:
      if (field) {
        nm = field->name;
        un = field->unit;
        s.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
          s[i] = static_cast<float>(i < field->per_particle.size() ? field->per_particle[i]
                                                                   : cellValueAt(*field, state.x[i]));
        }
      }
      break;
  }
  if (name) *name = nm;
  if (unit) *unit = un;
  return s;
}

double normalForce(const core::ContactForce& c) {
  const double len = c.branch.norm();
  return len > 0.0 ? std::max(0.0, -c.force.dot(c.branch) / len) : 0.0;
}

namespace {

// The bands of the force network: width from F / force_scale, so a contact carrying the
// reference force is an eighth of a mean grain wide, the strongest chains (2.5 times and more)
// as wide as the grains drawn at 0.3 of their radius, and the weakest hairlines; a pale neutral colour that stands apart from any
// colour map the grains may carry.
void forceNetwork(const core::State& state, const SceneOptions& o,
                  const std::vector<core::ContactForce>& contacts, std::vector<render::Ribbon>& out) {
  out.clear();
  if (contacts.empty()) return;
  double scale = o.force_scale;
  if (!(scale > 0.0)) {
    double sum = 0.0;
    for (const core::ContactForce& c : contacts) sum += normalForce(c);
    scale = sum / contacts.size();
  }
  double r_mean = 0.0;
  for (double r : state.radius) r_mean += r;
  r_mean /= std::max<std::size_t>(1, state.size());
  out.reserve(contacts.size());
  for (const core::ContactForce& c : contacts) {
    if (c.i >= state.size()) continue;
    const double f = scale > 0.0 ? normalForce(c) / scale : 0.0;
    const double w = std::clamp(f, 0.0, 2.5);
    const core::Vec3 a = state.x[c.i];
    out.push_back({toF(a), toF(a + c.branch), static_cast<float>(std::max(0.02, 0.12 * w) * r_mean),
                   {0.93f, 0.91f, 0.84f, 1.0f}});
  }
}

}  // namespace

void buildScene(const core::Model& model, const core::State& state, const SceneOptions& o,
                const Field* field, render::Scene& scene,
                const std::vector<core::ContactForce>* contacts) {
  const std::size_t n = state.size();
  render::SphereSet& sp = scene.spheres;
  sp = render::SphereSet{};
  sp.single = o.single;

  // Which elements are drawn, and at what radius.
  std::vector<char> in_strip;
  if (o.vectors) {
    in_strip.resize(n);
    for (std::size_t i = 0; i < n; ++i) in_strip[i] = inside(state.x[i], o.strip_lo, o.strip_hi);
  }
  std::string name, unit;
  const std::vector<float> scalar = particleScalar(state, o, field, &name, &unit);

  // The range over every value shown (particles and cells), unless fixed.
  render::ColorScale scale{o.map, o.lo, o.hi};
  if (o.auto_range) {
    std::vector<float> all = scalar;
    if (field && o.color_by == ColorBy::kField && o.cell_view != render::CellView::kHidden) {
      for (double v : field->per_cell) all.push_back(static_cast<float>(v));
    }
    render::autoRange(all, o.map, scale.lo, scale.hi);
  }

  sp.centre.reserve(n);
  sp.radius.reserve(n);
  const bool by_scalar = !scalar.empty();
  sp.mode = o.color_by == ColorBy::kType ? render::ColorMode::kRgb
            : by_scalar                  ? render::ColorMode::kScalar
                                         : render::ColorMode::kSingle;
  sp.scale = scale;
  for (std::size_t i = 0; i < n; ++i) {
    double r = state.radius[i];
    if (o.force_network) r *= o.network_radius_factor;
    if (o.vectors) {
      if (in_strip[i]) {
        r *= o.radius_factor;
      } else if (o.hide_outside_strip) {
        continue;
      }
    }
    sp.centre.push_back(toF(state.x[i]));
    sp.radius.push_back(static_cast<float>(r));
    if (sp.mode == render::ColorMode::kScalar) {
      sp.scalar.push_back(scalar[i]);
    } else if (sp.mode == render::ColorMode::kRgb) {
      const int t = std::clamp(static_cast<int>(state.type[i]), 0, render::kTypeColorCount - 1);
      sp.rgb.push_back(render::kTypeColors[t]);
    }
  }

  // Cells of the field's grid.
  render::CellGrid& cg = scene.cells;
  cg = render::CellGrid{};
  if (field && field->n.minCoeff() > 0) {
    cg.origin = toF(field->origin);
    cg.width = toF(field->width);
    cg.n = field->n;
    cg.value.assign(field->per_cell.begin(), field->per_cell.end());
    cg.scale = scale;
    cg.view = o.color_by == ColorBy::kField ? o.cell_view : render::CellView::kHidden;
    cg.slice_axis = o.slice_axis;
    cg.slice_position = static_cast<float>(o.slice_position);
    cg.alpha = o.cell_alpha;
    cg.outline = o.cell_outline;
  }

  // Box, seam, walls.
  scene.segments.clear();
  scene.quads.clear();
  core::Vec3 lo, hi;
  specimenBox(model, state, lo, hi);
  if (o.show_box) {
    boxEdges(lo, hi, {0.75f, 0.75f, 0.8f, 0.45f}, scene.segments);
    for (int axis = 0; axis < 3; ++axis) {
      if (!model.domain.periodic[axis]) continue;
      // The periodic seam: the two faces that are one, as faint sheets.
      for (int side = 0; side < 2; ++side) {
        render::Quad q;
        faceCorners(axis, side ? hi[axis] : lo[axis], lo, hi, q.corner);
        q.color = {0.45f, 0.75f, 1.0f, 0.07f};
        scene.quads.push_back(q);
      }
    }
  }
  if (o.show_walls) {
    for (const core::Wall& w : model.walls) {
      if (!w.active) continue;
      int axis = -1;
      for (int a = 0; a < 3; ++a)
        if (std::abs(std::abs(w.normal[a]) - 1.0) < 1e-9) axis = a;
      if (axis < 0) continue;  // only axis-aligned walls are drawn
      const double pos = w.pointAt(state.time)[axis];
      if (pos < lo[axis] - 1e-9 || pos > hi[axis] + 1e-9) continue;
      render::Quad q;
      faceCorners(axis, pos, lo, hi, q.corner);
      q.color = {0.85f, 0.85f, 0.9f, 0.12f};
      scene.quads.push_back(q);
    }
  }

  // Displacement vectors from the reference position to now.
  scene.arrows.clear();
  if (o.vectors) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!in_strip[i]) continue;
      core::Vec3 d = displacementOf(state, o, i);
      if (o.project_axis >= 0 && o.project_axis < 3) d[o.project_axis] = 0.0;
      const core::Vec3 to = state.x[i];
      const core::Vec3 from = to - o.vector_scale * d;
      scene.arrows.push_back({toF(from), toF(to), {1.0f, 1.0f, 1.0f, 1.0f}});
    }
  }

  scene.ribbons.clear();
  if (o.force_network && contacts) forceNetwork(state, o, *contacts, scene.ribbons);

  // Overlay.
  render::Overlay& ov = scene.overlay;
  const render::Color text = ov.text_color;
  const int text_scale = ov.text_scale;
  ov = render::Overlay{};
  ov.text_color = text;
  ov.text_scale = text_scale;
  ov.title = o.title;
  ov.time = state.time;
  ov.strip = o.strip;
  if (by_scalar) {
    ov.bar.visible = true;
    ov.bar.name = name;
    ov.bar.unit = unit;
    ov.bar.scale = scale;
    if (unit == "Pa" && std::max(std::abs(scale.lo), std::abs(scale.hi)) >= 1e3) {
      ov.bar.unit = "kPa";  // "20" where it read "2e+04"
      ov.bar.label_scale = 1e-3;
    }
    // Clipped by more than half a percent of the range: round-off and the dashpots' small
    // tensions on a range starting at zero are not marked.
    const double slack = 0.005 * (scale.hi - scale.lo);
    auto mark = [&](float v) {
      if (!std::isfinite(v)) return;
      if (v < scale.lo - slack) ov.bar.below = true;
      if (v > scale.hi + slack) ov.bar.above = true;
    };
    for (float v : scalar) mark(v);
    if (cg.view != render::CellView::kHidden) {
      for (float v : cg.value) mark(v);
    }
  } else if (o.color_by == ColorBy::kType) {
    std::array<bool, render::kTypeColorCount> present{};
    for (std::size_t i = 0; i < n; ++i) {
      present[std::clamp(static_cast<int>(state.type[i]), 0, render::kTypeColorCount - 1)] = true;
    }
    for (int t = 0; t < render::kTypeColorCount; ++t) {
      if (present[t]) ov.legend.push_back({render::kTypeNames[t], render::kTypeColors[t]});
    }
  }
}

}  // namespace qs::app
