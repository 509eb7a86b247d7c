// A CPU canvas over an Image (render/image.h): filled rectangles, anti-aliased lines and
// polylines of a given width, and text, all alpha-blended onto the RGB pixels. The film frames
// draw their caption, colour bar, scale bar and plots with it, outside GL.
//
// Text is TrueType through stb_truetype (Font, from a .ttf file, by default DejaVu Sans) or,
// when the file is missing or unreadable, the overlay's 8x16 bitmap font (render/font.h) scaled
// by a whole number to about the pixel size asked for, so a machine without the font still
// writes frames. Strings are UTF-8. Coordinates are pixels, x right and y down from the image's
// top-left corner; pixel (i, j) covers [i, i + 1) x [j, j + 1).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "render/colormap.h"
#include "render/image.h"

namespace qs::render {

inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// A rectangle in pixels: [x, x + w) x [y, y + h).
struct PixelRect {
  float x = 0.0f, y = 0.0f, w = 0.0f, h = 0.0f;
  float right() const { return x + w; }
  float bottom() const { return y + h; }
};

// The extent of a line of text drawn with its box's top-left corner at (x, y): every pixel the
// text covers lies in [x, x + width) x [y, y + height). `baseline` is below y.
struct TextBox {
  float width = 0.0f;
  float height = 0.0f;
  float baseline = 0.0f;
};

// A typeface at any pixel size, its glyph coverage cached per size (the first use of a size
// rasterises the glyphs a string needs; later frames only look them up).
class Font {
 public:
  // Loads the TrueType file at `path`; on failure the font is the bitmap fallback.
  explicit Font(const std::string& path = kDefaultFontPath);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  bool trueType() const { return tt_ != nullptr; }
  // Pixel height of a line (ascent + descent) at pixel size `px` (the em size for TrueType,
  // a multiple of 16 for the bitmap font).
  float lineHeight(float px) const;
  TextBox measure(std::string_view utf8, float px);

  // One glyph's coverage: w x h bytes (0..255), its top-left at (pen + x0, baseline + y0).
  struct Glyph {
    int w = 0, h = 0, x0 = 0, y0 = 0;
    float advance = 0.0f;
    std::vector<std::uint8_t> coverage;
  };
  // Calls f(glyph, pen_x) for each character of the string laid out from pen 0, kerned.
  template <class F>
  void layout(std::string_view utf8, float px, F&& f);

 private:
  struct TrueType;
  struct SizeCache {
    float scale = 0.0f;  // font units to pixels
    float ascent = 0.0f, descent = 0.0f;  // pixels, both >= 0
    std::unordered_map<std::uint32_t, Glyph> glyphs;
  };
  const Glyph& glyph(SizeCache& cache, std::uint32_t codepoint, float px);
  SizeCache& sizeCache(float px);
  float kern(const SizeCache& cache, std::uint32_t a, std::uint32_t b) const;
  int bitmapScale(float px) const;

  std::unique_ptr<TrueType> tt_;
  std::unordered_map<int, SizeCache> sizes_;  // by pixel size in 1/4 pixels
};

// The next code point of a UTF-8 string from byte `i` (advanced past it); malformed bytes give
// U+FFFD.
std::uint32_t nextCodepoint(std::string_view s, std::size_t& i);

// Breaks `text` at its ordinary spaces into lines no wider than `max_width` at pixel size `px`
// (a word wider than that takes a line of its own). A no-break space (U+00A0) never breaks, so
// "r_u\u00a0=\u00a00.42" stays on one line.
std::vector<std::string> wrapText(Font& font, std::string_view text, float px, float max_width);

class Canvas {
 public:
  Canvas(Image& image, Font& font) : image_(image), font_(font) {}

  Image& image() { return image_; }
  Font& font() { return font_; }
  int width() const { return image_.width; }
  int height() const { return image_.height; }

  // Everything drawn falls inside `clip` (the whole image when none is set).
  void setClip(const PixelRect& clip);
  void clearClip();

  void fill(const Color& c);
  void fillRect(const PixelRect& r, const Color& c);
  // A rectangle's outline `w` pixels wide, inside the rectangle.
  void strokeRect(const PixelRect& r, float w, const Color& c);
  // A segment `w` pixels wide with round ends, anti-aliased by the distance of each pixel centre
  // to it: coverage = clamp(w / 2 + 0.5 - distance, 0, 1).
  void line(float x0, float y0, float x1, float y1, float w, const Color& c);
  // Segments through xy[0..2n) (x, y pairs); a pixel two segments share is blended once, with
  // the larger coverage, so translucent lines do not darken at their joints.
  void polyline(const float* xy, std::size_t n, float w, const Color& c);
  void disc(float cx, float cy, float radius, const Color& c);
  // A filled triangle, anti-aliased at its edges.
  void triangle(float ax, float ay, float bx, float by, float cx, float cy, const Color& c);

  // Text with its box's top-left at (x, y); returns its width.
  float text(float x, float y, std::string_view utf8, float px, const Color& c);

 private:
  void blend(int x, int y, float coverage, const Color& c);
  struct Bounds {
    int x0, y0, x1, y1;  // [x0, x1) x [y0, y1), inside the clip
  };
  Bounds bounds(float x0, float y0, float x1, float y1) const;

  Image& image_;
  Font& font_;
  bool clipped_ = false;
  PixelRect clip_;
  // The polyline's coverage per pixel of its bounding box, reused between calls.
  std::vector<float> scratch_;
};

template <class F>
void Font::layout(std::string_view utf8, float px, F&& f) {
  SizeCache& cache = sizeCache(px);
  float pen = 0.0f;
  std::uint32_t prev = 0;
  for (std::size_t i = 0; i < utf8.size();) {
    const std::uint32_t cp = nextCodepoint(utf8, i);
    if (prev) pen += kern(cache, prev, cp);
    const Glyph& g = glyph(cache, cp, px);
    f(g, pen, cache.ascent);
    pen += g.advance;
    prev = cp;
  }
}

}  // namespace qs::render
