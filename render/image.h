// An 8-bit RGB image, rows top to bottom: what a readback gives and a PNG writer takes.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace qs::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row 0 = top

  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
};

// Drops the last column and row where the width or height is odd: H.264 in yuv420p (what every
// player takes) halves the colour planes, so ffmpeg refuses odd sizes.
inline void cropToEvenSize(Image& img) {
  const int w = img.width & ~1, h = img.height & ~1;
  if (w == img.width && h == img.height) return;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = img.pixel(0, y);
    std::copy(row, row + 3 * w, out.begin() + 3 * static_cast<std::ptrdiff_t>(y) * w);
  }
  img.width = w;
  img.height = h;
  img.rgb = std::move(out);
}

}  // namespace qs::render
