// Images for films: an odd-sized readback (a window of 736 x 861) is cropped to even sides, the
// pixels kept where they were.
#include <gtest/gtest.h>

#include "render/image.h"

namespace qs::render {
namespace {

TEST(Image, OddSizesAreCroppedToEvenKeepingThePixels) {
  Image img;
  img.width = 5;
  img.height = 3;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      img.rgb.insert(img.rgb.end(), {static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y), 7});
    }
  }
  cropToEvenSize(img);
  ASSERT_EQ(img.width, 4);
  ASSERT_EQ(img.height, 2);
  ASSERT_EQ(img.rgb.size(), 4u * 2u * 3u);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(img.pixel(x, y)[0], x);
      EXPECT_EQ(img.pixel(x, y)[1], y);
      EXPECT_EQ(img.pixel(x, y)[2], 7);
    }
  }
  const std::vector<std::uint8_t> even = img.rgb;
  cropToEvenSize(img);  // even already: unchanged
  EXPECT_EQ(img.rgb, even);
}

}  // namespace
}  // namespace qs::render
