#include "bench/render_bench.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "app/headless/osmesa_context.h"
#include "app/io/png_writer.h"
#include "core/rng.h"
#include "render/renderer.h"

namespace qs::app {

bool parseSize(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') ||
      w <= 0 || h <= 0 || w > 16384 || h > 16384) {
    return false;
  }
  width = w;
  height = h;
  return true;
}

render::Scene makeBenchScene(int n, int width, int height, std::uint64_t seed) {
  render::Scene s;
  const Eigen::Vector3f lo(0.0f, 0.0f, 0.0f), hi(0.1f, 0.05f, 0.08f);
  const Eigen::Vector3f len = hi - lo;
  // Lattice spacing a for n sites in the box; radius for ~55 % solids: (4/3) pi r^3 = 0.55 a^3.
  const float a = std::cbrt(len.prod() / std::max(n, 1));
  const float r = a * std::cbrt(0.55f * 3.0f / (4.0f * std::numbers::pi_v<float>));
  const Eigen::Vector3i cells = (len / a).array().ceil().cast<int>().max(1);
  core::Rng rng(seed);
  s.spheres.mode = render::ColorMode::kScalar;
  s.spheres.scale = {render::ColorMap::kViridis, 0.0, 1.0};
  for (int i = 0; i < n; ++i) {
    const int ix = i % cells.x(), iy = (i / cells.x()) % cells.y(), iz = i / (cells.x() * cells.y());
    Eigen::Vector3f p = lo + a * Eigen::Vector3f(ix + 0.5f, iy + 0.5f, iz + 0.5f);
    for (int k = 0; k < 3; ++k) p[k] += 0.15f * a * static_cast<float>(core::uniform(rng, -1.0, 1.0));
    const float rr = r * static_cast<float>(core::uniform(rng, 0.85, 1.15));
    s.spheres.centre.push_back(p);
    s.spheres.radius.push_back(rr);
    const float u = (p.z() - lo.z()) / len.z();
    s.spheres.scalar.push_back(0.5f * u + 0.5f * (0.5f + 0.5f * std::sin(60.0f * p.x())));
  }
  s.camera = render::frameBox(lo, hi, render::ViewPreset::kIso,
                              static_cast<float>(width) / height * 0.8f);
  render::pan(s.camera, -0.1f * width / height, 0.0f);
  s.overlay.title = "render benchmark";
  s.overlay.bar.visible = true;
  s.overlay.bar.name = "scalar";
  s.overlay.bar.unit = "-";
  s.overlay.bar.scale = s.spheres.scale;
  return s;
}

int runRenderBench(const RenderBenchOptions& o, std::ostream& out) {
  std::vector<int> counts = o.particles;
  if (counts.empty()) counts = {10000, 100000};
  OsMesaContext context(o.width, o.height);
  render::Renderer renderer(context);
  out << "render bench: " << o.width << "x" << o.height << ", " << renderer.description() << "\n";
  using Clock = std::chrono::steady_clock;
  render::Image image;
  for (int n : counts) {
    render::Scene scene = makeBenchScene(n, o.width, o.height);
    for (int k = 0; k < 2; ++k) {  // warm-up
      renderer.render(scene);
      context.endFrame();
      context.readRgb(image);
    }
    int frames = 0;
    const auto t0 = Clock::now();
    double elapsed = 0.0;
    while (frames < 5 || elapsed < o.seconds) {
      scene.overlay.time = frames * 0.01;
      scene.camera.yaw += 0.002f;  // a little motion so nothing is cached
      renderer.render(scene);
      context.endFrame();
      context.readRgb(image);
      ++frames;
      elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    char line[200];
    std::snprintf(line, sizeof line,
                  "  %7d spheres: %6.1f frames/s (%d frames in %.2f s; %zu spheres drawn after "
                  "occlusion culling)\n",
                  n, frames / elapsed, frames, elapsed, renderer.spheresDrawn());
    out << line;
    if (!o.screenshot.empty() && n == counts.front()) {
      writePng(o.screenshot, image);
      out << "  wrote " << o.screenshot << "\n";
    }
  }
  return 0;
}

}  // namespace qs::app
