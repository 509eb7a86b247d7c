// What the pictures show as the demo specimen liquefies (undrained cyclic torsion, 576 elements,
// the suite's cached specimen), against what the history measures:
//  - frames coloured by the excess pore pressure at r_u ~ 0.2 and r_u ~ 1 differ in the
//    specimen's colours, not only in the bar: on the fixed range +- sigma_v the grains go from
//    near the map's white middle to its red end;
//  - the grains' vertical effective stress (their contacts, over their shares of the specimen)
//    averages to the specimen's sigma'_v (Love-Weber over the stress region) and falls with it;
//  - the force network draws one band per touching contact, and its bands thin as the sand
//    liquefies (the chains let go).
#include <gtest/gtest.h>

#include <cmath>

#include "app/headless/frame_recorder.h"
#include "app/headless/run_frames.h"
#include "app/io/scenario_file.h"
#include "app/io/specimen_cache.h"
#include "app/sim/simulation.h"
#include "app/view/quantity.h"
#include "tests/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

// Mean of (red - blue) over the pixels that are not the background (0..255 per channel).
double meanRedOverBlue(const render::Image& im, const render::Color& background) {
  const auto bg = [](float c) { return static_cast<int>(std::lround(c * 255.0f)); };
  const int br = bg(background.r), bgc = bg(background.g), bb = bg(background.b);
  double sum = 0.0;
  long n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const auto p = im.pixel(x, y);
      if (std::abs(p[0] - br) + std::abs(p[1] - bgc) + std::abs(p[2] - bb) < 12) continue;
      sum += static_cast<double>(p[0]) - p[2];
      ++n;
    }
  return n > 0 ? sum / n : 0.0;
}

// The volume-weighted mean of the grains' sigma'_zz over the elements in the stress region.
double meanGrainStress(const Simulation& sim, const Field& f) {
  double sum = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < sim.state.size(); ++i) {
    const core::Vec3& x = sim.state.x[i];
    if ((x.array() < sim.control.stress_lo.array()).any() ||
        (x.array() > sim.control.stress_hi.array()).any()) {
      continue;
    }
    const double v = std::pow(sim.state.radius[i], 3);
    sum += v * f.per_particle[i];
    volume += v;
  }
  return volume > 0.0 ? sum / volume : 0.0;
}

double totalBandWidth(const render::Scene& s) {
  double w = 0.0;
  for (const render::Ribbon& r : s.ribbons) w += r.half_width;
  return w;
}

struct Moment {
  double r_u = 0.0, sigma_v_eff = 0.0, grain_mean = 0.0, red_over_blue = 0.0, band_width = 0.0;
  std::size_t contacts = 0, bands = 0;
};

TEST(Mechanism, PicturesFollowThePorePressureAndTheChainsLetGo) {
  const Scenario s = readScenario("demo", {"specimen.cache_dir=" + specimenCache()});
  Simulation sim = openSimulation(s);
  const FramePlan plan = planFrames(s, "/tmp/unused", "320x240", "pressure", "iso", "", 25.0, 0.0,
                                    0.0, false, false);
  std::unique_ptr<FrameRecorder> rec;
  auto moment = [&]() {
    Moment m;
    m.r_u = sim.history.rows.back().r_u;
    m.sigma_v_eff = sim.history.rows.back().sigma_v_eff;
    std::vector<core::ContactForce> contacts;
    core::touchingContacts(sim.model, sim.state, sim.ws, contacts);
    m.contacts = contacts.size();
    std::size_t touching = 0;
    for (std::uint8_t t : sim.ws.pair_touching) touching += t;
    EXPECT_EQ(contacts.size(), touching);
    m.grain_mean = meanGrainStress(sim, grainStressField(sim.model, sim.state, contacts,
                                                         sim.history.rows.back().void_ratio));
    if (!rec) rec = std::make_unique<FrameRecorder>(plan.options, sim.model, sim.state);
    const Field pressure = quantityField(sim, *plan.quantity);
    render::Image im;
    rec->renderImage(sim.model, sim.state, &pressure, im);
    m.red_over_blue = meanRedOverBlue(im, render::Scene{}.background);
    SceneOptions o = plan.options.scene;
    o.force_network = true;
    o.force_scale = referenceContactForce(s, sim.state);
    render::Scene scene;
    buildScene(sim.model, sim.state, o, &pressure, scene, &contacts);
    m.bands = scene.ribbons.size();
    m.band_width = totalBandWidth(scene);
    return m;
  };
  Moment low, full;
  bool have_low = false, have_full = false;
  while (!simulationDone(sim) && !have_full) {
    advanceSimulation(sim, 200);
    cachePackedSpecimen(sim);
    if (sim.control.phase != Phase::kLoading || sim.history.rows.empty()) continue;
    const double r_u = sim.history.rows.back().r_u;
    if (!have_low && r_u >= 0.15) {
      low = moment();
      have_low = true;
    } else if (have_low && r_u >= 0.95) {
      full = moment();
      have_full = true;
    }
  }
  ASSERT_TRUE(have_low && have_full) << "the demo did not liquefy";
  RecordProperty("r_u_low", std::to_string(low.r_u));
  RecordProperty("red_over_blue_low", std::to_string(low.red_over_blue));
  RecordProperty("red_over_blue_full", std::to_string(full.red_over_blue));
  RecordProperty("grain_sigma_v_low", std::to_string(low.grain_mean));
  RecordProperty("specimen_sigma_v_low", std::to_string(low.sigma_v_eff));
  RecordProperty("grain_sigma_v_full", std::to_string(full.grain_mean));
  RecordProperty("band_width_ratio", std::to_string(full.band_width / low.band_width));
  EXPECT_LT(low.r_u, 0.4);
  // Pressure colours: at r_u 0.2 the grains sit near the diverging map's light middle (0.6 of
  // the range), at r_u 1 at its red end.
  EXPECT_GT(full.red_over_blue, low.red_over_blue + 20.0)
      << "r_u " << low.r_u << ": " << low.red_over_blue << ", r_u " << full.r_u << ": " << full.red_over_blue;
  // The grains carry what the specimen carries: with their shares from the specimen's void
  // ratio, the grains whose centres lie in the stress region average to its Love-Weber
  // sigma'_v within 10 % (measured 2.6 %: the region cuts branches, the grains do not).
  EXPECT_NEAR(low.grain_mean, low.sigma_v_eff, 0.10 * low.sigma_v_eff)
      << "grains " << low.grain_mean << " Pa, specimen " << low.sigma_v_eff << " Pa";
  EXPECT_LT(full.grain_mean, 0.25 * low.grain_mean);
  // One band per touching contact; the network thins as the contacts unload.
  EXPECT_EQ(low.bands, low.contacts);
  EXPECT_EQ(full.bands, full.contacts);
  EXPECT_GT(low.contacts, 500u);
  EXPECT_LT(full.band_width, 0.5 * low.band_width)
      << "bands " << low.band_width << " -> " << full.band_width;
}

}  // namespace
}  // namespace qs::app
