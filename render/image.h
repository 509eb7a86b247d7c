// An 8-bit RGB image, rows top to bottom: what a readback gives and a PNG writer takes.
#pragma once

#include <cstdint>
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

}  // namespace qs::render
