// The scene builder on the CPU: quantities per particle, cell lookup of a per-cell field, the
// colour range, reduced radii and vectors in a strip, walls and seam, the type legend.
#include <gtest/gtest.h>

#include "app/view/quantity.h"
#include "app/view/scene_builder.h"
#include "core/particles.h"

namespace qs::app {
namespace {

struct Fixture {
  core::Model model;
  core::State state;
  Fixture() {
    model.domain.lo = core::Vec3(0, 0, 0);
    model.domain.hi = core::Vec3(0.04, 0.02, 0.1);
    model.domain.periodic = {true, false, false};
    core::Wall base;
    base.point = core::Vec3(0, 0, 0);
    base.normal = core::Vec3::UnitZ();
    model.walls.push_back(base);
    core::addParticle(state, core::Vec3(0.005, 0.01, 0.005), 0.002, 2650.0,
                      core::ElementType::kBasePlate);
    core::addParticle(state, core::Vec3(0.015, 0.01, 0.015), 0.002, 2650.0);
    core::addParticle(state, core::Vec3(0.025, 0.01, 0.025), 0.003, 2650.0,
                      core::ElementType::kLoadingPlate);
    core::prepareState(state, model.walls.size());
    state.v[1] = core::Vec3(3.0, 4.0, 0.0);  // speed 5
    state.travel[2] = core::Vec3(0.0, 0.0, 0.002);
    state.time = 0.25;
  }
};

TEST(SceneBuilder, SpeedAndAutoRange) {
  Fixture f;
  SceneOptions o;
  o.color_by = ColorBy::kSpeed;
  render::Scene s;
  buildScene(f.model, f.state, o, nullptr, s);
  ASSERT_EQ(s.spheres.size(), 3u);
  EXPECT_EQ(s.spheres.mode, render::ColorMode::kScalar);
  EXPECT_FLOAT_EQ(s.spheres.scalar[0], 0.0f);
  EXPECT_FLOAT_EQ(s.spheres.scalar[1], 5.0f);
  EXPECT_DOUBLE_EQ(s.spheres.scale.lo, 0.0);
  EXPECT_DOUBLE_EQ(s.spheres.scale.hi, 5.0);
  EXPECT_FLOAT_EQ(s.spheres.radius[2], 0.003f);
  EXPECT_TRUE(s.overlay.bar.visible);
  EXPECT_EQ(s.overlay.bar.name, "speed");
  EXPECT_EQ(s.overlay.bar.unit, "m/s");
  EXPECT_DOUBLE_EQ(s.overlay.time, 0.25);
}

TEST(SceneBuilder, DisplacementSinceReferenceAndFixedRange) {
  Fixture f;
  SceneOptions o;
  o.color_by = ColorBy::kDisplacement;
  o.travel_ref.assign(3, core::Vec3::Zero());
  o.travel_ref[2] = core::Vec3(0.0, 0.0, 0.0005);
  o.auto_range = false;
  o.lo = 0.0;
  o.hi = 0.01;
  render::Scene s;
  buildScene(f.model, f.state, o, nullptr, s);
  EXPECT_NEAR(s.spheres.scalar[2], 0.0015f, 1e-9f);
  EXPECT_DOUBLE_EQ(s.spheres.scale.hi, 0.01);
  EXPECT_DOUBLE_EQ(s.overlay.bar.scale.hi, 0.01);
  // Every value within [0, 0.01]: no clipped end on the bar.
  EXPECT_FALSE(s.overlay.bar.above);
  EXPECT_FALSE(s.overlay.bar.below);
  // A range that clips the 1.5 mm above and leaves 0 m at its lower end unclipped.
  o.hi = 0.001;
  buildScene(f.model, f.state, o, nullptr, s);
  EXPECT_TRUE(s.overlay.bar.above);
  EXPECT_FALSE(s.overlay.bar.below);
  o.lo = 0.0001;
  buildScene(f.model, f.state, o, nullptr, s);
  EXPECT_TRUE(s.overlay.bar.below);
}

TEST(SceneBuilder, PerCellFieldColoursSpheresByTheirCell) {
  Fixture f;
  Field field;
  field.name = "excess pore pressure";
  field.unit = "Pa";
  field.origin = core::Vec3(0, 0, 0);
  field.width = core::Vec3(0.01, 0.02, 0.01);
  field.n = core::Vec3i(4, 1, 10);
  field.per_cell.resize(40);
  for (int k = 0; k < 10; ++k)
    for (int i = 0; i < 4; ++i) field.per_cell[i + 4 * k] = 100.0 * k + i;
  SceneOptions o;
  o.color_by = ColorBy::kField;
  o.map = render::ColorMap::kCoolWarm;
  o.cell_view = render::CellView::kSlice;
  o.slice_axis = 1;
  o.slice_position = 0.01;
  render::Scene s;
  buildScene(f.model, f.state, o, &field, s);
  EXPECT_FLOAT_EQ(s.spheres.scalar[0], 0.0f);    // cell (0, 0, 0)
  EXPECT_FLOAT_EQ(s.spheres.scalar[1], 101.0f);  // cell (1, 0, 1)
  EXPECT_FLOAT_EQ(s.spheres.scalar[2], 202.0f);  // cell (2, 0, 2)
  // Diverging map: symmetric range over particles and cells (max 903).
  EXPECT_DOUBLE_EQ(s.spheres.scale.hi, 903.0);
  EXPECT_DOUBLE_EQ(s.spheres.scale.lo, -903.0);
  EXPECT_EQ(s.cells.view, render::CellView::kSlice);
  EXPECT_EQ(s.cells.value.size(), 40u);
  EXPECT_EQ(s.overlay.bar.name, "excess pore pressure");
  // Per-particle values win over the cells.
  field.per_particle = {7.0, 8.0, 9.0};
  buildScene(f.model, f.state, o, &field, s);
  EXPECT_FLOAT_EQ(s.spheres.scalar[1], 8.0f);
}

TEST(SceneBuilder, TypesGetCategoricalColoursAndALegend) {
  Fixture f;
  SceneOptions o;
  o.color_by = ColorBy::kType;
  render::Scene s;
  buildScene(f.model, f.state, o, nullptr, s);
  EXPECT_EQ(s.spheres.mode, render::ColorMode::kRgb);
  EXPECT_FLOAT_EQ(s.spheres.rgb[0].r, render::kTypeColors[1].r);
  EXPECT_FLOAT_EQ(s.spheres.rgb[2].b, render::kTypeColors[2].b);
  EXPECT_FALSE(s.overlay.bar.visible);
  ASSERT_EQ(s.overlay.legend.size(), 3u);  // interior, base plate, loading plate
  EXPECT_EQ(s.overlay.legend[0].label, "interior");
}

TEST(SceneBuilder, StripVectorsReduceRadiiAndHideTheRest) {
  Fixture f;
  SceneOptions o;
  o.color_by = ColorBy::kSingle;
  o.vectors = true;
  o.strip_lo = core::Vec3(0.01, 0.0, 0.0);
  o.strip_hi = core::Vec3(0.03, 0.02, 0.1);
  o.project_axis = 1;
  o.radius_factor = 0.25;
  o.vector_scale = 2.0;
  render::Scene s;
  buildScene(f.model, f.state, o, nullptr, s);
  ASSERT_EQ(s.spheres.size(), 2u);  // particles 1 and 2
  EXPECT_FLOAT_EQ(s.spheres.radius[1], 0.25f * 0.003f);
  ASSERT_EQ(s.arrows.size(), 2u);
  const render::Arrow& a = s.arrows[1];
  EXPECT_NEAR(a.to.z() - a.from.z(), 2.0f * 0.002f, 1e-7f);
  EXPECT_NEAR(a.to.x() - a.from.x(), 0.0f, 1e-9f);
}

TEST(SceneBuilder, WallsSeamAndFraming) {
  Fixture f;
  SceneOptions o;
  render::Scene s;
  buildScene(f.model, f.state, o, nullptr, s);
  // Two seam sheets (x periodic) and one wall sheet.
  EXPECT_EQ(s.quads.size(), 3u);
  EXPECT_EQ(s.segments.size(), 12u);  // the box outline
  core::Vec3 lo, hi;
  specimenBox(f.model, f.state, lo, hi);
  EXPECT_DOUBLE_EQ(hi.z(), 0.028);  // top of the highest particle, not the domain's ceiling
  EXPECT_DOUBLE_EQ(hi.x(), 0.04);
}

// One table names every quantity once: the window, --color-by and the frames read it, so a
// name finds its row, every row its name, and the window and the frames get one colour map and
// one default range.
TEST(Quantities, OneTableNamesEveryQuantityWithItsMapAndRange) {
  EXPECT_EQ(quantities().size(), 8u);
  for (const QuantityInfo& q : quantities()) {
    SCOPED_TRACE(q.name);
    ASSERT_EQ(findQuantity(q.name), &q);
    EXPECT_EQ(&quantityInfo(q.quantity), &q);
    EXPECT_NE(quantityNames().find(q.name), std::string::npos);
    EXPECT_EQ(q.per_cell || q.per_grain, q.color_by == ColorBy::kField);
    EXPECT_FALSE(q.per_cell && q.per_grain);
  }
  EXPECT_EQ(findQuantity("pressur"), nullptr);
  EXPECT_EQ(findQuantity("speed")->color_by, ColorBy::kSpeed);
  EXPECT_EQ(findQuantity("ru")->cell, CellQuantity::kRu);
  EXPECT_EQ(findQuantity("pressure")->map, render::ColorMap::kCoolWarm);  // signed: diverging
  EXPECT_EQ(findQuantity("ru")->map, render::ColorMap::kViridis);
  Scenario ct;
  ct.procedure = Procedure::kCyclicTorsion;
  ct.vertical_stress = 25e3;
  double lo = 0.0, hi = 0.0;
  ASSERT_TRUE(defaultRange(*findQuantity("pressure"), ct, lo, hi));
  EXPECT_EQ(lo, -25e3);
  EXPECT_EQ(hi, 25e3);
  ASSERT_TRUE(defaultRange(*findQuantity("ru"), ct, lo, hi));
  EXPECT_EQ(hi, 1.0);
  // Sand boiling: the grains' weight in water on the base, the pressure that floats them.
  Scenario sb;
  sb.procedure = Procedure::kSandBoiling;
  ASSERT_TRUE(defaultRange(*findQuantity("pressure"), sb, lo, hi));
  EXPECT_DOUBLE_EQ(hi, estimatedBaseEffectiveStress(sb));
  EXPECT_DOUBLE_EQ(lo, -hi);
  Scenario pk;
  pk.procedure = Procedure::kPacking;
  EXPECT_FALSE(defaultRange(*findQuantity("pressure"), pk, lo, hi));  // from the first frame
  EXPECT_FALSE(defaultRange(*findQuantity("void_ratio"), ct, lo, hi));
}

}  // namespace
}  // namespace qs::app
