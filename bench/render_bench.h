// `quicksand bench --render`: frames/s of the headless frame path (build scene arrays, render
// into the OSMesa buffer, finish, read back) for N spheres packed in a box, at a given size.
// Prints figures; asserts nothing (benchmarks live apart from tests).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "render/scene.h"

namespace qs::app {

struct RenderBenchOptions {
  int width = 1280;                 // pixels
  int height = 720;                 // pixels
  std::vector<int> particles;       // sphere counts; empty = 10,000 and 100,000
  double seconds = 2.0;             // timed wall time per count (at least 5 frames)
  std::string screenshot;           // if set, the last frame of the first count is written here (PNG)
};

// "1280x720" -> 1280, 720. False if malformed or not positive.
bool parseSize(const std::string& text, int& width, int& height);

// The benchmark's scene: n spheres on a jittered lattice filling a 0.1 x 0.05 x 0.08 m box at
// about 55 % solids, coloured by a smooth scalar through viridis with a colour bar, framed from
// the isometric preset. Deterministic for a seed. Shared with the screenshot command and tests.
render::Scene makeBenchScene(int n, int width, int height, std::uint64_t seed = 1);

int runRenderBench(const RenderBenchOptions& options, std::ostream& out);

}  // namespace qs::app
